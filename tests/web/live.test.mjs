// Driving the robot from the browser (`graspsim live --object block`): the live page, opened with
// the token URL graspsim printed, moves the arm on key presses (the palm goes down by what the keys
// ask), closes the hand on the object (hand–object contacts), lifts it, and records; the recording
// is on disk and plays in the normal viewer (`graspsim serve` of its directory). A pose the arm
// cannot take is refused with its reason on the page. Pages elsewhere (another origin, even one
// that knows the token) and requests without the token are refused, and change nothing. Run by
// CTest (web.live) with node's test runner. Headless Chromium has no gamepad device, so a scripted
// one stands in for the Gamepad API (navigator.getGamepads), which the page polls every frame as it
// would a real pad: the sticks and buttons then go through the page's own mapping.
import assert from 'node:assert/strict';
import { existsSync, rmSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { join } from 'node:path';
import { after, before, describe, test } from 'node:test';
import {
  buildViewer, launchBrowser, makeTempDir, requirePrerequisites, startServer, startServing, waitForState, watchErrors,
} from './harness.mjs';
import { nextRender, waitForTrial } from './campaign-viewer.mjs';

const KEY_STEP = 0.01; // [m] one key press (web/src/live-keys.js); shift: five
const TOLERANCE = 0.003; // [m] the palm against what the keys asked
let work, browser, live, page, errors, foreign;
const ctx = {}; // graspsim, webRoot, url (with the token), token, base

before(async () => {
  const graspsim = requirePrerequisites();
  work = makeTempDir('graspsim-web-live-');
  ctx.graspsim = graspsim;
  ctx.webRoot = buildViewer(join(work, 'dist'));
  live = await startServing(graspsim, ['live', '--object', 'block', '--engine', 'ode', '--out', join(work, 'live'), '--web', ctx.webRoot]);
  for (let i = 0; i < 100 && !/token=/.test(live.output()); ++i) await new Promise((r) => setTimeout(r, 50));
  const m = /open (http:\/\/\S+\?token=([0-9a-f]+))/.exec(live.output());
  assert.ok(m, `graspsim live printed no token URL:\n${live.output()}`);
  [, ctx.url, ctx.token] = m;
  ctx.base = live.url;
  browser = await launchBrowser();
  page = await browser.newPage();
  await page.addInitScript(installScriptedGamepad);
  errors = watchErrors(page);
});

// In the page, before its scripts: a standard-mapping pad, disconnected until a test connects it
// (window.testGamepad: set its axes and buttons' pressed).
function installScriptedGamepad() {
  const pad = {
    id: 'scripted test pad (standard)', index: 0, connected: false, mapping: 'standard', timestamp: 0,
    axes: [0, 0, 0, 0], buttons: Array.from({ length: 17 }, () => ({ pressed: false, touched: false, value: 0 })),
  };
  window.testGamepad = pad;
  Object.defineProperty(navigator, 'getGamepads', { configurable: true, value: () => [pad.connected ? pad : null] });
}

after(async () => {
  await browser?.close();
  await live?.stop();
  await new Promise((ok) => (foreign ? foreign.close(ok) : ok()));
  if (work) rmSync(work, { recursive: true, force: true });
});

const status = () => page.evaluate(() => window.graspsimLive.state.status);
const lastReply = () => page.evaluate(() => window.graspsimLive.state.replies.at(-1) ?? null);
const replies = () => page.evaluate(() => window.graspsimLive.state.replies.length);

async function waitForStatus(check, what, arg = null, timeout = 30000) {
  try {
    await page.waitForFunction(check, arg, { timeout, polling: 50 });
  } catch {
    throw new Error(`timed out waiting for ${what}; status: ${JSON.stringify(await status())}`);
  }
}

// Presses `key` and waits for the answer to its command.
async function press(key) {
  const before = await replies();
  await page.keyboard.press(key);
  await page.waitForFunction((n) => window.graspsimLive.state.replies.length > n, before, { timeout: 10000, polling: 20 });
  return lastReply();
}

const stillAndSettled = () => waitForStatus(() => window.graspsimLive.state.status.moving === false, 'the arm at rest');

describe('graspsim live in the browser', () => {
  test('the page shows the live scene, its keys and the stream', async () => {
    await page.goto(ctx.url);
    await waitForStatus(() => window.graspsimLive?.state.frames > 5 && window.graspsimLive.state.status.t > 0, 'frames and status');
    assert.ok((await page.locator('#keys tr').count()) >= 15, 'the key map is shown');
    assert.match(await page.locator('#scene-name').textContent(), /on ode/);
    assert.ok(await page.evaluate(() => window.graspsimLive.objectOnScreen()), 'the object is drawn');
  });

  test('key presses move the arm, the hand closes on the object, lifts it, and it is recorded', async () => {
    await stillAndSettled();
    const z0 = (await status()).palm[2];
    assert.equal((await press('Space')).ok, true, 'record on');
    // Down 8 cm: the open fingers' touch points from 5 cm above the 6 cm block to its mid-height.
    for (const key of ['Shift+F', 'f', 'f', 'f']) assert.equal((await press(key)).ok, true, key);
    await stillAndSettled();
    await page.waitForTimeout(200);
    const z1 = (await status()).palm[2];
    assert.ok(Math.abs(z1 - (z0 - 8 * KEY_STEP)) < TOLERANCE, `palm from ${z0} to ${z1} m, asked 8 cm down`);
    assert.equal((await press('c')).ok, true, 'close');
    await waitForStatus(() => window.graspsimLive.state.status.contacts >= 3, 'the fingers closed on the object');
    await page.waitForTimeout(1500); // the squeeze builds up
    const closed = await status();
    assert.ok(closed.contacts >= 3, `hand–object contacts after closing: ${JSON.stringify(closed)}`);
    const objectZ0 = closed.object_z;
    assert.equal((await press('l')).ok, true, 'lift');
    await waitForStatus((z) => window.graspsimLive.state.status.object_z > z + 0.05 && !window.graspsimLive.state.status.moving,
      'the object lifted', objectZ0);
    const stop = await press('Space');
    assert.equal(stop.ok, true, 'record off');
    ctx.recording = stop.detail.dir;
    ctx.frames = stop.detail.frames;
    assert.ok(statSync(join(ctx.recording, 'recording.gsrec')).size > 10000, 'the recording is on disk');
    assert.ok(existsSync(join(ctx.recording, 'scene.xml')));
    assert.match(await page.locator('#recorded').textContent(), /graspsim serve/);
    const { latencies, replies: answers } = await page.evaluate(() => window.graspsimLive.state);
    const median = (v) => [...v].sort((a, b) => a - b)[v.length >> 1];
    const inServer = answers.map((r) => r.server_ms).filter((v) => typeof v === 'number');
    console.log(`commands from the page: round trip median ${median(latencies).toFixed(1)} ms, max ${Math.max(...latencies).toFixed(1)} ms ` +
      `(the page's main thread shares the CPU with software WebGL), in the simulation median ${median(inServer).toFixed(2)} ms, ` +
      `max ${Math.max(...inServer).toFixed(2)} ms, over ${latencies.length}; recording ${ctx.frames} frames; real time ${(await status()).real_time_factor}x`);
  });

  test('a pose the arm cannot take is refused and the page says why', async () => {
    assert.equal((await press('Backspace')).ok, true, 'reset');
    await stillAndSettled();
    let reply;
    for (let i = 0; i < 4 && (reply = await press('Shift+F')).ok; ++i);
    assert.equal(reply.ok, false, 'moving 20 cm down into the table was accepted');
    assert.equal(reply.httpStatus, 422);
    assert.match(reply.error, /would hit 'table'|unreachable/);
    assert.match(await page.locator('#reply').textContent(), /would hit|unreachable/);
  });

  test('a gamepad drives it too: the right stick lowers the palm, A closes the hand, B opens it', async () => {
    assert.equal((await press('Backspace')).ok, true, 'reset');
    await stillAndSettled();
    await page.evaluate(() => { window.testGamepad.connected = true; });
    await page.waitForFunction(() => /gamepad: scripted test pad/.test(document.getElementById('gamepad').textContent), null, { timeout: 5000 });
    const z0 = (await status()).palm[2];
    const from = await replies();
    // Right stick pulled fully down: one 1 cm move down per GAMEPAD.period while held, released
    // from the page itself once 8 moves went out (8 cm: the open fingers around the block's middle).
    await page.evaluate(async () => {
      const live = window.graspsimLive.state, target = live.sent + 8;
      window.testGamepad.axes[3] = 1;
      await new Promise((ok) => {
        const check = () => (live.sent >= target ? ok() : requestAnimationFrame(check));
        requestAnimationFrame(check);
      });
      window.testGamepad.axes[3] = 0;
    });
    await page.waitForFunction(() => window.graspsimLive.state.sent === window.graspsimLive.state.replies.length, null, { timeout: 10000 });
    const moves = (await page.evaluate((n) => window.graspsimLive.state.replies.slice(n), from)).filter((r) => r.command.cmd === 'move');
    assert.ok(moves.length >= 8, `${moves.length} stick moves`);
    for (const m of moves) {
      assert.equal(m.ok, true, `stick move refused: ${m.error}`);
      assert.ok(Math.abs(m.command.dz + KEY_STEP) < 1e-12 && m.command.dx === 0 && m.command.dy === 0, JSON.stringify(m.command));
    }
    await stillAndSettled();
    await page.waitForTimeout(200);
    const asked = moves.reduce((sum, m) => sum + m.command.dz, 0);
    const z1 = (await status()).palm[2];
    assert.ok(Math.abs(z1 - (z0 + asked)) < TOLERANCE, `palm from ${z0} to ${z1} m, the stick asked ${asked} m`);
    const pressButton = async (index, cmd) => {
      const n = await replies();
      await page.evaluate((i) => { window.testGamepad.buttons[i].pressed = true; }, index);
      await page.waitForFunction(({ n, cmd }) => window.graspsimLive.state.replies.slice(n).some((r) => r.command.cmd === cmd), { n, cmd }, { timeout: 10000 });
      await page.evaluate((i) => { window.testGamepad.buttons[i].pressed = false; }, index);
      const answered = (await page.evaluate((k) => window.graspsimLive.state.replies.slice(k), n)).filter((r) => r.command.cmd === cmd);
      assert.equal(answered.length, 1, `one ${cmd} per press, not one per polled frame`);
      assert.equal(answered[0].ok, true, `${cmd}: ${answered[0].error}`);
    };
    await pressButton(0, 'close');
    await waitForStatus(() => window.graspsimLive.state.status.contacts >= 3, 'the fingers closed on the object (gamepad A)');
    await pressButton(1, 'open');
    await waitForStatus(() => window.graspsimLive.state.status.contacts === 0, 'the fingers opened (gamepad B)');
    await page.evaluate(() => { window.testGamepad.connected = false; });
  });

  test('the recording plays in the normal viewer', async () => {
    const serve = await startServer(ctx.graspsim, ctx.recording, ctx.webRoot);
    try {
      const viewer = await browser.newPage();
      const viewerErrors = watchErrors(viewer);
      await viewer.goto(serve.url);
      await waitForTrial(viewer, null);
      const s = await viewer.evaluate(() => window.graspsimViewer.state);
      assert.equal(s.frames, ctx.frames, 'every recorded frame is loaded');
      // Play: the time moves on, and the last frame has the object up in the hand.
      await viewer.keyboard.press('Space');
      await viewer.waitForFunction(() => window.graspsimViewer.state.time > 0.3, null, { timeout: 20000, polling: 50 });
      await viewer.keyboard.press('Space');
      await viewer.keyboard.press('End').catch(() => {});
      const frames = await (await fetch(`${serve.url}api/trials/${encodeURIComponent(s.trial)}/frames`)).json();
      const scene = await (await fetch(`${serve.url}api/trials/${encodeURIComponent(s.trial)}/scene`)).json();
      const z = (f) => f.poses[scene.object][2];
      assert.ok(z(frames.frames.at(-1)) - z(frames.frames[0]) > 0.05, 'the recording has the object lifted');
      await nextRender(viewer);
      assert.deepEqual(viewerErrors, []);
      await viewer.close();
    } finally {
      await serve.stop();
    }
  });

  test('a page on another origin, and requests without the token, are refused and change nothing', async () => {
    const command = JSON.stringify({ cmd: 'record', on: true });
    foreign = createServer((req, res) => res.end('<!doctype html><title>elsewhere</title>'));
    await new Promise((ok) => foreign.listen(0, '127.0.0.1', ok));
    const other = await browser.newPage();
    await other.goto(`http://127.0.0.1:${foreign.address().port}/`);
    const outcomes = await other.evaluate(async ({ base, token, body }) => {
      const tries = [
        // As the live page sends it: the browser asks first (CORS preflight), the server never allows it.
        () => fetch(`${base}api/live/command`, { method: 'POST', headers: { 'Content-Type': 'application/json', 'X-Graspsim-Token': token }, body }),
        // What a page may send without asking: a simple POST, token in the URL; its answer is opaque.
        () => fetch(`${base}api/live/command?token=${token}`, { method: 'POST', mode: 'no-cors', headers: { 'Content-Type': 'text/plain' }, body }),
      ];
      const out = [];
      for (const t of tries) out.push(await t().then((r) => `answered ${r.type} ${r.status}`, (e) => `failed: ${e.message}`));
      return out;
    }, { base: ctx.base, token: ctx.token, body: command });
    assert.match(outcomes[0], /failed/, 'the preflighted request is blocked');
    await other.close();
    const noToken = await fetch(`${ctx.base}api/live/command`, { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: command });
    assert.equal(noToken.status, 401);
    const wrong = await fetch(`${ctx.base}api/live/command`, { method: 'POST', headers: { 'Content-Type': 'application/json', 'X-Graspsim-Token': '0'.repeat(32) }, body: command });
    assert.equal(wrong.status, 401);
    const foreignOrigin = await fetch(`${ctx.base}api/live/command`, { method: 'POST', body: command,
      headers: { 'Content-Type': 'application/json', 'X-Graspsim-Token': ctx.token, Origin: 'http://evil.example' } });
    assert.equal(foreignOrigin.status, 403);
    const now = await (await fetch(`${ctx.base}api/live/status`)).json();
    assert.equal(now.recording, null, `a refused command started a recording (${outcomes.join('; ')})`);
    assert.deepEqual(errors.filter((e) => !/status of 422/.test(e)), []);
  });
});
