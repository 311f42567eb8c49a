// Where a tactile pad's cells are, in the pad frame (docs/scene-format.md, "Tactile sensor
// variants"): cell (i, j) at arc lengths u = (i − (rows−1)/2)·px, v = (j − (cols−1)/2)·py on the
// sensing surface, the flat plane z = 0 or, for curvature_radius R > 0, a cylinder touching it at
// the origin with its axis along y (bending along x) or along x. No three.js here: plain numbers,
// so the layout is checked without a browser (tests/web/pad-geometry.test.mjs).

// pad: {rows, cols, pitch: [px, py], curvature_radius, curvature_axis: 'x' | 'y'} →
// per cell, in index order i·cols + j: {p: [x, y, z], n: [x, y, z]} (outward unit normal).
export function cellPlacements(pad) {
  const rows = pad.rows | 0;
  const cols = pad.cols | 0;
  const [px, py] = pad.pitch ?? [0.0034, 0.0034];
  const R = Number.isFinite(pad.curvature_radius) && pad.curvature_radius > 0 ? pad.curvature_radius : 0;
  const bend = pad.curvature_axis === 'x' ? 1 : 0; // the pad axis along which the surface bends
  const cells = [];
  for (let i = 0; i < rows; ++i) {
    for (let j = 0; j < cols; ++j) {
      const uv = [(i - (rows - 1) / 2) * px, (j - (cols - 1) / 2) * py];
      if (R === 0) {
        cells.push({ p: [uv[0], uv[1], 0], n: [0, 0, 1] });
        continue;
      }
      const theta = uv[bend] / R;
      const p = [uv[0], uv[1], R * Math.cos(theta) - R];
      const n = [0, 0, Math.cos(theta)];
      p[bend] = R * Math.sin(theta);
      n[bend] = Math.sin(theta);
      cells.push({ p, n });
    }
  }
  return cells;
}
