// The reports' magnitude colour map (render/gui/colormap.cc, viridis-like, lightness rising),
// so a pad looks the same in the browser as in report.png. t is clamped to [0, 1]; NaN → 0.
const STOPS = [
  [68, 1, 84], [72, 40, 120], [62, 74, 137], [49, 104, 142], [38, 130, 142],
  [31, 158, 137], [53, 183, 121], [110, 206, 88], [253, 231, 37],
];

export function magnitudeColour(t) {
  const s = Number.isFinite(t) ? Math.min(1, Math.max(0, t)) : 0;
  const x = s * (STOPS.length - 1);
  const k = Math.min(STOPS.length - 2, Math.floor(x));
  const f = x - k;
  const a = STOPS[k];
  const b = STOPS[k + 1];
  return [0, 1, 2].map((i) => Math.round(a[i] + (b[i] - a[i]) * f));
}

export const cssColour = ([r, g, b]) => `rgb(${r}, ${g}, ${b})`;

// The pressure scale of every heatmap in the viewer [Pa] (docs/http-api.md: 0–100 kPa).
export const PRESSURE_MAX_PA = 100e3;

// Whether two pads' cell pressures [Pa] are the same (a heatmap drawn for one needs no redraw for
// the other); null or undefined stand for "no data" and equal only each other.
export function samePressures(a, b) {
  if (a === b) return true;
  if (!Array.isArray(a) || !Array.isArray(b) || a.length !== b.length) return false;
  for (let i = 0; i < a.length; ++i) if (a[i] !== b[i]) return false;
  return true;
}
