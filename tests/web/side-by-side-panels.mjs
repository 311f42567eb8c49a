// Checks of the panels beside two engines' views (web/src/side-by-side-panels.js), used by
// side-by-side.test.mjs: the result panel holds each run's own result.json as the server serves
// it, in its engine's column, with what differs marked; the plan is shown once with a note naming
// both engines; each run's tactile pads show, cell by cell, the pressures of the frame its own view
// shows. A panel that showed the left run twice fails each check wherever the runs differ, and the
// checks first make sure they do differ there.
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { repo } from './harness.mjs';
import { framesAround } from './campaign-viewer.mjs';

const { magnitudeColour, PRESSURE_MAX_PA } = await import(pathToFileURL(join(repo, 'web', 'src', 'colormap.js')).href);

const CELL = 9; // [px] a pad cell on the heatmap canvases (web/src/tactile.js)
const COLOUR_TOLERANCE = 1; // per 8-bit channel: the 2D canvas stores the fill colour as given

// v with `digits` decimals and its unit, or "—" when missing (metrics.js writes no "null").
const fixed = (v, digits, unit = '') => (Number.isFinite(v) ? `${v.toFixed(digits)}${unit}` : '—');

// What the result panel prints for a result.json (web/src/metrics.js's formats), by row.
const printed = {
  outcome: (r) => r.outcome,
  'slip in the hand': (r) => fixed(r.metrics.slip * 1000, 2, ' mm'),
  'object lifted by': (r) => fixed(r.metrics.lift * 1000, 1, ' mm'),
  'force closure': (r) => ({ true: 'yes', false: 'no' })[r.metrics.force_closure] ?? '—',
  'ε (Ferrari–Canny, L1)': (r) => fixed(r.metrics.epsilon, 4),
  'first touch': (r) => (r.instants.first_touch >= 0 ? fixed(r.instants.first_touch, 3, ' s') : 'not reached'),
  'simulated / wall': (r) => `${fixed(r.simulated_time, 3, ' s')} / ${fixed(r.wall_seconds, 3, ' s')}`,
};

// The result panel's cell of `row` in `engine`'s column, as shown.
const cell = (page, row, engine) => page.locator(`#metrics tr[data-key="${row}"] td[data-engine="${engine}"]`).innerText();

// results: {engine: result.json as /api/trials/{id} serves it}, engines [left, right].
export async function expectResultsSideBySide(page, engines, results) {
  const headings = await page.locator('#metrics table.compare thead th.engine').allInnerTexts();
  assert.deepEqual(headings, engines, 'the result panel\'s columns');
  const [a, b] = engines.map((e) => results[e]);
  const differing = Object.keys(printed).filter((row) => printed[row](a) !== printed[row](b));
  console.log(`result rows where the runs differ: ${differing.join(', ')}`);
  assert.ok(differing.length >= 2, `the two runs print differently in only ${differing}: the check could not tell them apart`);
  for (const [row, print] of Object.entries(printed)) {
    for (const e of engines) assert.equal(await cell(page, row, e), print(results[e]), `${row} of ${e}`);
    const mark = await page.locator(`#metrics tr[data-key="${row}"]`).getAttribute('class');
    if (row === 'outcome') assert.equal(mark === 'disagree', a.outcome !== b.outcome, `outcome row marked "${mark}"`);
    else if (row !== 'simulated / wall') assert.equal(mark === 'differs', differing.includes(row), `${row} marked "${mark}"`);
  }
  const verdict = await page.locator('#metrics .compare-verdict').innerText();
  const agree = a.outcome === b.outcome;
  assert.equal(verdict.startsWith(`${engines[0]} and ${engines[1]} ${agree ? 'agree' : 'disagree'}`), true, verdict);
  assert.equal(await page.locator('#metrics .compare-verdict').getAttribute('class'), `compare-verdict ${agree ? 'agree' : 'disagree'}`);
}

// The plan once, with the note that it serves both engines.
export async function expectPlanShownOnce(page, engines) {
  assert.equal(await page.locator('#plan-canvas').count(), 1, 'one plan canvas');
  const note = page.locator('#plan-shared');
  assert.equal(await note.isVisible(), true, 'the note on the shared plan');
  const text = await note.innerText();
  assert.match(text, /^One plan for both engines: .*engine-independent/, text);
  for (const e of engines) assert.ok(text.includes(e), `the note names ${e}: ${text}`);
}

// Each run's pads, labelled with its engine and the time of the frame its 3D view shows, are
// that frame's pressures on the heatmaps' colour map; the runs' pressures differ at that time.
export async function expectPadsSideBySide(page, ctx, engines) {
  const views = await page.evaluate(() => window.graspsimViewer.sideBySide());
  const boxes = { [engines[0]]: ['#tactile-a-label', '#tactile'], [engines[1]]: ['#tactile-b-group .pads-label', '#tactile-b'] };
  const shown = {};
  for (const [k, engine] of engines.entries()) {
    const [label, pads] = boxes[engine];
    const t = views[k].frameTime;
    assert.equal(await page.locator(label).innerText(), `${engine} t = ${t.toFixed(3)} s`, `${engine}'s pads label`);
    const frames = await framesAround(ctx.url, ctx.ids[engine], t);
    const frame = frames.find((f) => f.t === t);
    assert.ok(frame, `${engine}'s recording has a frame at ${t}`);
    shown[engine] = frame.tactile;
    await expectPadsShowFrame(page, pads, ctx.scenes[engine].pads, frame, engine);
  }
  assert.notDeepEqual(shown[engines[0]], shown[engines[1]], 'the runs\' pads differ at this time (else the check proves nothing)');
}

// Every cell of every pad canvas under `selector` has the colour of frame.tactile's pressure.
async function expectPadsShowFrame(page, selector, pads, frame, engine) {
  const canvases = await page.locator(`${selector} canvas.pad`).evaluateAll((cs, cell) => cs.map((c) => {
    const data = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const colours = [];
    for (let y = cell / 2; y < c.height; y += cell) {
      for (let x = cell / 2; x < c.width; x += cell) {
        const i = 4 * (Math.floor(y) * c.width + Math.floor(x));
        colours.push({ x: Math.floor(x / cell), y: Math.floor(y / cell), rgb: [data[i], data[i + 1], data[i + 2]] });
      }
    }
    return { name: c.dataset.pad, colours };
  }), CELL);
  assert.equal(canvases.length, pads.length, `${engine}: a heatmap per pad`);
  let lit = 0;
  for (const c of canvases) {
    const index = pads.findIndex((p) => p.name === c.name);
    const { rows, cols } = pads[index];
    for (const { x, y, rgb } of c.colours) {
      const pressure = frame.tactile[index][(rows - 1 - y) * cols + x]; // row i drawn from the bottom
      const want = magnitudeColour(pressure / PRESSURE_MAX_PA);
      assert.ok(rgb.every((v, i) => Math.abs(v - want[i]) <= COLOUR_TOLERANCE),
        `${engine} ${c.name} cell (${rows - 1 - y}, ${x}): ${rgb} for ${pressure} Pa, expected ${want}`);
      if (pressure > 0) lit += 1;
    }
  }
  assert.ok(lit > 0, `${engine}: some cell pressed at ${frame.t} s`);
}

// Back to one view: the result panel holds the left run alone, no plan note, no second pads.
export async function expectPanelsSingle(page) {
  assert.equal(await page.locator('#metrics table.compare').count(), 0, 'no comparison');
  assert.equal(await page.locator('#metrics tr[data-key="outcome"]').count(), 1, 'the left run\'s result');
  assert.equal(await page.locator('#plan-shared').isVisible(), false);
  assert.equal(await page.locator('#tactile-b-group').isVisible(), false);
  assert.equal(await page.locator('#tactile-b canvas').count(), 0, 'the right run\'s heatmaps are gone');
  assert.match(await page.locator('#tactile-time').innerText(), /^t = \d/, 'the time back in the tactile panel\'s title');
}
