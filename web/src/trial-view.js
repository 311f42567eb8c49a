// One trial on screen: result panel, plan, image links, and — when it has a recording — the 3D
// scene, the frames with their timeline, and the tactile heatmaps. Each piece is loaded and
// shown on its own; a missing or failing piece becomes a message, the others still show.
import { api } from './api.js';
import { el } from './format.js';
import { FrameStore } from './frames.js';
import { renderMetrics } from './metrics.js';
import { renderPlan } from './plan-view.js';
import { outcomeClass, parseTrialId, readResult, RUNNING } from './results.js';
import { withSensorSamples } from './sensor-layer.js';

export class TrialView {
  // onDetail(id): the trial's result and plan have arrived (or failed to) and are shown.
  constructor({ dom, sceneView, playback, tactile, messages, inspector, onDetail }) {
    Object.assign(this, { dom, sceneView, playback, tactile, messages, inspector, onDetail });
    this.frames = new FrameStore();
    this.showMs = 0; // see takeShowMs()
    this.id = null;
    this.state = { trial: null, framesLoaded: false, sceneLoaded: false, live: false };
    for (const box of [dom.showContacts, dom.showForces, dom.showPads, dom.showSensors, dom.forceScale]) {
      box.addEventListener('change', () => this.showTime(this.playback.t, { redraw: true }));
    }
  }

  viewOptions() {
    const d = this.dom;
    return {
      contacts: d.showContacts.checked,
      forces: d.showForces.checked,
      pads: d.showPads.checked,
      sensors: d.showSensors?.checked ?? true,
      forceScale: Number(d.forceScale.value) || 1,
    };
  }

  // Loads and shows trial `id`. live: the trial is running and its frames come from the stream.
  async open(id, { live = false, time = null } = {}) {
    // Each opening gets its own token: answers that arrive for an older opening (even of the same
    // trial, e.g. reopened when its live run ends) are dropped.
    const token = { id };
    this.token = token;
    this.id = id;
    this.frames.clear();
    this.lastSceneTry = null;
    this.loadingRecording = null;
    this.currentFrame = null;
    this.state = { trial: id, framesLoaded: false, sceneLoaded: false, live, detail: null, result: null };
    this.messages.clear((key) => key.startsWith('app:'));
    this.playback.setEnabled(false);
    this.playback.setMarkers({});
    this.dom.title.textContent = id;
    this.dom.framesStatus.textContent = '';

    let detail = null;
    try {
      detail = await api.trial(id);
    } catch (e) {
      if (!live) this.messages.set('detail', `could not load this trial: ${e.message}`, 'error');
    }
    if (this.token !== token) return;
    this.state.detail = detail;
    const result = readResult(detail?.result);
    this.state.result = result;
    const files = detail?.files ?? {};
    this.showHeader(id, result, files, live);
    renderMetrics(this.dom.metrics, result);
    this.showPlan(detail?.plan ?? null);
    if (detail && !detail.plan && !live) this.messages.set('plan', 'no plan.json: the planner did not run or wrote nothing');
    this.onDetail?.(id);
    this.playback.setMarkers(result?.instants);

    if (live && !files.recording) {
      // Planning comes first; the recording appears when the simulation starts (liveFrame retries).
      this.messages.set('live', 'running: waiting for the simulation to start recording');
      return;
    }
    if (!live && detail && !files.recording) {
      this.noRecording('this trial has no recording (recording.gsrec missing): no 3D view, playback or tactile heatmaps');
      return;
    }
    await this.loadRecording(token, time);
  }

  // Scene, then frames (for a running trial: what is recorded so far; the stream appends the rest).
  async loadRecording(token, time) {
    const scene = await this.loadScene(token);
    if (this.token !== token || !scene) return;
    this.messages.remove('live');
    if (this.state.live && !this.state.detail?.plan) this.refreshPlan(token); // planned by now
    await this.loadFrames(token, scene, time);
  }

  async refreshPlan(token) {
    const detail = await api.trial(token.id).catch(() => null);
    if (this.token !== token || !detail) return;
    this.showPlan(detail.plan ?? null);
    this.showHeader(token.id, readResult(detail.result), detail.files ?? {}, this.state.live);
  }

  showPlan(plan) {
    this.plan = plan;
    renderPlan(this.dom.planCanvas, this.dom.planCaption, plan);
    this.inspector.setPlan(plan);
  }

  // The approach inspector's candidate (null: none) marked in the 2D plan.
  showSelectedInPlan(candidate) {
    renderPlan(this.dom.planCanvas, this.dom.planCaption, this.plan ?? null, candidate);
  }

  showHeader(id, result, files, live) {
    const d = this.dom;
    d.outcome.className = outcomeClass(live ? RUNNING : result?.outcome);
    d.outcome.textContent = live ? RUNNING : result?.outcome ?? 'no result';
    const links = [];
    for (const [key, label] of [['report', 'report.png'], ['camera', 'camera.png']]) {
      if (files[key]) {
        const a = el('a', '', label);
        a.href = api.imageUrl(id, label);
        a.target = '_blank';
        a.rel = 'noopener';
        links.push(a);
      } else {
        links.push(el('span', 'muted', `no ${label}`));
      }
    }
    d.links.replaceChildren(...links);
  }

  noRecording(text) {
    this.messages.set('recording', text, 'warn');
    this.sceneView.clear();
    this.dom.viewEmpty.hidden = false;
    this.dom.viewEmpty.textContent = 'no recording: nothing to show in 3D';
    this.tactile.showNote('no tactile data (no recording)');
  }

  async loadScene(token) {
    const { id } = token;
    let scene;
    try {
      scene = await api.scene(id);
    } catch (e) {
      if (this.token !== token) return null;
      if (this.state.live) this.messages.set('live', `running: waiting for the recording (${e.message})`);
      else this.noRecording(`no 3D scene: ${e.message}`);
      return null;
    }
    if (this.token !== token) return null;
    // A running trial has no result yet: its id starts with the object; a live recording's scene names it.
    const object = this.state.result?.object ?? parseTrialId(id)?.object ?? scene.bodies?.[scene.object]?.name ?? id;
    let unknown;
    try {
      unknown = this.sceneView.setScene(scene, object);
    } catch (e) {
      // A scene we cannot draw must not take the other panels down with it.
      this.messages.set('scene', `could not draw the scene: ${e.message}`, 'error');
      return null;
    }
    if (unknown.length) this.messages.set('geoms', `not drawn (unknown geometry type): ${unknown.join(', ')}`, 'warn');
    this.dom.viewEmpty.hidden = true;
    this.inspector.setBodies(this.sceneView.bodies ?? []);
    this.tactile.setPads(scene.pads ?? []);
    this.state.sceneLoaded = true;
    this.playback.setRange(scene.frames?.t_end ?? 0);
    return scene;
  }

  async loadFrames(token, scene, time) {
    const { id } = token;
    const info = { count: scene.frames?.count ?? 0, tEnd: scene.frames?.t_end ?? 0, dt: scene.dt };
    if (info.count === 0) {
      this.messages.set('frames', 'the recording has no frames', 'warn');
      return;
    }
    let first = true;
    try {
      await this.frames.load(id, info, (store) => {
        if (this.token !== token) return;
        this.dom.framesStatus.textContent = `loading frames: ${store.length} of ${info.count}`;
        if (first && store.length) {
          first = false;
          this.playback.setEnabled(true);
          this.playback.seek(time ?? 0);
        } else {
          this.showTime(this.playback.t); // a nearer frame may have arrived
        }
      });
    } catch (e) {
      if (this.token === token) this.messages.set('frames', `frames failed to load: ${e.message}`, 'error');
    }
    if (this.token !== token) return;
    const n = this.frames.length;
    this.dom.framesStatus.textContent = `${n} frames`;
    if (n === 0) this.messages.set('frames', 'the recording has no readable frames', 'warn');
    else this.playback.setRange(Math.max(info.tEnd, this.frames.lastTime));
    this.state.framesLoaded = true;
    this.showTime(this.playback.t);
  }

  // A frame from the live stream of this trial. Until the scene is loaded, a frame only prompts
  // (at most once a second) another try to load it: the recording may just have started.
  liveFrame(frame, follow) {
    if (!this.state.live) return;
    if (!this.state.sceneLoaded) {
      const now = performance.now();
      if (!this.loadingRecording && !(now - (this.lastSceneTry ?? -Infinity) < 1000)) {
        this.lastSceneTry = now;
        this.loadingRecording = this.loadRecording(this.token, null).finally(() => (this.loadingRecording = null));
      }
      return;
    }
    this.frames.merge([frame]);
    if (!this.playback.enabled) this.playback.setEnabled(true);
    this.playback.setRange(Math.max(this.playback.tEnd, frame.t));
    this.dom.framesStatus.textContent = `live: ${this.frames.length} frames`;
    if (follow) this.playback.seek(frame.t);
  }

  // Steps `step` recorded frames from the one shown (the frame-stepping keys).
  stepFrame(step) {
    const frame = this.frames.neighbour(this.currentFrame?.t ?? this.playback.t, step);
    if (frame) this.playback.seek(frame.t);
  }

  // Shows the frame nearest to t everywhere (3D, contacts, pads, heatmaps). The frame already
  // shown is drawn again only with redraw (the view options changed): while frames load, most
  // chunks bring no nearer frame, and a 3D render can cost a few hundred ms without a GPU.
  showTime(t, { redraw = false } = {}) {
    this.shownTime = t;
    const frame = this.frames.at(t);
    if (frame === this.currentFrame && !redraw) return;
    this.currentFrame = frame;
    if (!frame) return;
    const t0 = performance.now();
    this.sceneView.showFrame(frame, withSensorSamples(this.viewOptions(), this.frames, t, this.sceneView.sensorCount));
    this.tactile.show(frame);
    this.showMs += performance.now() - t0;
  }

  // [ms] spent showing frames (posing the 3D view, drawing the heatmaps) since the last reset.
  takeShowMs(reset) {
    const ms = this.showMs;
    if (reset) this.showMs = 0;
    return ms;
  }
}
