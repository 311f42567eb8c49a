// The runs of one trial on the campaign's engines. A campaign that lists several engines runs
// each planned trial once per engine, with ids that differ only in the engine
// (`mug_s0_c1_ode_seed1`, `mug_s0_c1_mujoco_seed1`: docs/engine-comparison.md); the runs are
// grouped here by that id without the engine, as grasp/campaign/engine_comparison.cc labels them.

// The id without its engine ("mug_s0_c1_seed1"), or null when the id does not name the engine.
export function labelWithoutEngine(id, engine) {
  const tail = `_${engine}_seed`;
  const at = typeof id === 'string' && engine ? id.lastIndexOf(tail) : -1;
  return at < 0 ? null : id.slice(0, at) + id.slice(at + tail.length - '_seed'.length);
}

export class EngineRuns {
  constructor() {
    this.byLabel = new Map(); // label → Map engine → {trial, engine, outcome, metrics (readResult's)}
    this.labelOf = new Map(); // trial id → label
    this.engines = []; // every engine of the listed trials, sorted
  }

  // trials: readResult(…) of /api/trials (a running trial, listed without its engine, is left out).
  setTrials(trials) {
    this.byLabel.clear();
    this.labelOf.clear();
    for (const t of trials) {
      const label = labelWithoutEngine(t.trial, t.engine);
      if (!label) continue;
      if (!this.byLabel.has(label)) this.byLabel.set(label, new Map());
      this.byLabel.get(label).set(t.engine, { trial: t.trial, engine: t.engine, outcome: t.outcome, metrics: t.metrics });
      this.labelOf.set(t.trial, label);
    }
    this.engines = [...new Set(trials.map((t) => t.engine).filter(Boolean))].sort();
  }

  // The runs of trial `id` on every engine ({trial, engine, outcome, metrics}, by engine order), [] if unknown.
  runsOf(id) {
    const runs = this.byLabel.get(this.labelOf.get(id));
    return runs ? this.engines.filter((e) => runs.has(e)).map((e) => runs.get(e)) : [];
  }

  run(id) {
    return this.runsOf(id).find((r) => r.trial === id) ?? null;
  }

  // The two runs of trial `id` on engines [left, right], or null unless both were run.
  pair(id, [left, right]) {
    const runs = this.runsOf(id);
    const a = runs.find((r) => r.engine === left);
    const b = runs.find((r) => r.engine === right);
    return a && b && a !== b ? [a, b] : null;
  }

  // The engines to compare trial `id` with by default: its own and the next one that ran it.
  defaultPair(id) {
    const runs = this.runsOf(id);
    const own = runs.findIndex((r) => r.trial === id);
    if (own < 0 || runs.length < 2) return null;
    return [runs[own].engine, runs[(own + 1) % runs.length].engine];
  }
}
