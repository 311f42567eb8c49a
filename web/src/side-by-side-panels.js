// Two engines side by side: the panels beside the 3D views show both runs. The result panel puts
// the two results in columns (their differences highlighted, the outcome's when the engines
// disagree); the tactile panel shows each run's pads at the timeline's time, labelled with its
// engine; the plan, made once for the trial before either engine ran (planning is
// engine-independent), is shown once, and a note says so after checking that both runs' plan.json
// chose the same approach. Leaving the mode gives the panels back to the trial view's run alone.
import { renderMetrics, renderMetricsComparison } from './metrics.js';
import { readResult } from './results.js';
import { TactilePanel } from './tactile.js';

const CHOICE = ['x', 'y', 'theta', 'phi']; // what makes an approach (plan.json's `chosen`)

// Whether two plan.json documents chose the same approach (or both found none).
function sameChoice(a, b) {
  if (!a?.found || !b?.found) return !a?.found && !b?.found;
  return CHOICE.every((k) => a.chosen?.[k] === b.chosen?.[k]);
}

export class SideBySidePanels {
  // dom: {metrics, planShared (the plan's note), tactileTime (the tactile panel's own time label),
  // leftPads: {label, engine, time}, rightPads: {group, engine, time, container}}; view: the
  // TrialView (the left run).
  constructor({ dom, view }) {
    Object.assign(this, { dom, view });
    this.pair = null;
    this.leftId = null; // the trial view's run whose result and plan have arrived
    this.right = null; // {trial, result, plan} of the right run once its detail has arrived
    // The right run's pads, without a second colour bar (the scale is the same).
    this.rightTactile = new TactilePanel(dom.rightPads.container, dom.rightPads.time, { legend: false });
  }

  // Runs [left, right] side by side, or null: the trial view's run alone again.
  show(pair) {
    const sameRight = pair && this.pair && pair[1].trial === this.pair[1].trial;
    this.pair = pair;
    if (!sameRight) {
      this.right = null;
      this.releaseRightPads();
    }
    const { leftPads, rightPads, tactileTime } = this.dom;
    leftPads.label.hidden = rightPads.group.hidden = !pair;
    this.view.tactile.setTimeLabel(pair ? leftPads.time : tactileTime);
    if (!pair) {
      this.dom.planShared.hidden = true;
      if (this.leftId && this.leftId === this.view.state.trial) renderMetrics(this.dom.metrics, this.view.state.result);
      return;
    }
    leftPads.engine.textContent = pair[0].engine;
    rightPads.engine.textContent = pair[1].engine;
    this.render();
  }

  // The trial view's run has its result and plan (TrialView's onDetail).
  leftDetail(id) {
    this.leftId = id;
    this.render();
  }

  // The right run's trial detail (/api/trials/{id}, null when it failed to load).
  rightDetail(id, detail) {
    if (this.pair?.[1].trial !== id) return;
    this.right = { trial: id, result: readResult(detail?.result), plan: detail?.plan ?? null };
    this.render();
  }

  // Both runs' result and plan, once both have arrived.
  render() {
    const [left, right] = this.pair ?? [];
    const own = this.view.state;
    if (!left || !this.right || this.leftId !== left.trial || own.trial !== left.trial) return;
    renderMetricsComparison(this.dom.metrics, [
      { engine: left.engine, result: own.result },
      { engine: right.engine, result: this.right.result },
    ]);
    this.notePlan(left.engine, right.engine, own.detail?.plan ?? null, this.right.plan);
  }

  notePlan(leftEngine, rightEngine, leftPlan, rightPlan) {
    const note = this.dom.planShared;
    note.hidden = false;
    const same = sameChoice(leftPlan, rightPlan);
    note.classList.toggle('warn', !same);
    if (!leftPlan && !rightPlan) {
      note.textContent = `Neither run has a plan.json (${leftEngine}, ${rightEngine}).`;
    } else if (same) {
      note.textContent = `One plan for both engines: the trial is planned once, before either engine runs it (planning ` +
        `is engine-independent), so it is shown once, here and in the approach inspector; the plan.json of ` +
        `${leftEngine} and of ${rightEngine} choose the same approach.`;
    } else {
      note.textContent = `${leftEngine}'s plan is shown. ${rightEngine}'s plan.json ${rightPlan?.found ? 'chose a different ' +
        `approach (x ${rightPlan.chosen?.x}, y ${rightPlan.chosen?.y}, θ ${rightPlan.chosen?.theta}, φ ${rightPlan.chosen?.phi})` :
        'has no approach'}: these runs were not planned together.`;
    }
  }

  // The right run's pads are gone (leaving the mode, or another right run).
  releaseRightPads() {
    this.rightTactile.releaseCanvases();
    this.dom.rightPads.container.replaceChildren();
    this.dom.rightPads.time.textContent = '';
  }
}
