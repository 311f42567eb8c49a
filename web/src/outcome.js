// Outcome names (docs/campaign-format.md) → a CSS class, so every place that shows an outcome
// colours it the same way: green success, amber slipped, red failures of the grasp, grey for
// trials that never got to grasp, blue while running.
const GROUPS = {
  success: 'ok',
  object_slipped: 'warn',
  object_dropped: 'bad',
  object_missed: 'bad',
  timeout: 'bad',
  simulation_failure: 'bad',
  crashed: 'bad',
  no_approach: 'none',
  unreachable: 'none',
  collision_initially: 'none',
  invalid: 'none',
  running: 'running',
};

export const outcomeClass = (outcome) => `outcome outcome-${GROUPS[outcome] ?? 'none'}`;
