// The browser viewer against the real `graspsim serve` on a real trial (block, ODE): the page
// must show the trial and its outcome, draw the scene, move the object along the timeline, show
// tactile heatmaps at the grasp, and survive a trial without a recording. Run by CTest
// (tests/web/CMakeLists.txt) with node's test runner.
import assert from 'node:assert/strict';
import { cpSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { after, before, describe, test } from 'node:test';
import {
  artifactsDir, buildViewer, dragTimeline, launchBrowser, makeTempDir, repo, requirePrerequisites, run, runCampaign, startServer,
  startServing, waitForState, watchErrors, writeCampaignFile,
} from './harness.mjs';
import { describeCampaignViewer } from './campaign-viewer.mjs';
import { expectInspectorMatchesPlan, measurePlayback } from './inspector.mjs';
import { canvasStats, hueOf, padStats } from './pixels.mjs';
import { tracePlayback } from './playback-trace.mjs';

let graspsim, work, webRoot, trialDir, browser, campaignFile, campaignDir;
const servers = [];

before(async () => {
  graspsim = requirePrerequisites();
  work = makeTempDir('graspsim-web-');
  webRoot = buildViewer(join(work, 'dist'));
  trialDir = join(work, 'trial');
  // A blind volume 1 cm taller than the paper set's (0.10 m) makes the planner reject candidates
  // for collisions too, which the approach inspector must show; the block is still grasped.
  const planner = join(work, 'planner.json');
  writeFileSync(planner, JSON.stringify({ zmax: 0.11 }));
  run(graspsim, ['trial', '--object', 'block', '--engine', 'ode', '--config', planner, '--out', trialDir], 'graspsim trial');
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  await Promise.all(servers.map((s) => s.stop()));
  if (work) rmSync(work, { recursive: true, force: true });
});

async function serve(dir) {
  const s = await startServer(graspsim, dir, webRoot);
  servers.push(s);
  return s;
}

describe('viewer on a recorded trial', () => {
  let page, errors, server, result, scene;
  const frameAnswers = []; // every /frames answer the page received: {url, count, truncated}

  before(async () => {
    server = await serve(trialDir);
    const id = (await (await fetch(`${server.url}api/trials`)).json())[0].id;
    result = (await (await fetch(`${server.url}api/trials/${id}`)).json()).result;
    scene = await (await fetch(`${server.url}api/trials/${id}/scene`)).json();
    page = await browser.newPage();
    errors = watchErrors(page);
    page.on('response', async (r) => {
      if (!r.url().includes('/frames?')) return;
      const body = await r.json().catch(() => null);
      frameAnswers.push({ url: r.url(), count: body?.count, truncated: body?.truncated });
    });
    const start = Date.now();
    await page.goto(server.url);
    await waitForState(page, () => window.graspsimViewer?.state.framesLoaded, 'all frames to load');
    console.log(`page loaded with ${scene.frames.count} frames in ${((Date.now() - start) / 1000).toFixed(1)} s`);
  });

  after(() => page?.close());

  test('the trial list shows the trial with its outcome', async () => {
    const row = page.locator('#trial-list tbody tr', { hasText: result.trial });
    await row.waitFor();
    assert.equal(await row.locator('.outcome').innerText(), result.outcome);
    assert.match(await row.locator('.outcome').getAttribute('class'), /outcome-ok/);
    assert.equal(await page.locator('#trial-outcome').innerText(), result.outcome);
    assert.ok((await page.locator('#metrics').innerText()).includes('force closure'));
    for (const name of ['report.png', 'camera.png']) {
      const href = await page.locator('#trial-links a', { hasText: name }).getAttribute('href');
      const image = await page.request.get(new URL(href, server.url).href);
      assert.equal(image.status(), 200, name);
      assert.equal(image.headers()['content-type'], 'image/png', name);
    }
  });

  test('frames come in chunks of at most 2000 and add up to the recording', async () => {
    const state = await page.evaluate(() => window.graspsimViewer.state);
    assert.equal(state.frames, scene.frames.count);
    assert.ok(frameAnswers.length >= 1, 'frames were requested');
    for (const a of frameAnswers) {
      assert.match(a.url, /from=.*&to=.*&stride=/);
      assert.ok(a.count >= 1 && a.count <= 2000, `${a.url}: ${a.count} frames`);
    }
  });

  test('the 3D view is drawn: several colours, the object among them', async () => {
    const object = scene.bodies.find((b) => b.name === result.object);
    assert.ok(object, `scene has a body named ${result.object}`);
    const objectHue = hueOf(object.geoms[0].color);
    const stats = await canvasStats(page, '#view3d-canvas', objectHue);
    assert.ok(stats.distinct >= 8, `only ${stats.distinct} distinct colours: ${JSON.stringify(stats)}`);
    assert.ok(stats.objectPixels >= 200, `object colour (hue ${objectHue.toFixed(0)}°) on ${stats.objectPixels} pixels`);
  });

  test('the timeline moves the object: grasp vs after lift', async () => {
    const { grasp, after_lift: afterLift } = result.instants;
    await page.locator('.marker[data-instant="grasp"]').click();
    await waitForState(page, (t) => Math.abs(window.graspsimViewer.state.time - t) < 1e-6, 'the grasp instant', grasp);
    const atGrasp = await viewAt(page);
    assert.match(atGrasp.label, new RegExp(`^t = ${grasp.toFixed(3)} `));

    await dragTimeline(page, afterLift);
    const lifted = await viewAt(page);
    assert.notEqual(lifted.label, atGrasp.label);
    assert.ok(Math.abs(lifted.frameTime - afterLift) < 0.02, `frame at ${lifted.frameTime} for ${afterLift}`);
    const dz = lifted.objectZ - atGrasp.objectZ;
    assert.ok(dz > 0.08 && dz < 0.12, `object lifted by ${dz} m between the frames`);
    assert.ok(atGrasp.screen.y - lifted.screen.y > 15, `object drawn ${atGrasp.screen.y - lifted.screen.y} px higher`);
  });

  test('play advances the time at the chosen speed, pause stops it', async () => {
    await page.locator('.marker[data-instant="first_touch"]').click();
    // Timed inside the page: the clock that playback uses, without the driver's latency.
    const r = await page.evaluate(async () => {
      const v = window.graspsimViewer;
      const play = document.getElementById('play');
      const t0 = v.state.time;
      const w0 = performance.now();
      play.click();
      await new Promise((ok) => setTimeout(ok, 700));
      play.click();
      const wall = (performance.now() - w0) / 1000;
      const t1 = v.state.time;
      await new Promise((ok) => setTimeout(ok, 200));
      return { t0, t1, t2: v.state.time, wall };
    });
    const played = r.t1 - r.t0;
    assert.ok(played > 0.4 * r.wall && played < 1.2 * r.wall + 0.05, `played ${played} s in ${r.wall} s at 1x`);
    assert.equal(r.t2, r.t1, 'paused');
  });

  test('force arrows are drawn at the grasp and can be hidden', async () => {
    await page.locator('.marker[data-instant="grasp"]').click();
    await page.waitForTimeout(100);
    const ARROW_HUE = 0; // contacts.js draws forces on the object in red (#d62828)
    const withArrows = (await canvasStats(page, '#view3d-canvas', ARROW_HUE)).objectPixels;
    await page.locator('#show-forces').uncheck();
    await page.waitForTimeout(100);
    const without = (await canvasStats(page, '#view3d-canvas', ARROW_HUE)).objectPixels;
    await page.locator('#show-forces').check();
    console.log(`red pixels: ${withArrows} with arrows, ${without} without`);
    assert.ok(withArrows - without > 30, `red pixels with arrows ${withArrows}, without ${without}`);
  });

  test('the tactile heatmaps at the grasp are not uniform', async () => {
    await page.locator('.marker[data-instant="grasp"]').click();
    await page.waitForTimeout(100);
    const pads = await padStats(page);
    assert.equal(pads.length, 6, 'six pads');
    const touching = pads.filter((p) => p.distinct > 1);
    const fingers = new Set(touching.map((p) => p.name.match(/f1|f2|thumb/)?.[0]));
    assert.equal(fingers.size, 3, `pads with a pressure pattern: ${touching.map((p) => p.name).join(', ')}`);
    const forces = await page.locator('.pad-force').allInnerTexts();
    assert.ok(forces.some((f) => parseFloat(f) > 0.5), `pad forces ${forces}`);
  });

  test('the approach inspector draws what plan.json holds and steps through it by rank', async () => {
    const plan = (await (await fetch(`${server.url}api/trials/${result.trial}`)).json()).plan;
    await expectInspectorMatchesPlan(page, plan);
  });

  test('playback frame rate and the 3D view\'s work per frame', async () => {
    const r = await measurePlayback(page, 3000);
    console.log(`playback: ${r.fps.toFixed(1)} fps by requestAnimationFrame over ${r.seconds.toFixed(1)} s ` +
      `(longest gap ${r.worstGapMs.toFixed(0)} ms); per rendered frame ${r.workMs.toFixed(2)} ms on the main thread ` +
      `(render ${r.renderMs.toFixed(2)}, posing and heatmaps ${r.showMs.toFixed(2)}), ${r.calls} draw calls, ${r.triangles} triangles; ` +
      `${r.blankFps.toFixed(1)} fps on an empty page`);
    assert.ok(r.frames >= 3, `${r.frames} frames rendered while playing`);
    // What the viewer itself does per frame: printed above as a figure; asserted only against a
    // gross regression (three 60 Hz frames). On a loaded 2-core machine the software rasteriser
    // shares the cores with the rest of the suite: 18.4 ms was measured on a slow one while CTest
    // ran other tests beside this one, under 16.7 ms there in an earlier run.
    assert.ok(r.workMs < 3 * (1000 / 60), `${r.workMs} ms of main-thread work per frame`);
    // Where the rest of a frame goes (measured apart: tracing slows the frames it records).
    const trace = await tracePlayback(page, 2000);
    const share = (x) => `${((100 * x) / Math.max(trace.mainBusy, 1e-9)).toFixed(0)} %`;
    console.log(`traced playback, per frame over ${trace.frames} frames: renderer main thread busy ${trace.mainBusy.toFixed(1)} ms, ` +
      `of it ${trace.readPixels.toFixed(1)} ms (${share(trace.readPixels)}) waiting for the WebGL frame's pixels (GLES2::ReadPixels) ` +
      `and ${trace.animationFrame.toFixed(1)} ms (${share(trace.animationFrame)}) in the viewer's animation-frame callbacks; ` +
      `GPU process rasterising WebGL ${trace.gpuWebgl.toFixed(1)} ms`);
    assert.ok(trace.frames >= 3 && trace.mainBusy > 0, `a trace of ${trace.frames} frames`);
  });

  test('a screenshot; no console or page errors', async () => {
    await page.locator('.marker[data-instant="grasp"]').click();
    await page.waitForTimeout(200);
    await page.screenshot({ path: join(artifactsDir(), 'web-viewer-trial.png') });
    assert.deepEqual(errors, []);
  });
});

// Where the viewer shows the object now: time label, frame time, world z, canvas position.
async function viewAt(page) {
  await page.waitForTimeout(50); // one animation frame for the render
  return page.evaluate(() => {
    const v = window.graspsimViewer;
    const frame = v.currentFrame();
    const objectIndex = v.objectIndex();
    return {
      label: document.getElementById('time-label').textContent,
      frameTime: frame.t,
      objectZ: frame.poses[objectIndex][2],
      screen: v.objectOnScreen(),
    };
  });
}

// web/src/results.js, the viewer's only reader of result names, on the fixture's result.json.
describe('results.js reads result.json', () => {
  test('every field by name, with the outcome table of docs/campaign-format.md', async () => {
    const { OUTCOMES, readResult } = await import(pathToFileURL(join(repo, 'web', 'src', 'results.js')).href);
    const json = JSON.parse(readFileSync(join(trialDir, 'result.json'), 'utf8'));
    const r = readResult(json);
    assert.equal(r.trial, json.trial);
    assert.equal(r.outcome, json.outcome);
    assert.equal(r.caseId, json.case);
    assert.deepEqual([r.object, r.support, r.engine, r.seed], [json.object, json.support, json.engine, json.seed]);
    for (const k of ['f2d', 'slip', 'lift', 'epsilon', 'f', 't', 'volume']) assert.equal(r.metrics[k], json.metrics[k], k);
    assert.equal(r.metrics.forceClosure, json.metrics.force_closure);
    assert.equal(r.quality.contacts, json.quality.contacts);
    assert.equal(r.qualityBeforeLift.epsilon, json.quality_before_lift.epsilon);
    assert.deepEqual(r.instants, json.instants);
    assert.deepEqual(r.control, json.control);
    assert.deepEqual([r.simulatedTime, r.wallSeconds], [json.simulated_time, json.wall_seconds]);
    // An instant never reached is written as -1: read as null (no marker, "not reached").
    assert.equal(readResult({ ...json, instants: { ...json.instants, grasp: -1 } }).instants.grasp, null);
    const doc = readFileSync(join(repo, 'docs', 'campaign-format.md'), 'utf8');
    const sentence = doc.slice(doc.indexOf('Outcomes:')).split('\n\n')[0].replace(/\([^)]*\)/g, ''); // no asides
    const listed = [...sentence.matchAll(/`([a-z_]+)`/g)].map((m) => m[1]);
    assert.ok(listed.length >= 11, `outcomes found in the doc: ${listed}`);
    // Besides the outcomes, two states of the trial list: a trial still running, and a live session's
    // recording (graspsim live), which has no result.
    assert.deepEqual(Object.keys(OUTCOMES).sort(), [...listed, 'running', 'recorded'].sort());
  });
});

describe('viewer on a trial without a recording or plan', () => {
  test('shows the result and says what is missing', async () => {
    const dir = join(work, 'no-recording');
    cpSync(trialDir, dir, { recursive: true });
    rmSync(join(dir, 'recording.gsrec'));
    rmSync(join(dir, 'plan.json'));
    const server = await serve(dir);
    const page = await browser.newPage();
    const errors = watchErrors(page);
    await page.goto(server.url);
    const note = page.locator('#messages .message[data-key="recording"]');
    await note.waitFor({ timeout: 15000 });
    assert.match(await note.innerText(), /no recording/);
    assert.ok(await note.isVisible());
    assert.match(await page.locator('#view3d-empty').innerText(), /no recording/);
    assert.ok((await page.locator('#metrics').innerText()).includes('success'));
    assert.equal(await page.locator('#trial-list tbody tr').count(), 1);
    assert.match(await page.locator('#messages .message[data-key="plan"]').innerText(), /no plan\.json/);
    await page.screenshot({ path: join(artifactsDir(), 'web-viewer-no-recording.png') });
    assert.deepEqual(errors, []);
    await page.close();
  });
});

const kLiveTrials = 12; // the trials of writeLiveCampaign()

describe('viewer on a live campaign (graspsim run --serve)', () => {
  test('follows the running trial as its frames stream in, then lists every result', async () => {
    // Twelve block trials of about a second each (ODE, one worker): enough that the page, which
    // may load slowly while the rest of the suite keeps both cores busy, still finds one running
    // (four were once 12 s, and became 3 s as trials got faster). The finished campaign is the
    // fixture of the campaign tests below (a directory named "campaign", as `graspsim run` users
    // often call it).
    campaignFile = writeLiveCampaign();
    const live = await startServing(graspsim, ['run', campaignFile, '--out', join(work, 'campaign'), '--jobs', '1', '--serve', '--web', webRoot]);
    servers.push(live);
    const page = await browser.newPage();
    const errors = watchErrors(page);
    await page.goto(live.url);
    await waitForState(page, () => {
      const s = window.graspsimViewer?.state;
      return s?.live && s.sceneLoaded && s.frames > 5;
    }, 'a running trial shown with streamed frames');
    assert.equal(await page.locator('#live-badge').isVisible(), true);
    await expectNamedTrialKept(live.url, page);
    await page.waitForFunction((count) => {
      const rows = [...document.querySelectorAll('#trial-list tbody tr .outcome')];
      return rows.length === count && rows.every((r) => r.textContent !== 'running');
    }, kLiveTrials, { timeout: 60000 });
    const shown = await page.locator('#trial-list tbody .outcome').allInnerTexts();
    const listed = (await (await fetch(`${live.url}api/trials`)).json()).map((t) => t.outcome);
    assert.deepEqual(shown, listed, live.output());
    // The last trial, followed live, is reopened from disk when its result arrives: all of it.
    await waitForState(page, () => {
      const s = window.graspsimViewer.state;
      return !s.live && s.framesLoaded;
    }, 'the finished trial reloaded from its recording');
    const last = await page.evaluate(() => window.graspsimViewer.state);
    const scene = await (await fetch(`${live.url}api/trials/${last.trial}/scene`)).json();
    assert.equal(last.frames, scene.frames.count);
    assert.equal(await page.locator('#messages .message').count(), 0, await page.locator('#messages').innerText());
    await page.screenshot({ path: join(artifactsDir(), 'web-viewer-live.png') });
    assert.deepEqual(errors, []);
    await page.close();
    campaignDir = join(work, 'campaign');
  });
});

// Once a trial of the live campaign has finished, a page whose URL names it at a time keeps
// showing it there while the next trial runs and streams: "follow live" starts unchecked.
async function expectNamedTrialKept(url, livePage) {
  await livePage.waitForFunction(() => [...document.querySelectorAll('#trial-list tbody tr .outcome')]
    .some((r) => r.textContent !== 'running'), null, { timeout: 60000 });
  const listed = await (await fetch(`${url}api/trials`)).json();
  const finished = listed.find((t) => t.outcome !== 'running');
  if (!listed.some((t) => t.outcome === 'running')) console.log('note: no trial was running when the named trial opened');
  const page = await browser.newPage();
  const errors = watchErrors(page);
  const t = 1.5;
  await page.goto(`${url}#trial=${finished.id}&t=${t}`);
  await waitForState(page, (id) => {
    const s = window.graspsimViewer?.state;
    return s?.trial === id && s.framesLoaded;
  }, `trial ${finished.id} named in the URL`, finished.id);
  assert.equal(await page.locator('#follow-live').isChecked(), false);
  await page.waitForTimeout(500); // more live frames
  const s = await page.evaluate(() => window.graspsimViewer.state);
  assert.deepEqual([s.trial, s.time, s.live], [finished.id, t, false]);
  assert.deepEqual(errors, []);
  await page.close();
}

// The live test's campaign (kLiveTrials: 2 cases x 6 seeds of the block).
function writeLiveCampaign() {
  return writeCampaignFile(work, {
    name: 'web-live', objects: ['block'], supports: [0], cases: [1, 2], seeds: [1, 2, 3, 4, 5, 6], engine: 'ode', reports: false,
  });
}

// The finished campaign of the live test; run here (not served) when that test did not
// run or did not finish it.
function finishedCampaign() {
  if (campaignDir) return campaignDir;
  campaignDir = runCampaign(graspsim, campaignFile ?? writeLiveCampaign(), join(work, 'campaign-offline', 'campaign'));
  return campaignDir;
}

describeCampaignViewer(() => ({ browser, serve, campaignDir: finishedCampaign() }));
