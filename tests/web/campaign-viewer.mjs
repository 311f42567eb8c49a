// The viewer on a finished campaign (the 12 block trials of viewer.test.mjs's live test, in a
// directory named "campaign"), served by `graspsim serve`: memory stays flat while trials are
// switched back and forth (with the approach inspector shown), the URL's time is honoured, the header names the campaign once, and
// the frame-stepping keys move one recorded frame. Registered by viewer.test.mjs, after the live
// test that writes the campaign, through describeCampaignViewer(fixture).
import assert from 'node:assert/strict';
import { before, describe, test } from 'node:test';
import { heapUsedAfterGc, waitForState, watchErrors } from './harness.mjs';

const SWITCHES = 50;
// Growth of the JS heap allowed from the 4th to the 50th switch (after GC) [bytes]: far below
// one trial's scene and frames (several MB, measured in the log), above V8's own drift.
const HEAP_GROWTH_MAX = 1.5e6;

// fixture() → {browser, serve(dir), campaignDir}: called in before(), when the campaign exists.
export function describeCampaignViewer(fixture) {
  describe('viewer on a finished campaign (graspsim serve)', () => {
    const ctx = {}; // {browser, url, trials}

    before(async () => {
      const f = fixture();
      const server = await f.serve(f.campaignDir);
      Object.assign(ctx, { browser: f.browser, url: server.url });
      ctx.trials = (await getJson(`${server.url}api/trials`)).map((t) => t.id);
      assert.ok(ctx.trials.length >= 2, `the campaign fixture has ${ctx.trials.length} trials; the tests need 2`);
    });

    test('switching trials 50 times keeps GPU objects and the JS heap flat', () => switchingKeepsMemoryFlat(ctx));
    test('the header names the campaign once', () => headerNamesCampaignOnce(ctx));
    test('the time in the URL is honoured on opening, on a hash edit and on reload', () => urlTimeIsHonoured(ctx));
    test('"," "." and the arrow keys step one recorded frame, pausing playback', () => keysStepFrames(ctx));
  });
}

async function switchingKeepsMemoryFlat({ browser, url, trials }) {
  const page = await browser.newPage();
  // A narrower 3D view (238 × 430 px) renders faster on the software renderer; what is allocated
  // does not depend on its size.
  await page.setViewportSize({ width: 1000, height: 800 });
  const errors = watchErrors(page);
  const cdp = await page.context().newCDPSession(page);
  const [a, b] = trials;
  // Each trial opens at its grasp (through the URL): contacts, force arrows and pad cells drawn.
  const at = { [a]: await instantOf(url, a, 'grasp'), [b]: await instantOf(url, b, 'grasp') };
  await openAndWait(page, `${url}#trial=${a}&t=${at[a]}`, a);
  // The approach inspector shown: each trial's volume, candidates and planned hand are drawn too.
  await page.keyboard.press('KeyI');
  assert.equal((await page.evaluate(() => window.graspsimViewer.inspector())).visible, true);
  const samples = {};
  const start = Date.now();
  for (let k = 1; k <= SWITCHES; ++k) {
    const id = k % 2 ? b : a;
    const sampled = k === 2 || k === 4 || k === SWITCHES;
    await page.evaluate((hash) => (location.hash = hash), `#trial=${id}&t=${at[id]}`);
    // Sampled switches wait for every frame; the others go on once the first frames are drawn
    // (the rest of the load is aborted by the next switch), which keeps this test short.
    await waitForTrial(page, id, sampled);
    if (sampled) samples[k] = { ...(await stats(page)), heap: await heapUsedAfterGc(cdp) };
  }
  const seconds = (Date.now() - start) / 1000;
  console.log(`${SWITCHES} switches in ${seconds.toFixed(1)} s; after switch 2, 4, ${SWITCHES}: ${JSON.stringify(samples)}`);
  const [early, last] = [samples[4], samples[SWITCHES]];
  assert.equal(last.geometries, early.geometries, 'geometries on the GPU after the 4th and the last switch');
  assert.equal(last.textures, early.textures, 'textures on the GPU');
  assert.equal(last.objects, early.objects, 'objects in the scene');
  assert.ok(last.heap - early.heap < HEAP_GROWTH_MAX, `JS heap grew by ${last.heap - early.heap} bytes`);
  await expectFlatWhileStepping(page);
  assert.deepEqual(errors, []);
  await page.close();
}

async function headerNamesCampaignOnce({ browser, url }) {
  const page = await browser.newPage();
  await openAndWait(page, url, null);
  const header = await page.locator('#source-name').innerText();
  // The directory is called "campaign", the campaign file names it "web-live".
  assert.equal(header, 'campaign (web-live)');
  assert.equal(header.match(/campaign/g).length, 1, header);
  await page.close();
}

async function urlTimeIsHonoured({ browser, url, trials }) {
  const page = await browser.newPage();
  const errors = watchErrors(page);
  const [a, b] = trials;
  const grasp = await instantOf(url, b, 'grasp');
  const t1 = Number((grasp + 0.123).toFixed(3));
  await openAndWait(page, `${url}#trial=${b}&t=${t1}`, b);
  await expectShownAt(page, url, b, t1);
  const t2 = Number((grasp / 2).toFixed(3));
  await page.evaluate((h) => (location.hash = h), `#trial=${b}&t=${t2}`);
  await waitForState(page, (t) => window.graspsimViewer.state.time === t, `time ${t2} after a hash edit`, t2);
  await expectShownAt(page, url, b, t2);
  const t3 = Number((grasp - 0.25).toFixed(3));
  await page.evaluate((h) => (location.hash = h), `#trial=${a}&t=${t3}`);
  await waitForTrial(page, a);
  await expectShownAt(page, url, a, t3);
  // The viewer writes the time it shows into the URL (within half a second): a reload keeps it.
  await page.waitForFunction((t) => location.hash.endsWith(`&t=${t.toFixed(3)}`), t3, { timeout: 5000 });
  await page.reload();
  await waitForTrial(page, a);
  await expectShownAt(page, url, a, t3);
  assert.deepEqual(errors, []);
  await page.close();
}

async function keysStepFrames({ browser, url, trials }) {
  const page = await browser.newPage();
  const errors = watchErrors(page);
  const id = trials[0];
  await openAndWait(page, `${url}#trial=${id}`, id);
  assert.match(await page.locator('#keys-help').innerText(), /, or ← one recorded frame back · \. or → one frame forward/);
  const times = (await framesAround(url, id, await instantOf(url, id, 'grasp'))).map((f) => f.t);
  await showInstant(page, 'grasp');
  const frameTime = () => page.evaluate(() => window.graspsimViewer.state.frameTime);
  const i = times.indexOf(await frameTime());
  assert.ok(i > 2 && i < times.length - 3, `the grasp frame among ${times.length} recorded around it`);
  for (const [key, k] of [['Period', 1], ['ArrowRight', 2], ['Comma', 1], ['ArrowLeft', 0], ['ArrowLeft', -1]]) {
    await page.keyboard.press(key);
    assert.equal(await frameTime(), times[i + k], `after ${key}`);
    assert.equal(await page.evaluate(() => window.graspsimViewer.state.time), times[i + k], 'the timeline follows');
  }
  await page.locator('#play').click();
  await page.keyboard.press('Period');
  const stepped = await frameTime();
  await page.waitForTimeout(300);
  assert.equal(await frameTime(), stepped, 'stepping paused playback');
  assert.equal(await page.locator('#play').innerText(), '▶');
  await page.locator('#speed').focus(); // a list keeps its arrow keys
  await page.keyboard.press('ArrowRight');
  assert.equal(await frameTime(), stepped, 'no step while the speed list has the focus');
  assert.deepEqual(errors, []);
  await page.close();
}

export const getJson = async (url) => (await fetch(url)).json();

// result.json's instant [s] of trial `id`.
export const instantOf = async (url, id, instant) =>
  (await getJson(`${url}api/trials/${encodeURIComponent(id)}`)).result.instants[instant];

// Every recorded frame within 50 ms of t, from the server.
export const framesAround = async (url, id, t) =>
  (await getJson(`${url}api/trials/${encodeURIComponent(id)}/frames?from=${t - 0.05}&to=${t + 0.05}`)).frames;

// The viewer shows trial `id` at time t: the timeline, the label, and the recorded frame
// nearest to t.
async function expectShownAt(page, url, id, t) {
  const near = await framesAround(url, id, t);
  const nearest = near.reduce((best, f) => (Math.abs(f.t - t) < Math.abs(best.t - t) ? f : best));
  const state = await page.evaluate(() => window.graspsimViewer.state);
  assert.equal(state.trial, id);
  assert.equal(state.time, t, 'the time from the URL');
  assert.equal(state.frameTime, nearest.t, 'the recorded frame nearest to it');
  assert.match(await page.locator('#time-label').innerText(), new RegExp(`^t = ${t.toFixed(3)} `));
}

// Goes to `url` and waits until trial `id` is shown with all its frames.
async function openAndWait(page, url, id) {
  await page.goto(url);
  await waitForTrial(page, id);
}

// Waits until trial `id` (null: whichever the viewer opens) shows a frame, and with allFrames
// until all its frames are loaded.
export async function waitForTrial(page, id, allFrames = true) {
  await waitForState(page, ([want, all]) => {
    const s = window.graspsimViewer?.state;
    return (want === null || s?.trial === want) && s?.sceneLoaded && s.frameTime !== null && (s.framesLoaded || !all);
  }, `trial ${id} loaded`, [id, allFrames], { polling: 20 });
  await nextRender(page);
}

// Two animation frames: the one that renders the shown frame has run.
export const nextRender = (page) =>
  page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));

export const stats = (page) => page.evaluate(() => window.graspsimViewer.stats());

async function showInstant(page, instant) {
  await page.locator(`.marker[data-instant="${instant}"]`).click();
  await nextRender(page);
}

// Frames replaced one after the other (contacts, arrows and pad cells re-posed) add no GPU objects.
async function expectFlatWhileStepping(page) {
  await showInstant(page, 'first_touch');
  const before = await stats(page);
  for (let i = 0; i < 12; ++i) await page.keyboard.press('Period');
  await nextRender(page);
  const after = await stats(page);
  assert.ok((await page.evaluate(() => window.graspsimViewer.state.frameTime)) > 0, 'stepped');
  assert.equal(after.geometries, before.geometries, 'geometries after stepping 12 frames from the first touch');
  assert.equal(after.textures, before.textures, 'textures after stepping');
}
