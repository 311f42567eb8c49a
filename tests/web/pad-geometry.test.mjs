// The 3D viewer's tactile cell layout (web/src/pad-geometry.js) for other resolutions than the
// SDH's 14 x 6 and for curved pads, against the geometry of docs/scene-format.md: every cell
// present once, flat cells on the pitch grid, curved cells on the cylinder at the arc spacing with
// the surface normal. Plain node, no browser (CTest: web.padgeometry).
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { cellPlacements } from '../../web/src/pad-geometry.js';

const near = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b}`);

for (const [rows, cols, px, py] of [[4, 4, 0.011, 0.0051], [28, 12, 0.0017, 0.0017], [14, 6, 0.0034, 0.0034]]) {
  test(`a flat ${rows} x ${cols} pad has its cells on the pitch grid`, () => {
    const cells = cellPlacements({ rows, cols, pitch: [px, py] });
    assert.equal(cells.length, rows * cols);
    const last = cells[rows * cols - 1];
    near(last.p[0], ((rows - 1) / 2) * px, 1e-12, 'last cell x');
    near(last.p[1], ((cols - 1) / 2) * py, 1e-12, 'last cell y');
    near(cells[1].p[1] - cells[0].p[1], py, 1e-12, 'column step');
    near(cells[cols].p[0] - cells[0].p[0], px, 1e-12, 'row step');
    for (const c of cells) assert.deepEqual(c.n, [0, 0, 1]);
  });
}

for (const axis of ['y', 'x']) {
  test(`a curved pad (axis ${axis}) has its cells on the cylinder, an arc pitch apart`, () => {
    const R = 0.02;
    const pitch = 0.0034;
    const [rows, cols] = axis === 'y' ? [13, 6] : [6, 13];
    const cells = cellPlacements({ rows, cols, pitch: [pitch, pitch], curvature_radius: R, curvature_axis: axis });
    const bend = axis === 'y' ? 0 : 1;
    assert.equal(cells.length, rows * cols);
    for (const c of cells) {
      const r = Math.hypot(c.p[bend], c.p[2] + R);
      near(r, R, 1e-12, 'distance from the axis');
      near(c.n[bend], c.p[bend] / R, 1e-12, 'normal along the bend');
      near(c.n[2], (c.p[2] + R) / R, 1e-12, 'normal along z');
    }
    // Neighbours along the bend: a chord of 2 R sin(pitch / 2R), not the pitch itself.
    const a = cells[0];
    const b = axis === 'y' ? cells[cols] : cells[1];
    const chord = Math.hypot(b.p[0] - a.p[0], b.p[1] - a.p[1], b.p[2] - a.p[2]);
    near(chord, 2 * R * Math.sin(pitch / (2 * R)), 1e-12, 'chord');
    // The middle of an odd count of cells along the bend sits at the pad origin, normal +z.
    const mid = axis === 'y' ? cells[6 * cols] : cells[6];
    near(mid.p[bend], 0, 1e-15, 'middle cell');
    near(mid.n[2], 1, 1e-15, 'middle normal');
  });
}
