// Boot: read what the server serves (/api/campaign, /api/trials), build the panels, open a trial
// (the one named in the URL hash at the time it names, else the running one, else the first
// success, else the first), and follow the live stream when the campaign is live. Any uncaught
// failure ends up as a visible message. With several engines, a trial can be shown on two of them
// side by side (side-by-side.js): from the engine list by its title, a row's ⇆, an "Engines
// disagree" row, or the URL (#trial=…&engines=ode,mujoco&t=…).
import { showDisagreements } from './disagreements.js';
import { api } from './api.js';
import { ApproachInspector } from './approach-inspector.js';
import { showSource } from './header.js';
import { LiveStream } from './live.js';
import { Messages } from './messages.js';
import { Playback } from './playback.js';
import { readResult, RUNNING, SUCCESS } from './results.js';
import { SceneView } from './scene-view.js';
import { SideBySide } from './side-by-side.js';
import { TactilePanel } from './tactile.js';
import { TrialList } from './trial-list.js';
import { TrialView } from './trial-view.js';
import { readHash, throttled, writeHash } from './url-state.js';

const $ = (id) => document.getElementById(id);
const messages = new Messages($('messages'));

// The panels, wired together; returns {view, list, playback, sceneView, inspector, sideBySide}.
// onSelect(id): a trial picked in the list; onCompare(id, engines or null): shown side by side.
function buildPanels(onSelect, onCompare) {
  const sceneView = makeSceneView();
  let view = null;
  let sideBySide = null;
  const inspector = new ApproachInspector({
    dom: { show: $('show-plan3d'), prev: $('candidate-prev'), next: $('candidate-next'), chosen: $('candidate-chosen'),
      rank: $('candidate-rank'), info: $('candidate-info') },
    layer: sceneView.planLayer ?? null,
    onShow: (on) => sceneView.inspectPlan?.(on),
    requestRender: () => sceneView.requestRender?.(),
    onSelect: (c) => view?.showSelectedInPlan(c),
  });
  const rememberTime = throttled(() => view.id && writeHash(view.id, playback.enabled ? playback.t : null, sideBySide.engines));
  const playback = new Playback({
    play: $('play'), slider: $('timeline'), label: $('time-label'), speed: $('speed'), markers: $('markers'),
    onTime: (t) => {
      view.showTime(t);
      sideBySide.showTime(t);
      rememberTime();
    },
    onStep: (step) => (sideBySide.active ? sideBySide.step(step) : view.stepFrame(step)),
    onPlaying: (on) => {
      sceneView.setPlaying?.(on);
      sideBySide.setPlaying(on);
    },
  });
  view = new TrialView({
    dom: {
      title: $('trial-title'), outcome: $('trial-outcome'), links: $('trial-links'), metrics: $('metrics'),
      planCanvas: $('plan-canvas'), planCaption: $('plan-caption'), framesStatus: $('frames-status'),
      viewEmpty: $('view3d-empty'), showContacts: $('show-contacts'), showForces: $('show-forces'),
      showPads: $('show-pads'), showSensors: $('show-sensors'), forceScale: $('force-scale'),
    },
    sceneView, playback, tactile: new TactilePanel($('tactile'), $('tactile-time')), messages, inspector,
    onDetail: (id) => sideBySide?.leftDetail(id),
  });
  const list = new TrialList({ table: $('trial-list'), filter: $('outcome-filter'), count: $('trial-count'), onSelect,
    onCompare: (id) => onCompare(id, list.runs.defaultPair(id)),
    // A live campaign's run on another engine may just have finished: offer it.
    onTrials: () => view.id && sideBySide.offerEngines(list.runs, view.id) });
  sideBySide = new SideBySide({
    dom: { right: $('view3d-b'), leftLabel: $('view3d-label'), rightLabel: $('view3d-b-label'),
      compare: $('compare-engine'), compareBox: $('compare-box'),
      optionBoxes: [$('show-contacts'), $('show-forces'), $('show-pads'), $('force-scale')], panels: sideBySidePanelsDom() },
    view, sceneView, playback, messages, onCompare: (engines) => onCompare(view.id, engines),
  });
  return { view, list, playback, sceneView, inspector, sideBySide };
}

// Where side by side shows the right run's result, pads and the note on the shared plan.
function sideBySidePanelsDom() {
  return {
    metrics: $('metrics'), planShared: $('plan-shared'), tactileTime: $('tactile-time'),
    leftPads: { label: $('tactile-a-label'), engine: $('tactile-a-engine'), time: $('tactile-a-time') },
    rightPads: { group: $('tactile-b-group'), engine: $('tactile-b-engine'), time: $('tactile-b-time'), container: $('tactile-b') },
  };
}

function makeSceneView() {
  try {
    return new SceneView($('view3d'));
  } catch (e) {
    // No WebGL (old browser, GPU blocklisted): everything else still works.
    messages.set('app:webgl', `3D view unavailable: ${e.message}`, 'error');
    const noop = () => {};
    return { setScene: () => [], clear: noop, showFrame: noop, objectOnScreen: () => null, stats: () => null, controls: null };
  }
}

// The test and console hook (read-only, documented in web/README.md): what is loaded, where the
// object is drawn, and what the renderer holds.
function exposeHook({ view, playback, sceneView, inspector, sideBySide }) {
  window.graspsimViewer = {
    get state() {
      const { detail, result, ...state } = view.state;
      return { ...state, time: playback.t, frameTime: view.currentFrame?.t ?? null, frames: view.frames.length };
    },
    objectOnScreen: () => sceneView.objectOnScreen(),
    objectIndex: () => sceneView.objectIndex ?? -1,
    currentFrame: () => view.currentFrame ?? null,
    // The approach inspector: {selectedRank, count, visible, markers [{rank, position}], hits,
    // ghosts, volumeEdgeVertices} as drawn in 3D.
    inspector: () => inspector.inspect(),
    // The range and switch sensors as drawn at the time shown: per sensor {name, kind, visible,
    // t (of the sample drawn), points (scanner3d), rays (line_scanner hits), length [m] and hit
    // (range1d), on and colour (switch)}.
    sensors: () => sceneView.sensorLayer?.describe() ?? [],
    // Two engines side by side: [left, right] {engine, trial, outcome, time [s] (the timeline's
    // time it shows), frameTime [s], objectPose [x, y, z, qw, qx, qy, qz], framesLoaded}, or null.
    sideBySide: () => sideBySide.inspect(),
    // Where the time of showing frames goes, summed since the last reset [ms]: {frames (3D
    // renders), renderMs (three.js render calls), poseMs (posing the 3D view), showMs (posing and
    // the heatmaps), calls, triangles (of the last render)}.
    renderTiming: (reset = false) => ({ ...(sceneView.timing?.(reset) ?? {}), showMs: view.takeShowMs(reset) }),
    // {geometries, textures, programs, objects, contactPool} of the 3D view (null without WebGL),
    // frames: frames held, heatmaps: tactile canvases on the page.
    // Side by side, geometries and textures count both views' renderers (companion: the right's).
    stats: () => ({
      ...sumStats(sceneView.stats(), sideBySide.stats()),
      frames: view.frames.length,
      heatmaps: document.querySelectorAll('#tactile canvas.pad').length,
    }),
  };
}

// The trial view's renderer counts plus the side-by-side companion's geometries and textures.
function sumStats(own, companion) {
  if (!own || !companion) return { ...(own ?? {}), companion };
  return { ...own, geometries: own.geometries + companion.geometries, textures: own.textures + companion.textures, companion };
}

async function boot() {
  let liveId = null;
  const panels = buildPanels((id) => open(id), (id, engines) => open(id, panels.playback.enabled ? panels.playback.t : null, engines));
  // Opens trial `id` at `time` [s]; with engines [left, right], its runs on both side by side. Going
  // into or out of side by side keeps the trial view's run when it stays on the left.
  const open = (id, time = null, engines = null) => {
    const { view, list, sideBySide, playback } = panels;
    const pair = engines ? list.runs.pair(id, engines) : null;
    const shown = pair?.[0].trial ?? id;
    const keep = shown === view.id && !view.state.live && (pair !== null || sideBySide.active);
    list.select(shown);
    writeHash(shown, time, pair ? engines : null);
    sideBySide.show(pair);
    const opened = keep ? Promise.resolve() : view.open(shown, { live: shown === liveId, time });
    if (keep && time !== null && playback.enabled) playback.seek(time);
    sideBySide.offerEngines(list.runs, shown);
    if (engines && !pair) messages.set('pair', `${id} was not run on both ${engines.join(' and ')}: shown alone`, 'warn');
    return opened;
  };
  exposeHook(panels);

  const campaign = await api.campaign().catch((e) => {
    messages.set('app:campaign', `cannot read the served directory: ${e.message}`, 'error');
    return null;
  });
  showSource({ sourceName: $('source-name'), liveBadge: $('live-badge'), followBox: $('follow-box'),
    summaryLine: $('summary-line'), summaryImage: $('summary-image') }, campaign);
  showDisagreements({ panel: $('disagree-panel'), count: $('disagree-count'), table: $('disagree-list') },
    campaign?.summary, (id, engines) => open(id, null, engines));
  const trials = (await refreshTrials(panels.list)).map(readResult).filter((t) => t?.trial);
  const running = trials.find((t) => t.outcome === RUNNING);
  const wanted = readHash();
  const named = trials.find((t) => t.trial === wanted.trial);
  if (campaign?.live) {
    liveId = running?.trial ?? null;
    // A finished trial named in the URL stays on screen: following the live one would replace it.
    if (named && named !== running) $('follow-live').checked = false;
    startLive({ ...panels, open, setLiveId: (id) => (liveId = id) });
  }
  followHashEdits(panels, open);
  const first = named ?? running ?? trials.find((t) => t.outcome === SUCCESS) ?? trials[0];
  if (first) await open(first.trial, first === named ? wanted.t : null, first === named ? wanted.engines : null);
  else $('trial-title').textContent = 'no trials yet';
}

// A hash the user types or a link within the page: another trial (or pair of engines) opens at
// its time; the same one moves to the time.
function followHashEdits({ view, playback, sideBySide }, open) {
  window.addEventListener('hashchange', (e) => {
    // The event's own URL: by the time it is handled, writeHash may have replaced location's.
    const { trial, t, engines } = readHash(new URL(e.newURL).hash);
    if (!trial) return;
    if (trial !== view.id || String(engines) !== String(sideBySide.engines)) open(trial, t, engines);
    else if (t !== null && playback.enabled) playback.seek(t);
  });
}

async function refreshTrials(list) {
  try {
    const trials = await api.trials();
    list.setTrials(trials);
    messages.remove('app:trials');
    return Array.isArray(trials) ? trials : [];
  } catch (e) {
    messages.set('app:trials', `cannot list trials: ${e.message}`, 'error');
    list.setTrials([]);
    return [];
  }
}

// Live: a `trial` event names the running trial; its frames follow. A server may replay earlier
// trial/result events to a new client, so a trial is opened only when its first frame arrives
// (the newest `trial` event owns the frames), and list refreshes are coalesced.
function startLive({ list, view, open, setLiveId }) {
  const follow = $('follow-live');
  let current = null; // the trial the stream's frames belong to
  let refreshTimer = null;
  const refreshSoon = () => {
    clearTimeout(refreshTimer);
    refreshTimer = setTimeout(() => refreshTrials(list), 300);
  };
  new LiveStream({
    onTrial: ({ id }) => {
      current = id;
      setLiveId(id);
      refreshSoon();
    },
    onFrame: (frame) => {
      // Frames name their trial (docs/http-api.md): one from a trial that is not the current one
      // (e.g. replayed to a client that connected between trials) is never drawn.
      if (frame?.trial && frame.trial !== current) current = frame.trial;
      if (!current) return;
      if (view.id !== current && (follow.checked || !view.id)) {
        if (view.opening !== current) {
          view.opening = current;
          open(current).finally(() => (view.opening = null));
        }
        return;
      }
      if (view.id === current) view.liveFrame(frame, follow.checked);
    },
    onResult: (line) => {
      const id = readResult(line)?.trial;
      if (id && id === current) {
        current = null;
        setLiveId(null);
      }
      refreshSoon();
      // The finished trial is now on disk: reload it as a recorded trial.
      if (id && view.id === id && view.state.live) open(id, view.playback.t);
    },
    onStatus: (s) => {
      $('live-badge').textContent = s === 'connected' ? 'live' : `live (${s})`;
    },
  });
}

window.addEventListener('unhandledrejection', (e) => {
  messages.set('app:unhandled', `unexpected error: ${e.reason?.message ?? e.reason}`, 'error');
});
boot().catch((e) => messages.set('app:boot', `viewer failed to start: ${e.message}`, 'error'));
