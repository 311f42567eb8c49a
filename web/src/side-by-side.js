// Two engines side by side: the trial view (left) shows one engine's run of a trial, and a
// companion view (right) the same trial's run on another engine, each in its own three.js scene
// and WebGL canvas but through one shared camera, so both show the same viewpoint. One timeline
// drives both: each view shows its own recording's frame nearest to the timeline's time, and a
// view whose recording is shorter holds its last frame. The timeline spans the longer one.
// The result, plan and tactile panels show both runs (side-by-side-panels.js). Leaving the mode
// destroys the companion (its geometries, materials and WebGL context, its heatmaps), so memory
// is as before entering it.
import { api } from './api.js';
import { el, mm, num, outcomeBadge } from './format.js';
import { FrameStore } from './frames.js';
import { parseTrialId } from './results.js';
import { SceneView } from './scene-view.js';
import { withSensorSamples } from './sensor-layer.js';
import { SideBySidePanels } from './side-by-side-panels.js';

// The right-hand view: one engine's run, loaded like the trial view's recording, its heatmaps in
// `tactile` (a TactilePanel); its result and plan go to onDetail(detail).
class CompanionView {
  constructor({ container, shared, playback, messages, options, tactile, onDetail }) {
    Object.assign(this, { playback, messages, options, tactile, onDetail });
    this.sceneView = new SceneView(container, { canvasId: 'view3d-b-canvas', sharedCamera: shared });
    this.frames = new FrameStore();
    this.currentFrame = null;
    this.time = null; // [s] the timeline's time last shown
    this.framesLoaded = false;
  }

  // Loads the scene and frames of run {trial, engine, outcome}, showing the timeline's time.
  async open(run) {
    this.run = run;
    api.trial(run.trial).then((detail) => !this.closed && this.onDetail(detail), (e) => {
      if (this.closed) return;
      this.messages.set('companion-detail', `could not load ${run.engine}'s result and plan: ${e.message}`, 'error');
      this.onDetail(null);
    });
    let scene;
    try {
      scene = await api.scene(run.trial);
    } catch (e) {
      if (!this.closed) this.messages.set('companion', `no 3D scene for ${run.engine}: ${e.message}`, 'warn');
      return;
    }
    if (this.closed) return;
    this.sceneView.setScene(scene, parseTrialId(run.trial)?.object ?? run.trial);
    this.tactile.setPads(scene.pads ?? []);
    const info = { count: scene.frames?.count ?? 0, tEnd: scene.frames?.t_end ?? 0, dt: scene.dt };
    this.playback.setRange(info.tEnd, 'companion');
    try {
      await this.frames.load(run.trial, info, () => !this.closed && this.showTime(this.playback.t));
    } catch (e) {
      if (!this.closed) this.messages.set('companion', `${run.engine}'s frames failed to load: ${e.message}`, 'error');
    }
    if (this.closed) return;
    if (this.frames.length) this.playback.setRange(Math.max(info.tEnd, this.frames.lastTime), 'companion');
    this.framesLoaded = true;
    this.showTime(this.playback.t);
  }

  showTime(t, { redraw = false } = {}) {
    this.time = t;
    const frame = this.frames.at(t);
    if (frame === this.currentFrame && !redraw) return;
    this.currentFrame = frame;
    if (!frame) return;
    this.sceneView.showFrame(frame, withSensorSamples(this.options(), this.frames, t, this.sceneView.sensorCount));
    this.tactile.show(frame);
  }

  close() {
    this.closed = true;
    this.frames.clear();
    this.sceneView.destroy();
  }
}

// The time of the recorded frame next to t in direction step (±1) among the views' recordings,
// or null when every recording ends there.
function steppedTime(views, t, step) {
  let best = null;
  for (const v of views) {
    const f = v.frames.neighbour(v.currentFrame?.t ?? t, step);
    if (!f || Math.sign(f.t - t) !== Math.sign(step)) continue;
    if (best === null || Math.abs(f.t - t) < Math.abs(best - t)) best = f.t;
  }
  return best;
}

export class SideBySide {
  // dom: {right (the companion's box), leftLabel, rightLabel, compare (the engine list),
  // compareBox, optionBoxes, panels (SideBySidePanels' dom)}; view: the TrialView;
  // onCompare(engines or null).
  constructor({ dom, view, sceneView, playback, messages, onCompare }) {
    Object.assign(this, { dom, view, sceneView, playback, messages });
    this.panels = new SideBySidePanels({ dom: dom.panels, view });
    this.companion = null;
    this.pair = null; // [left run, right run] while side by side
    this.ownRun = null; // the trial view's run, as offerEngines() last saw it
    dom.compare.addEventListener('change', () => onCompare(dom.compare.value ? [this.ownRun.engine, dom.compare.value] : null));
    for (const box of dom.optionBoxes) box.addEventListener('change', () => this.companion?.showTime(this.playback.t, { redraw: true }));
  }

  get active() {
    return this.pair !== null;
  }

  // [left, right] engines while side by side, else null (the URL's `engines`).
  get engines() {
    return this.pair ? [this.pair[0].engine, this.pair[1].engine] : null;
  }

  // Shows runs [left, right] side by side, or (null) the trial view alone.
  show(pair) {
    const same = pair && this.pair && pair[1].trial === this.pair[1].trial;
    this.pair = pair;
    if (!same) this.closeCompanion();
    this.dom.right.hidden = !pair;
    this.label(this.dom.leftLabel, pair?.[0]);
    this.label(this.dom.rightLabel, pair?.[1]);
    this.panels.show(pair);
    if (!pair || same) return;
    try {
      this.companion = new CompanionView({
        container: this.dom.right, shared: this.sceneView, playback: this.playback, messages: this.messages,
        options: () => this.view.viewOptions(), tactile: this.panels.rightTactile,
        onDetail: (detail) => this.panels.rightDetail(pair[1].trial, detail),
      });
    } catch (e) {
      // No WebGL: the left view says so already; the rest of the page goes on.
      this.messages.set('companion', `no 3D view for ${pair[1].engine}: ${e.message}`, 'error');
      return;
    }
    if (this.playback.playing) this.companion.sceneView.setPlaying(true);
    this.companion.open(pair[1]);
  }

  closeCompanion() {
    if (!this.companion) return;
    this.companion.close();
    this.companion = null;
    this.playback.setRange(null, 'companion');
    this.messages.remove('companion');
    this.messages.remove('companion-detail');
  }

  // The trial view's run has its result and plan (TrialView's onDetail).
  leftDetail(id) {
    this.panels.leftDetail(id);
  }

  label(box, run) {
    box.hidden = !run;
    if (!run) return;
    // What a comparison of engines asks first (docs/engine-comparison.md): ε after the hold, slip.
    const numbers = el('span', 'muted', ` ε ${num(run.metrics?.epsilon)} · slip ${mm(run.metrics?.slip)}`);
    box.replaceChildren(`${run.engine} `, outcomeBadge(run.outcome), numbers);
  }

  // The engine list next to the trial's title: the other engines that ran trial `id`.
  offerEngines(runs, id) {
    const own = runs.run(id);
    this.ownRun = own;
    const others = runs.runsOf(id).filter((r) => r !== own);
    this.dom.compareBox.hidden = !own || others.length === 0;
    const list = this.dom.compare;
    list.replaceChildren(new Option('—', ''), ...others.map((r) => new Option(r.engine, r.engine)));
    list.value = this.pair && this.pair[0].trial === id ? this.pair[1].engine : '';
  }

  showTime(t, options) {
    this.companion?.showTime(t, options);
  }

  // Playback started or stopped: the right view's resolution follows the left's (SceneView.setPlaying).
  setPlaying(on) {
    this.companion?.sceneView.setPlaying(on);
  }

  // The frame-stepping keys while side by side: to the nearest recorded frame of either run.
  step(step) {
    const t = steppedTime([this.view, this.companion].filter(Boolean), this.playback.t, step);
    if (t !== null) this.playback.seek(t);
  }

  // For the test hook: both views ({engine, trial, outcome, time, frameTime, objectPose}), or null.
  inspect() {
    if (!this.pair) return null;
    const describe = (run, shown, scene) => {
      const frame = shown?.currentFrame ?? null;
      return { engine: run.engine, trial: run.trial, outcome: run.outcome, time: shown?.time ?? null,
        frameTime: frame?.t ?? null, objectPose: frame?.poses?.[scene?.objectIndex] ?? null,
        framesLoaded: shown?.framesLoaded ?? false };
    };
    const left = { time: this.view.shownTime, currentFrame: this.view.currentFrame, framesLoaded: this.view.state.framesLoaded };
    return [describe(this.pair[0], left, this.sceneView), describe(this.pair[1], this.companion, this.companion?.sceneView)];
  }

  // {geometries, textures, …} the companion's renderer holds and its heatmaps (tactile canvases),
  // or null when not side by side.
  stats() {
    const own = this.companion?.sceneView.stats();
    return own ? { ...own, heatmaps: this.panels.rightTactile.canvases.filter(Boolean).length } : null;
  }
}
