// The live control page (`graspsim live`, served as /): the simulation drawn in 3D from the SSE
// stream (frames and status), driven by the keyboard and a gamepad through POST
// /api/live/command with the run's token from the URL (docs/http-api.md "Live control"). Every
// command's answer is shown: done, or why the simulation cannot (an unreachable pose, say).
import { GAMEPAD, commandForKey, keyLegend, stickMove } from './live-keys.js';
import { LiveStream } from './live.js';
import { SceneView } from './scene-view.js';
import { TactilePanel } from './tactile.js';

const $ = (id) => document.getElementById(id);
const token = new URLSearchParams(location.search).get('token') ?? '';
const state = { status: {}, frames: 0, sent: 0, replies: [], latencies: [], lastError: null, lastRecording: null };

// One command: its answer {ok, error?, detail, status} (the HTTP refusal's error otherwise).
async function send(command) {
  state.sent += 1;
  const t0 = performance.now();
  let reply;
  try {
    const response = await fetch('api/live/command', {
      method: 'POST',
      headers: { 'Content-Type': 'application/json', 'X-Graspsim-Token': token },
      body: JSON.stringify(command),
    });
    reply = await response.json().catch(() => ({ ok: false, error: `HTTP ${response.status}` }));
    reply.httpStatus = response.status;
  } catch (e) {
    reply = { ok: false, error: `server unreachable: ${e.message}` };
  }
  state.latencies.push(performance.now() - t0);
  state.replies.push({ command, ...reply });
  if (reply.status) showStatus(reply.status);
  showReply(command, reply);
  return reply;
}

function showReply(command, reply) {
  const line = $('reply');
  const ms = state.latencies.at(-1).toFixed(1);
  if (reply.ok) {
    line.className = 'reply ok';
    line.textContent = `${command.cmd}: done (${ms} ms round trip, ${reply.server_ms?.toFixed(1) ?? '–'} ms in the simulation)`;
    if (command.cmd === 'record' && !command.on && reply.detail?.dir) {
      state.lastRecording = reply.detail.dir;
      $('recorded').textContent = `recorded ${reply.detail.frames} frames to ${reply.detail.dir}: play it with graspsim serve ${reply.detail.dir}`;
    }
  } else {
    state.lastError = reply.error;
    line.className = 'reply bad';
    line.textContent = `${command.cmd}: ${reply.error}`;
  }
}

const fmt = (v, digits = 3) => (typeof v === 'number' ? v.toFixed(digits) : '–');

function showStatus(s) {
  state.status = s;
  const palm = s.palm ?? [];
  const rows = [
    ['t', `${fmt(s.t, 2)} s`],
    ['palm', `(${palm.map((v) => fmt(v)).join(', ')}) m`],
    ['yaw', `${fmt(((s.yaw ?? 0) * 180) / Math.PI, 1)}°`],
    ['knuckle', `${fmt(((s.phi ?? 0) * 180) / Math.PI, 1)}°`],
    ['arm', s.moving ? 'moving' : 'still'],
    ['controller', s.controller ? `${s.controller.kind} (${s.controller.phase})` : 'none'],
    ['hand–object contacts', String(s.contacts ?? 0)],
    ['object height', s.object_z === null || s.object_z === undefined ? '–' : `${fmt(s.object_z)} m`],
    ['recording', s.recording ? `${s.recording.frames} frames → ${s.recording.dir}` : 'off'],
    ['real time', s.real_time_factor ? `${fmt(s.real_time_factor, 2)}×` : '–'],
  ];
  if (s.failure) rows.push(['failure', s.failure]);
  $('status').replaceChildren(...rows.map(([k, v]) => {
    const tr = document.createElement('tr');
    tr.innerHTML = '<th></th><td></td>';
    tr.children[0].textContent = k;
    tr.children[1].textContent = v;
    return tr;
  }));
  $('record-badge').hidden = !s.recording;
}

function listenToKeys() {
  const last = new Map(); // key -> time of its last command: a held key moves at most 10 steps per second
  window.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLInputElement || e.ctrlKey || e.metaKey || e.altKey) return;
    const command = commandForKey(e, state.status);
    if (!command) return;
    e.preventDefault();
    const now = performance.now();
    if (e.repeat && now - (last.get(e.key) ?? 0) < GAMEPAD.period) return;
    last.set(e.key, now);
    send(command);
  });
}

// Polled every animation frame: sticks give moves at most every GAMEPAD.period, buttons their
// command when pressed (not while held).
function pollGamepads() {
  const held = new Set();
  let lastMove = 0;
  const poll = (now) => {
    const pad = [...(navigator.getGamepads?.() ?? [])].find((p) => p && p.connected);
    $('gamepad').textContent = pad ? `gamepad: ${pad.id}` : 'no gamepad (press a button on one to connect it)';
    if (pad) {
      const move = stickMove(pad.axes);
      if (move && now - lastMove >= GAMEPAD.period) {
        lastMove = now;
        send(move);
      }
      for (const [index, , command] of GAMEPAD.buttons) {
        const pressed = pad.buttons[index]?.pressed ?? false;
        if (pressed && !held.has(index)) send(command(state.status));
        if (pressed) held.add(index);
        else held.delete(index);
      }
    }
    requestAnimationFrame(poll);
  };
  requestAnimationFrame(poll);
}

async function boot() {
  keyLegend($('keys'));
  $('gamepad-map').textContent = GAMEPAD.buttons.map(([, what]) => what).join(' · ');
  if (!token) $('reply').textContent = 'this page was opened without its token: commands will be refused (use the URL graspsim live printed)';
  const view = new SceneView($('view3d'));
  const tactile = new TactilePanel($('tactile'), $('tactile-time'));
  const scene = await (await fetch('api/live/scene')).json();
  const object = scene.bodies?.[scene.object]?.name ?? '';
  view.setScene(scene, object);
  tactile.setPads(scene.pads ?? []);
  $('scene-name').textContent = `${scene.name} on ${scene.engine}`;
  const options = { contacts: true, forces: true, pads: true, forceScale: 1 };
  new LiveStream({
    onTrial: () => {},
    onResult: () => {},
    onFrame: (frame) => {
      state.frames += 1;
      state.frame = frame;
      view.showFrame(frame, options);
      tactile.show(frame);
    },
    onState: (s) => showStatus(s),
    onStatus: (s) => ($('live-badge').textContent = s === 'connected' ? 'live' : `live (${s})`),
  });
  listenToKeys();
  pollGamepads();
  // For tests and the console: what was sent and answered, the last status and frame.
  window.graspsimLive = { state, send, objectOnScreen: () => view.objectOnScreen() };
}

boot().catch((e) => {
  $('reply').className = 'reply bad';
  $('reply').textContent = `live page failed to start: ${e.message}`;
});
