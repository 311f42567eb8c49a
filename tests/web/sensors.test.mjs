// The range and switch sensors in the viewer: `graspsim sim` on the bundled sensor bench
// (assets/scenes/sensor_bench.xml: the SDH closing on a rod with a wrist range sensor, a line
// scanner, an overhead 3D scanner and fingertip switches) is served, and what the page draws at a
// time must be the recording's newest sample of each sensor at that time: as many points as the
// scan's hits, as many scan rays as the line scan's hits, the range ray as long as the range, the
// switch markers coloured by their state (off while the hand is open, on once it holds the rod).
import assert from 'node:assert/strict';
import { rmSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, describe, test } from 'node:test';
import {
  buildViewer, dragTimeline, launchBrowser, makeTempDir, repo, requirePrerequisites, run, startServer, waitForState, watchErrors,
} from './harness.mjs';

const SWITCH_ON = '#2ca02c';
const SWITCH_OFF = '#8c8c8c';
let graspsim, work, browser, server;

before(async () => {
  graspsim = requirePrerequisites();
  work = makeTempDir('graspsim-web-sensors-');
  const webRoot = buildViewer(join(work, 'dist'));
  const out = join(work, 'sim');
  const close = ['sdh_f1_proximal_joint=1.2', 'sdh_f2_proximal_joint=1.2', 'sdh_thumb_proximal_joint=1.2'];
  run(graspsim, ['sim', join(repo, 'assets', 'scenes', 'sensor_bench.xml'), '--engine', 'ode', '--duration', '2.5', '--out', out,
    '--set', 'sdh_knuckle=1.0472', ...close.flatMap((m) => ['--move', m])], 'graspsim sim');
  server = await startServer(graspsim, out, webRoot);
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  await server?.stop();
  if (work) rmSync(work, { recursive: true, force: true });
});

// Per sensor the newest sample in the frames up to the one nearest t (what the page must draw).
function newestAt(frames, t, count) {
  let k = 0;
  for (let i = 1; i < frames.length; ++i) if (Math.abs(frames[i].t - t) < Math.abs(frames[k].t - t)) k = i;
  const out = new Array(count).fill(null);
  for (let i = k; i >= 0; --i) for (const s of frames[i].sensors ?? []) out[s.sensor] ??= s;
  return out;
}

describe('sensors drawn from a recording', () => {
  let page, errors, scene, frames;

  before(async () => {
    const id = (await (await fetch(`${server.url}api/trials`)).json())[0].id;
    scene = await (await fetch(`${server.url}api/trials/${id}/scene`)).json();
    frames = (await (await fetch(`${server.url}api/trials/${id}/frames`)).json()).frames;
    page = await browser.newPage();
    errors = watchErrors(page);
    await page.goto(server.url);
    await waitForState(page, () => window.graspsimViewer?.state.framesLoaded, 'all frames to load');
  });

  after(() => page?.close());

  async function drawnAt(t) {
    await dragTimeline(page, t);
    await waitForState(page, (want) => Math.abs(window.graspsimViewer.state.time - want) < 1e-6, `time ${t}`, t);
    return page.evaluate(() => window.graspsimViewer.sensors());
  }

  test('the scene declares all four kinds and the recording holds their samples', () => {
    assert.deepEqual(scene.sensors.map((s) => s.kind).sort(), ['line_scanner', 'range1d', 'scanner3d', 'switch', 'switch', 'switch']);
    const kinds = new Set(frames.flatMap((f) => (f.sensors ?? []).map((s) => s.kind)));
    assert.equal(kinds.size, 4, `kinds sampled: ${[...kinds]}`);
  });

  for (const t of [0, 2.4]) {
    test(`at t = ${t} s every sensor view matches the recording`, async () => {
      const drawn = await drawnAt(t);
      const want = newestAt(frames, t, scene.sensors.length);
      assert.equal(drawn.length, scene.sensors.length);
      drawn.forEach((d, i) => {
        const s = want[i];
        assert.ok(s, `${d.name} has a sample by ${t} s`);
        assert.ok(d.visible, `${d.name} is drawn`);
        assert.equal(d.t, s.t, `${d.name}: the newest sample is drawn`);
        if (d.kind === 'scanner3d') {
          assert.equal(d.points, s.points.length / 3);
          assert.ok(d.points > 100, `${d.points} scan points`);
        } else if (d.kind === 'line_scanner') {
          assert.equal(d.rays, s.ranges.filter((r) => r !== null).length);
          assert.ok(d.rays > 0);
        } else if (d.kind === 'range1d') {
          const length = s.range ?? scene.sensors[i].max_range;
          assert.ok(Math.abs(d.length - length) < 1e-6, `range ray ${d.length} m, recorded ${s.range}`);
        } else if (d.kind === 'switch') {
          assert.equal(d.on, s.on);
          assert.equal(d.colour, s.on ? SWITCH_ON : SWITCH_OFF);
        }
      });
    });
  }

  test('the switches turn from off (hand open) to on (hand closed on the rod)', async () => {
    const open = (await drawnAt(0)).filter((d) => d.kind === 'switch');
    assert.ok(open.every((d) => d.colour === SWITCH_OFF), JSON.stringify(open));
    const closed = (await drawnAt(2.4)).filter((d) => d.kind === 'switch');
    assert.ok(closed.some((d) => d.colour === SWITCH_ON), JSON.stringify(closed));
  });

  // Playback with the sensors drawn and hidden: the frames drawn and the main-thread time per
  // frame, logged for the notes (the frame-rate target is web.viewer's, on a trial).
  test('playback with and without the sensors drawn', async () => {
    const play = async () => page.evaluate(async () => {
      const v = window.graspsimViewer;
      const button = document.getElementById('play');
      v.renderTiming(true);
      button.click();
      const start = performance.now();
      let ticks = 0;
      await new Promise((ok) => {
        const tick = (t) => (++ticks, t - start < 1500 ? requestAnimationFrame(tick) : ok());
        requestAnimationFrame(tick);
      });
      button.click();
      const r = v.renderTiming(true);
      const seconds = (performance.now() - start) / 1000;
      return { fps: ticks / seconds, renders: r.frames / seconds, msPerFrame: (r.renderMs + r.showMs) / Math.max(1, r.frames) };
    });
    await drawnAt(0);
    const shown = await play();
    await page.locator('#show-sensors').uncheck();
    await drawnAt(0);
    const hidden = await play();
    await page.locator('#show-sensors').check();
    console.log(`playback, sensors drawn: ${JSON.stringify(shown)}; hidden: ${JSON.stringify(hidden)}`);
    assert.ok(shown.renders > 0 && hidden.renders > 0);
  });

  test('the sensors toggle hides and shows them', async () => {
    await page.locator('#show-sensors').uncheck();
    assert.ok((await page.evaluate(() => window.graspsimViewer.sensors())).every((d) => !d.visible));
    await page.locator('#show-sensors').check();
    assert.ok((await page.evaluate(() => window.graspsimViewer.sensors())).every((d) => d.visible));
    assert.deepEqual(errors, []);
  });
});
