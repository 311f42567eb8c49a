// Two engines side by side in the browser viewer: a one-trial campaign (the block, support 0,
// case 1) run on ODE and MuJoCo, served by `graspsim serve`. The URL, the trial list's ⇆ and the
// engine list by the title open both runs in two canvases on one timeline; each view shows its
// own recording's frame at the timeline's time (a shorter one holds its last frame), the
// frame-stepping keys and play drive both, and leaving the mode gives back the companion view's
// GPU objects. Run by CTest (web.sidebyside) with node's test runner.
import assert from 'node:assert/strict';
import { cpSync, readFileSync, rmSync, statSync, truncateSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, describe, test } from 'node:test';
import {
  artifactsDir, buildViewer, dragTimeline, heapUsedAfterGc, launchBrowser, makeTempDir, requirePrerequisites, runCampaign, startServer,
  waitForState, watchErrors, writeCampaignFile,
} from './harness.mjs';
import { framesAround, getJson, nextRender, stats, waitForTrial } from './campaign-viewer.mjs';
import { measurePlayback } from './inspector.mjs';
import { expectPadsSideBySide, expectPanelsSingle, expectPlanShownOnce, expectResultsSideBySide } from './side-by-side-panels.mjs';

const POSE_TOLERANCE = 1e-9; // [m] the pose shown is the recording's own, as the server sends it
const ENGINES = ['ode', 'mujoco'];
// Growth of the JS heap allowed over two rounds into and out of side by side [bytes]: far below
// the companion's scene and frames (several MB), above V8's own drift (as campaign-viewer.mjs).
const HEAP_GROWTH_MAX = 1.5e6;

let work, browser, server, page, errors;
const ctx = {}; // graspsim, webRoot, dir (the campaign), url, ids {ode, mujoco}, results, scenes

before(async () => {
  const graspsim = requirePrerequisites();
  work = makeTempDir('graspsim-web-sbs-');
  const webRoot = buildViewer(join(work, 'dist'));
  Object.assign(ctx, { graspsim, webRoot });
  const file = writeCampaignFile(work, {
    name: 'web-engines', objects: ['block'], supports: [0], cases: [1], seeds: [1], engines: ENGINES, reports: false,
  });
  const dir = runCampaign(graspsim, file, join(work, 'campaign'));
  ctx.dir = dir;
  server = await startServer(graspsim, dir, webRoot);
  ctx.url = server.url;
  const listed = await getJson(`${ctx.url}api/trials`);
  ctx.ids = Object.fromEntries(ENGINES.map((e) => [e, listed.find((t) => t.engine === e)?.id]));
  ctx.results = {};
  ctx.scenes = {};
  for (const e of ENGINES) {
    ctx.results[e] = (await getJson(`${ctx.url}api/trials/${ctx.ids[e]}`)).result;
    ctx.scenes[e] = await getJson(`${ctx.url}api/trials/${ctx.ids[e]}/scene`);
  }
  browser = await launchBrowser();
  page = await browser.newPage();
  errors = watchErrors(page);
});

after(async () => {
  await browser?.close();
  await server?.stop();
  if (work) rmSync(work, { recursive: true, force: true });
});

const sideBySide = () => page.evaluate(() => window.graspsimViewer.sideBySide());
const sliderTime = () => page.locator('#timeline').evaluate((el) => Number(el.value));

async function waitForBothViews() {
  await waitForState(page, () => {
    const views = window.graspsimViewer.sideBySide();
    return views?.every((v) => v.framesLoaded && v.frameTime !== null);
  }, 'both engines\' frames loaded side by side', null, { polling: 20 });
  await nextRender(page);
}

const drag = (t) => dragTimeline(page, t);

// Each view shows the timeline's time and, of its own recording, the frame nearest to it (the
// last one past its end), with the object where that frame has it.
async function expectBothAt(t) {
  const views = await sideBySide();
  // The range input keeps its value as a string rounded in the last digit; the timeline's time is
  // the exact number both views are given.
  const slider = await sliderTime();
  const time = await page.evaluate(() => window.graspsimViewer.state.time);
  assert.ok(Math.abs(slider - t) < 1e-9 && Math.abs(time - slider) < 1e-9, `slider at ${slider}, timeline ${time}, for ${t}`);
  for (const [k, engine] of ENGINES.entries()) {
    const v = views[k];
    assert.equal(v.engine, engine);
    assert.equal(v.time, time, `${engine} view's time`);
    const scene = ctx.scenes[engine];
    const near = await framesAround(ctx.url, ctx.ids[engine], Math.min(t, scene.frames.t_end));
    const want = near.reduce((best, f) => (Math.abs(f.t - t) < Math.abs(best.t - t) ? f : best));
    assert.equal(v.frameTime, want.t, `${engine}: the recorded frame nearest to ${t}`);
    const object = scene.bodies.findIndex((b) => b.name === 'block');
    const error = Math.hypot(...v.objectPose.slice(0, 3).map((x, i) => x - want.poses[object][i]));
    assert.ok(error <= POSE_TOLERANCE, `${engine}: object ${error} m from its recording at ${t}`);
  }
  return views;
}

describe('two engines side by side', () => {
  let single; // renderer counts of the single view at the grasp

  test('the URL opens the trial on ode and mujoco in two labelled canvases', async () => {
    const { ode } = ctx.ids;
    const grasp = ctx.results.ode.instants.grasp;
    await page.goto(`${ctx.url}#trial=${ode}&t=${grasp}`);
    await waitForTrial(page, ode);
    ctx.singleFps = (await measurePlayback(page, 2000)).fps;
    await drag(grasp);
    await nextRender(page);
    // Counted as the rounds below count after leaving: at the grasp, drawn (objects that were
    // never drawn, such as force arrows before the first touch, are not uploaded yet).
    single = await stats(page);
    assert.equal(await page.locator('#views3d canvas').count(), 1);
    await page.evaluate((h) => (location.hash = h), `#trial=${ode}&engines=${ENGINES.join(',')}&t=${grasp}`);
    await waitForBothViews();
    const canvases = await page.locator('#views3d canvas').evaluateAll((cs) => cs.map((c) => c.getBoundingClientRect().width));
    assert.equal(canvases.length, 2, 'two canvases');
    assert.ok(Math.abs(canvases[0] - canvases[1]) <= 4, `canvas widths ${canvases}`);
    for (const [k, engine] of ENGINES.entries()) {
      const label = await page.locator(k ? '#view3d-b-label' : '#view3d-label').innerText();
      const { outcome, metrics } = ctx.results[engine];
      assert.equal(label, `${engine} ${outcome} ε ${metrics.epsilon.toFixed(3)} · slip ${(metrics.slip * 1000).toFixed(1)} mm`);
    }
    await expectBothAt(grasp);
    const inBoth = await stats(page);
    console.log(`GPU objects: single view ${JSON.stringify(single)}; side by side ${JSON.stringify(inBoth)}`);
    assert.ok(inBoth.companion.geometries > 0 && inBoth.geometries === single.geometries + inBoth.companion.geometries);
  });

  test('one timeline: both views at the slider\'s time, each at its own recording\'s pose', async () => {
    const { instants } = ctx.results.ode;
    const ends = ENGINES.map((e) => ctx.scenes[e].frames.t_end);
    console.log(`recordings end at ${ends.join(' s and ')} s`);
    const late = Math.max(...ends);
    let lifted = null;
    for (const t of [0.25, instants.first_touch, instants.after_lift, late]) {
      await drag(t);
      await nextRender(page);
      const views = await expectBothAt(t);
      if (t === instants.after_lift) lifted = views;
    }
    // The engines' runs differ: showing one recording twice would not pass above.
    const apart = Math.hypot(...[0, 1, 2].map((i) => lifted[0].objectPose[i] - lifted[1].objectPose[i]));
    console.log(`after the lift the engines hold the block ${(apart * 1000).toFixed(2)} mm apart`);
    assert.ok(apart > 1e-7, `poses ${JSON.stringify(lifted.map((v) => v.objectPose))}`);
  });

  test('the result, plan and tactile panels show both runs, the pads at the timeline\'s time', async () => {
    await expectResultsSideBySide(page, ENGINES, ctx.results);
    await expectPlanShownOnce(page, ENGINES);
    const { instants } = ctx.results.ode;
    for (const t of [instants.grasp, (instants.grasp + instants.after_lift) / 2]) {
      await drag(t);
      await nextRender(page);
      await expectBothAt(t);
      await expectPadsSideBySide(page, ctx, ENGINES);
    }
    // The side panels are taller than the page: each shot scrolls its panel into view.
    await page.locator('#side-panels > .panel').nth(0).screenshot({ path: join(artifactsDir(), 'web-viewer-side-by-side-result.png') });
    await page.locator('#side-panels > .panel').nth(1).screenshot({ path: join(artifactsDir(), 'web-viewer-side-by-side-plan.png') });
    await page.locator('#tactile-panel').screenshot({ path: join(artifactsDir(), 'web-viewer-side-by-side-pads.png') });
  });

  test('the frame keys and play move both views', async () => {
    await drag(ctx.results.ode.instants.grasp);
    for (const key of ['Period', 'Period', 'Comma', 'ArrowRight']) {
      const before = await sliderTime();
      await page.keyboard.press(key);
      const t = await sliderTime();
      assert.ok(key === 'Comma' ? t < before : t > before, `${key}: ${before} → ${t}`);
      await expectBothAt(t);
    }
    // Play from the first touch, 6 s before the end: on a loaded machine the two clicks can be
    // seconds apart, and a play that reaches the end stops there, so the second click would start
    // it again from 0 (seen with 3 s left from the grasp instant under a parallel ctest).
    await drag(ctx.results.ode.instants.first_touch);
    const t0 = await sliderTime();
    await page.locator('#play').click();
    await page.waitForTimeout(400);
    await page.locator('#play').click();
    await nextRender(page);
    const t1 = await sliderTime();
    assert.ok(t1 > t0, `played from ${t0} to ${t1}`);
    await expectBothAt(t1);
    const r = await measurePlayback(page, 2000);
    console.log(`playback: ${r.fps.toFixed(1)} fps side by side, ${ctx.singleFps.toFixed(1)} fps in one view (by requestAnimationFrame, software WebGL)`);
    assert.ok(r.frames >= 3, `${r.frames} frames rendered while playing side by side`);
    await expectBothAt(await sliderTime());
  });

  test('a screenshot of the two views at the grasp', async () => {
    await drag(ctx.results.ode.instants.grasp);
    await nextRender(page);
    await page.waitForTimeout(200);
    await page.screenshot({ path: join(artifactsDir(), 'web-viewer-side-by-side.png') });
  });

  test('one camera: orbiting the right view turns the left one too', async () => {
    const onScreen = () => page.evaluate(() => window.graspsimViewer.objectOnScreen());
    const before = await onScreen();
    const box = await page.locator('#view3d-b-canvas').boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 80, box.y + box.height / 2, { steps: 5 });
    await page.mouse.up();
    await nextRender(page);
    const after = await onScreen();
    const moved = Math.hypot(after.x - before.x, after.y - before.y);
    assert.ok(moved > 10, `the left view's object moved ${moved.toFixed(1)} px on screen`);
  });

  test('leaving, and entering again from the trial list, gives back the companion\'s GPU objects and memory', async () => {
    const grasp = ctx.results.ode.instants.grasp;
    const cdp = await page.context().newCDPSession(page);
    const heap = [];
    const leftOwn = []; // the left view's own geometries just before leaving, per round
    for (let round = 0; round < 4; ++round) {
      await drag(grasp);
      await nextRender(page);
      const both = await stats(page);
      leftOwn.push(both.geometries - both.companion.geometries);
      await page.locator('#compare-engine').selectOption('');
      await waitForState(page, () => window.graspsimViewer.sideBySide() === null, 'side by side left');
      await drag(grasp);
      await nextRender(page);
      const now = await stats(page);
      assert.equal(await page.locator('#views3d canvas').count(), 1, 'one canvas');
      // Everything the companion uploaded is released; the left view keeps what it had (its pools
      // may have grown since the single-view count above, when later frames were drawn).
      assert.equal(now.geometries, leftOwn[round], `geometries after leaving (round ${round})`);
      assert.equal(leftOwn[round], leftOwn[0], `the left view's geometries do not grow (round ${round})`);
      assert.ok(now.geometries <= single.geometries + 2, `${now.geometries} geometries after leaving, ${single.geometries} before entering`);
      assert.equal(now.textures, single.textures, 'textures after leaving');
      assert.match(await page.evaluate(() => location.hash), /^#trial=[^&]+&t=/, 'the URL without engines');
      await expectPanelsSingle(page);
      heap.push(await heapUsedAfterGc(cdp));
      await page.locator('#trial-list tbody tr', { hasText: ctx.ids.ode }).locator('.compare-button').click();
      await waitForBothViews();
      assert.match(await page.evaluate(() => location.hash), /&engines=ode,mujoco/);
      await expectResultsSideBySide(page, ENGINES, ctx.results);
    }
    console.log(`JS heap after leaving side by side, rounds 1-4: ${heap.map((b) => (b / 1e6).toFixed(2)).join(', ')} MB`);
    assert.ok(heap[3] - heap[1] < HEAP_GROWTH_MAX, `the JS heap grew by ${heap[3] - heap[1]} bytes from round 2 to 4`);
    assert.equal(await page.locator('#disagree-panel').isVisible(), true);
    assert.equal(await page.locator('#disagree-count').innerText(), '0 of 1 trials');
    assert.deepEqual(errors, []);
  });
});

// The tiny campaign's engines agree; in this copy MuJoCo's run says it dropped the block: its
// result.json, its results.jsonl line and summary.json (its real runs otherwise, in summary.json's
// format of grasp/campaign/summary_json.cc), so that the "Engines disagree" panel has a row to
// open and the result panel an outcome to mark, and its MuJoCo recording is cut at 60 % of its
// bytes (as a run that dies leaves it: docs/recording-format.md), so that its view is the shorter one.
describe('an "Engines disagree" row', () => {
  test('opens the run that succeeded and the one that failed side by side; the shorter holds its last frame', async () => {
    const dir = join(work, 'disagreeing', 'campaign');
    cpSync(ctx.dir, dir, { recursive: true });
    for (const file of [join('trials', ctx.ids.mujoco, 'recording.gsrec'), join('recordings', `${ctx.ids.mujoco}.gsrec`)]) {
      truncateSync(join(dir, file), Math.floor(statSync(join(dir, file)).size * 0.6));
    }
    const summary = JSON.parse(readFileSync(join(dir, 'summary.json'), 'utf8'));
    const runs = Object.fromEntries(ENGINES.map((e) => [e, { trial: ctx.ids[e], outcome: e === 'mujoco' ? 'object_dropped' : 'success' }]));
    summary.engines.disagreements = [{ trial: 'block_s0_c1_seed1', agree: false, runs }];
    writeFileSync(join(dir, 'summary.json'), JSON.stringify(summary));
    const results = { ...ctx.results, mujoco: sayDropped(dir, ctx.ids.mujoco) };
    const other = await startServer(ctx.graspsim, dir, ctx.webRoot);
    try {
      const p = await browser.newPage();
      const pageErrors = watchErrors(p);
      await p.goto(other.url);
      const row = p.locator('#disagree-list tr[data-label="block_s0_c1_seed1"]');
      assert.match(await row.innerText(), /mujoco\s+object_dropped\s+ode\s+success/);
      await row.click();
      await waitForState(p, () => window.graspsimViewer?.sideBySide()?.every((v) => v.framesLoaded), 'the row opened side by side');
      const views = await p.evaluate(() => window.graspsimViewer.sideBySide());
      assert.deepEqual(views.map((v) => v.trial), [ctx.ids.ode, ctx.ids.mujoco]);
      assert.equal(await p.locator('#views3d canvas').count(), 2);
      await waitForState(p, () => document.querySelector('#metrics table.compare'), 'both results');
      await expectResultsSideBySide(p, ENGINES, results);
      await expectShorterHolds(p, other.url);
      assert.deepEqual(pageErrors, []);
      await p.close();
    } finally {
      await other.stop();
    }
  });
});

// Rewrites trial `id`'s outcome in campaign `dir` (result.json and its results.jsonl line) as
// object_dropped; returns the new result.json.
function sayDropped(dir, id) {
  const file = join(dir, 'trials', id, 'result.json');
  const result = { ...JSON.parse(readFileSync(file, 'utf8')), outcome: 'object_dropped' };
  writeFileSync(file, JSON.stringify(result));
  const lines = readFileSync(join(dir, 'results.jsonl'), 'utf8').split('\n').filter(Boolean).map((l) => JSON.parse(l));
  const rewritten = lines.map((l) => (l.trial === id ? { ...l, outcome: 'object_dropped' } : l));
  writeFileSync(join(dir, 'results.jsonl'), rewritten.map((l) => JSON.stringify(l)).join('\n') + '\n');
  return result;
}

// Past the end of the cut MuJoCo recording, its view holds its last frame while ODE's goes on; the
// timeline spans ODE's.
async function expectShorterHolds(p, url) {
  const [odeEnd, mujocoEnd] = await Promise.all(ENGINES.map(async (e) => (await getJson(`${url}api/trials/${ctx.ids[e]}/scene`)).frames.t_end));
  console.log(`cut recordings end at ${odeEnd} s (ode) and ${mujocoEnd} s (mujoco)`);
  assert.ok(mujocoEnd < odeEnd - 1, `mujoco's cut recording ends at ${mujocoEnd} s, ode's at ${odeEnd} s`);
  assert.equal(Number(await p.locator('#timeline').getAttribute('max')), odeEnd);
  const t = (mujocoEnd + odeEnd) / 2;
  await dragTimeline(p, t);
  await nextRender(p);
  const [ode, mujoco] = await p.evaluate(() => window.graspsimViewer.sideBySide());
  const time = await p.evaluate(() => window.graspsimViewer.state.time);
  assert.deepEqual([ode.time, mujoco.time], [time, time]);
  assert.ok(Math.abs(ode.frameTime - t) < 0.01, `ode shows ${ode.frameTime} s at ${t} s`);
  assert.equal(mujoco.frameTime, mujocoEnd, 'mujoco holds its last frame');
}
