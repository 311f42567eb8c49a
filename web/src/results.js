// The one place that knows the names in a trial's result (result.json, one line of
// results.jsonl, an entry of /api/trials: grasp/trial/trial.cc TrialResult::toJson,
// docs/campaign-format.md "A result line"), the outcome table, and summary.json's per-case
// counts. Every other module reads results through readResult() and the helpers below, so a
// renamed field is changed here once. The JSON itself is never rewritten.

// Every outcome a trial can end with (grasp/trial/trial.cc finish(), grasp/campaign/campaign.cc
// for invalid/crashed), plus the server's "running" for the trial in progress and "recorded" for
// a trial directory that holds only a recording (a `graspsim live` recording). group: the colour
// class (green success, amber slipped, red failures of the grasp, grey for trials that never got
// to grasp, blue while running); meaning: what the outcome says, for tooltips.
export const OUTCOMES = Object.freeze({
  success: { group: 'ok', meaning: 'lifted and held, slip within the threshold' },
  object_slipped: { group: 'warn', meaning: 'lifted, but moved more than the slip threshold in the hand' },
  object_dropped: { group: 'bad', meaning: 'the object fell out of the hand while lifting or holding' },
  object_missed: { group: 'bad', meaning: 'the fingers did not close on the object' },
  lift_unreachable: { group: 'none', meaning: 'grasped, but the arm cannot lift it (no IK solution for half the lift)' },
  timeout: { group: 'bad', meaning: 'the wall-clock limit of the simulation was reached' },
  simulation_failure: { group: 'bad', meaning: 'the physics engine failed' },
  crashed: { group: 'bad', meaning: 'the trial stopped with an unexpected error' },
  no_approach: { group: 'none', meaning: 'the planner found no approach' },
  unreachable: { group: 'none', meaning: 'no planned approach is reachable by the arm' },
  collision_initially: { group: 'none', meaning: 'the hand touches the object at the start of the approach' },
  invalid: { group: 'none', meaning: 'a bad configuration (the message is in detail)' },
  running: { group: 'running', meaning: 'the trial is running' },
  recorded: { group: 'none', meaning: 'a recording without a trial result (graspsim live)' },
});

export const SUCCESS = 'success';
export const RUNNING = 'running';

// CSS classes of an outcome badge; unknown or missing outcomes are grey.
export const outcomeClass = (outcome) => `outcome outcome-${OUTCOMES[outcome]?.group ?? 'none'}`;
export const outcomeMeaning = (outcome) => OUTCOMES[outcome]?.meaning ?? '';

// The instants marked on the timeline, in time order, with their labels.
export const INSTANTS = Object.freeze([
  { key: 'first_touch', label: 'first touch' },
  { key: 'grasp', label: 'grasp' },
  { key: 'after_lift', label: 'after lift' },
]);

// A trial id spells <object>_s<support>_c<case>_<engine>_seed<seed> (docs/campaign-format.md);
// a running trial is listed by id only, so its object, support and case come from the id.
export function parseTrialId(id) {
  const m = /^(.+)_s(\d+)_c(\d+)_/.exec(String(id ?? ''));
  return m ? { object: m[1], support: Number(m[2]), caseId: Number(m[3]) } : null;
}

const number = (v) => (typeof v === 'number' && Number.isFinite(v) ? v : null);
const bool = (v) => (typeof v === 'boolean' ? v : null);
const text = (v) => (typeof v === 'string' && v !== '' ? v : null);
// result.json writes -1 for an instant the trial never reached (e.g. no approach).
const instant = (v) => (number(v) !== null && v >= 0 ? v : null);

// A contact-quality block (quality, quality_before_lift: null when there was no hull).
function readQuality(q) {
  if (!q || typeof q !== 'object') return null;
  return {
    forceClosure: bool(q.force_closure),
    epsilon: number(q.epsilon), // Ferrari–Canny, L1 [-]
    f: number(q.f), // force-space depth [-]
    t: number(q.t), // torque-space depth [-]
    volume: number(q.volume), // hull volume [-]
    contacts: number(q.contacts), // contacts in the hull
    note: text(q.note),
  };
}

function readPlacement(p) {
  const o = p && typeof p === 'object' ? p : {};
  return { x: number(o.x) ?? 0, y: number(o.y) ?? 0, yaw: number(o.yaw) ?? 0, index: number(o.index) ?? 0 }; // [m] [m] [rad]
}

// A result (result.json, a result line, or an /api/trials entry, which carries `id` instead of
// `trial`) → named fields with units; anything missing or of the wrong type is null. Returns null
// for no result at all.
export function readResult(json) {
  if (!json || typeof json !== 'object') return null;
  const m = json.metrics ?? {};
  const at = json.instants ?? {};
  const id = text(json.trial) ?? text(json.id);
  const fromId = parseTrialId(id);
  return {
    trial: id,
    object: text(json.object) ?? fromId?.object ?? null,
    support: number(json.support) ?? fromId?.support ?? null,
    caseId: number(json.case) ?? fromId?.caseId ?? null,
    engine: text(json.engine),
    seed: number(json.seed),
    control: json.control && typeof json.control === 'object' ? json.control : null, // as used
    // where the object stood (docs/placements.md); results from before placements: the centre
    placement: readPlacement(json.placement),
    outcome: text(json.outcome),
    detail: text(json.detail),
    metrics: {
      f2d: number(m.f2d), // planner objective [-]
      slip: number(m.slip), // object motion in the hand [m]
      lift: number(m.lift), // height the object was lifted by [m]
      forceClosure: bool(m.force_closure),
      epsilon: number(m.epsilon), // [-]
      f: number(m.f), // [-]
      t: number(m.t), // [-]
      volume: number(m.volume), // [-]
    },
    qualityBeforeLift: readQuality(json.quality_before_lift),
    quality: readQuality(json.quality),
    // [s] simulated time; null when never reached
    instants: Object.fromEntries(INSTANTS.map(({ key }) => [key, instant(at[key])])),
    simulatedTime: number(json.simulated_time), // [s]
    wallSeconds: number(json.wall_seconds), // [s]
  };
}

// summary.json's per-case counts ({"cases": {"1": {"trials", "successes", "mean_epsilon"}, …}},
// grasp/campaign/summary.cc) → [{caseId, trials, successes, meanEpsilon}], or null without them.
export function readCaseSummaries(summary) {
  const cases = summary?.cases;
  if (!cases || typeof cases !== 'object') return null;
  return Object.entries(cases).map(([caseId, s]) => ({
    caseId,
    trials: number(s?.trials),
    successes: number(s?.successes),
    meanEpsilon: number(s?.mean_epsilon), // [-]
  }));
}
