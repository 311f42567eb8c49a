// Boot: read what the server serves (/api/campaign, /api/trials), build the panels, open a trial
// (the one named in the URL hash, else the running one, else the first), and follow the live
// stream when the campaign is live. Any uncaught failure ends up as a visible message.
import { api } from './api.js';
import { LiveStream } from './live.js';
import { Messages } from './messages.js';
import { Playback } from './playback.js';
import { SceneView } from './scene-view.js';
import { TactilePanel } from './tactile.js';
import { TrialList } from './trial-list.js';
import { TrialView } from './trial-view.js';

const $ = (id) => document.getElementById(id);
const messages = new Messages($('messages'));

function hashState() {
  const p = new URLSearchParams(location.hash.slice(1));
  const t = Number(p.get('t'));
  return { trial: p.get('trial'), t: p.has('t') && Number.isFinite(t) ? t : null };
}

async function boot() {
  let sceneView = null;
  try {
    sceneView = new SceneView($('view3d'));
  } catch (e) {
    // No WebGL (old browser, GPU blocklisted): everything else still works.
    messages.set('app:webgl', `3D view unavailable: ${e.message}`, 'error');
    sceneView = nullSceneView();
  }
  const playback = new Playback({
    play: $('play'), slider: $('timeline'), label: $('time-label'), speed: $('speed'), markers: $('markers'),
    onTime: (t) => {
      view.showTime(t);
      rememberTime();
    },
  });
  const view = new TrialView({
    dom: {
      title: $('trial-title'), outcome: $('trial-outcome'), links: $('trial-links'), metrics: $('metrics'),
      planCanvas: $('plan-canvas'), planCaption: $('plan-caption'), framesStatus: $('frames-status'),
      viewEmpty: $('view3d-empty'), showContacts: $('show-contacts'), showForces: $('show-forces'),
      showPads: $('show-pads'), forceScale: $('force-scale'),
    },
    sceneView, playback, tactile: new TactilePanel($('tactile'), $('tactile-time')), messages,
  });
  const list = new TrialList({
    table: $('trial-list'), filter: $('outcome-filter'), count: $('trial-count'),
    onSelect: (id) => open(id),
  });
  let liveId = null;

  // The URL names the trial and time shown (#trial=…&t=…), so a view can be reloaded or shared;
  // written at most every half second while playing.
  let hashTimer = null;
  const writeHash = () => {
    hashTimer = null;
    if (!view.id) return;
    const t = playback.enabled ? `&t=${playback.t.toFixed(3)}` : '';
    history.replaceState(null, '', `#trial=${encodeURIComponent(view.id)}${t}`);
  };
  function rememberTime() {
    if (!hashTimer) hashTimer = setTimeout(writeHash, 500);
  }

  function open(id, time = null) {
    list.select(id);
    history.replaceState(null, '', `#trial=${encodeURIComponent(id)}`);
    return view.open(id, { live: id === liveId, time });
  }

  // Exposed read-only for tests and the console: what is loaded and where the object is drawn.
  window.graspsimViewer = {
    get state() {
      const { detail, ...state } = view.state;
      return { ...state, time: playback.t, frameTime: view.currentFrame?.t ?? null, frames: view.frames.length };
    },
    objectOnScreen: () => sceneView.objectOnScreen(),
    objectIndex: () => sceneView.objectIndex ?? -1,
    currentFrame: () => view.currentFrame ?? null,
  };

  const campaign = await api.campaign().catch((e) => {
    messages.set('app:campaign', `cannot read the served directory: ${e.message}`, 'error');
    return null;
  });
  showSource(campaign);
  const trials = await refreshTrials(list);
  const running = trials.find((t) => t.outcome === 'running');
  if (campaign?.live) {
    liveId = running?.id ?? null;
    startLive({ list, view, open, setLiveId: (id) => (liveId = id) });
  }
  const wanted = hashState();
  // Without a trial in the URL: the running one, else the first success (something to watch),
  // else the first in the list.
  const first = trials.find((t) => t.id === wanted.trial) ?? running ?? trials.find((t) => t.outcome === 'success') ?? trials[0];
  if (first) await open(first.id, wanted.t);
  else $('trial-title').textContent = 'no trials yet';
}

function nullSceneView() {
  const noop = () => {};
  return { setScene: () => [], clear: noop, showFrame: noop, objectOnScreen: () => null };
}

function showSource(campaign) {
  if (!campaign) {
    $('source-name').textContent = 'no data';
    return;
  }
  $('source-name').textContent = `${campaign.kind ?? 'directory'} ${campaign.name ?? ''}`;
  $('live-badge').hidden = !campaign.live;
  $('follow-box').hidden = !campaign.live;
  // summary.json: {"cases": {"1": {"trials", "successes", "QF", "QT", …}, …}} (grasp/campaign/summary.cc)
  const cases = campaign.summary?.cases;
  if (cases && typeof cases === 'object') {
    $('summary-line').textContent = Object.entries(cases)
      .map(([c, s]) => {
        const eps = Number.isFinite(s?.mean_epsilon) ? `, mean ε ${s.mean_epsilon.toFixed(3)}` : '';
        return `case ${c}: ${s?.successes ?? '?'} of ${s?.trials ?? '?'} successes${eps}`;
      })
      .join(' · ');
  }
  // The summary image exists once a campaign has ended (summary.json is written with it).
  $('summary-image').hidden = !(campaign.kind === 'campaign' && cases && typeof cases === 'object');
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
      const id = line?.trial;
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
