// Checks of the viewer's approach inspector against plan.json, and the playback measurement,
// used by viewer.test.mjs on its recorded trial's page.
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { artifactsDir } from './harness.mjs';

const inspector = (page) => page.evaluate(() => window.graspsimViewer.inspector());

const near = (a, b, tol = 1e-6) => a.length === b.length && a.every((v, i) => Math.abs(v - b[i]) < tol);

// Presses "]" / "[" (with shift for ten) until the inspector selects `rank`.
async function stepToRank(page, rank) {
  for (;;) {
    const diff = rank - (await inspector(page)).selectedRank;
    if (diff === 0) return;
    const key = diff > 0 ? 'BracketRight' : 'BracketLeft';
    await page.keyboard.press(Math.abs(diff) >= 10 ? `Shift+${key}` : key);
  }
}

// The candidates drawn are plan.json's: one marker per verified candidate at its hand centre and
// touch height with its rank; the chosen one selected by "c", with the planned hand's ghosts;
// "[" "]" step by one rank (shift: ten); a rejected candidate shows its contact points and names
// the colliding link; "i" hides it all.
export async function expectInspectorMatchesPlan(page, plan) {
  const candidates = plan.candidates;
  assert.equal(candidates.length, plan.counts.verified, 'plan.json has every verified candidate');
  const byRank = new Map(candidates.map((c) => [c.rank, c]));
  await page.keyboard.press('KeyC');
  const d = await inspector(page);
  const chosen = candidates.find((c) => c.status === 'accepted' && ['x', 'y', 'theta', 'phi'].every((k) => c[k] === plan.chosen[k]));
  assert.ok(chosen, 'the chosen approach is among the candidates');
  assert.deepEqual([d.visible, d.selectedRank, d.count], [true, chosen.rank, candidates.length]);
  assert.deepEqual(d.markers.map((m) => m.rank).sort((a, b) => a - b), candidates.map((c, i) => i + 1));
  for (const m of d.markers) {
    const c = byRank.get(m.rank);
    assert.ok(near(m.position, [c.x, c.y, c.h]), `rank ${m.rank} drawn at ${m.position}, planned at ${[c.x, c.y, c.h]}`);
  }
  assert.deepEqual(d.ghosts, ['ghost descent start', 'ghost touch']);
  assert.equal(plan.bounding_volume.top.length, plan.bounding_volume.contour.length);
  assert.ok(d.volumeEdgeVertices >= 4 * plan.bounding_volume.contour.length, `${d.volumeEdgeVertices} edge vertices`);
  const info = await page.locator('#candidate-info').innerText();
  assert.match(info, /the chosen approach/);
  assert.ok(info.includes(`f2D ${chosen.f2d.toExponential(2)}`), info);

  for (const [key, rank] of [['BracketRight', chosen.rank + 1], ['Shift+BracketRight', chosen.rank + 11], ['BracketLeft', chosen.rank + 10]]) {
    await page.keyboard.press(key);
    assert.equal((await inspector(page)).selectedRank, rank, `after ${key}`);
  }
  await expectRejectedShown(page, candidates);
  await page.screenshot({ path: join(artifactsDir(), 'web-viewer-inspector.png') });
  await page.locator('#inspector-panel').screenshot({ path: join(artifactsDir(), 'web-viewer-inspector-panel.png') });
  await page.keyboard.press('KeyI');
  const hidden = await inspector(page);
  assert.deepEqual([hidden.visible, hidden.hits.length, hidden.ghosts.length], [false, 0, 0]);
}

async function expectRejectedShown(page, candidates) {
  // The rejected candidate nearest in rank to the one selected: few key presses.
  const from = (await inspector(page)).selectedRank;
  const rejected = candidates.filter((c) => c.status === 'collision' && c.rejection?.hits?.length)
    .sort((a, b) => Math.abs(a.rank - from) - Math.abs(b.rank - from))[0];
  assert.ok(rejected, 'the block trial rejects candidates for collisions');
  await stepToRank(page, rejected.rank);
  const d = await inspector(page);
  assert.equal(d.hits.length, rejected.rejection.hits.length);
  rejected.rejection.hits.forEach((h, i) => assert.ok(near(d.hits[i], h.point), `hit ${i} at ${d.hits[i]}, planned ${h.point}`));
  assert.deepEqual(d.ghosts, [], 'no planned hand for a rejected candidate');
  const info = await page.locator('#candidate-info').innerText();
  assert.match(info, /^collision/);
  assert.ok(info.includes(rejected.rejection.hits[0].link), info);
  assert.ok(info.includes(rejected.detail), info);
}

// Plays from the first touch for `ms` and times it in the page: requestAnimationFrame rate, the
// view's main-thread work per rendered frame (renderTiming), and an empty page's rate beside it
// (what headless Chromium itself allows).
export async function measurePlayback(page, ms) {
  await page.locator('.marker[data-instant="first_touch"]').click();
  const r = await page.evaluate(async (ms) => {
    const v = window.graspsimViewer;
    const play = document.getElementById('play');
    v.renderTiming(true);
    play.click();
    const stamps = [];
    await new Promise((ok) => {
      const tick = (t) => {
        stamps.push(t);
        if (t - stamps[0] < ms) requestAnimationFrame(tick);
        else ok();
      };
      requestAnimationFrame(tick);
    });
    play.click();
    const gaps = stamps.slice(1).map((t, i) => t - stamps[i]);
    const seconds = (stamps.at(-1) - stamps[0]) / 1000;
    return { fps: gaps.length / seconds, seconds, worstGapMs: Math.max(...gaps), ...v.renderTiming(true) };
  }, ms);
  const blank = await page.context().newPage();
  await blank.setContent('<p>empty</p>');
  const blankFps = await blank.evaluate(async () => {
    const stamps = [];
    await new Promise((ok) => {
      const tick = (t) => (stamps.push(t), t - stamps[0] < 1000 ? requestAnimationFrame(tick) : ok());
      requestAnimationFrame(tick);
    });
    return (stamps.length - 1) / ((stamps.at(-1) - stamps[0]) / 1000);
  });
  await blank.close();
  const per = (x) => x / Math.max(1, r.frames);
  return { ...r, blankFps, renderMs: per(r.renderMs), showMs: per(r.showMs), workMs: per(r.renderMs + r.showMs) };
}
