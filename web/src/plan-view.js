// The plan in 2D, as in docs/approach-objective.md's figure: the bounding volume's contour (table
// frame, metres), every ranked approach's hand centre (blue = low f2D), and the chosen approach:
// each finger's closing path from its open point (circle) to its touch point (dot) with the
// boundary's outward normal there (red), and the hand centre (+). A 5 cm scale bar. The approach
// inspector's selected candidate is ringed in red.
const FINGER_COLOURS = ['#1f77b4', '#ff7f0e', '#2ca02c'];
const FINGER_NAMES = ['f1', 'f2', 'thumb'];

export function renderPlan(canvas, caption, plan, selected = null) {
  const g = canvas.getContext('2d');
  g.setTransform(1, 0, 0, 1, 0, 0);
  g.clearRect(0, 0, canvas.width, canvas.height);
  const contour = plan?.bounding_volume?.contour;
  if (!plan || !Array.isArray(contour) || contour.length < 3) {
    note(g, canvas, plan ? 'plan.json has no contour' : 'no plan.json for this trial');
    caption.textContent = '';
    return;
  }
  const chosen = plan.found ? plan.chosen : null;
  const ranked = Array.isArray(plan.ranked) ? plan.ranked : [];
  const fingers = Array.isArray(chosen?.fingers) ? chosen.fingers : [];
  const pts = [...contour, ...fingers.flatMap((f) => [f.open_point, f.touch_point]).filter(Array.isArray)];
  const toPx = fit(pts, canvas.width, canvas.height, 18);

  g.beginPath();
  contour.forEach((p, i) => (i ? g.lineTo(...toPx(p)) : g.moveTo(...toPx(p))));
  g.closePath();
  g.fillStyle = 'rgba(70, 130, 200, 0.18)';
  g.fill();
  g.strokeStyle = '#2a5d9f';
  g.lineWidth = 1.5;
  g.stroke();

  drawRanked(g, ranked, toPx);
  fingers.forEach((f, i) => drawFinger(g, f, FINGER_COLOURS[i % 3], toPx));
  if (chosen) cross(g, toPx([chosen.x, chosen.y]), '#222');
  if (Number.isFinite(selected?.x) && Number.isFinite(selected?.y)) ring(g, toPx([selected.x, selected.y]), '#c62828');
  scaleBar(g, canvas, toPx);

  const bv = plan.bounding_volume;
  caption.textContent = chosen
    ? `${bv.kind ?? 'volume'} to zmax ${((bv.zmax ?? NaN) * 100).toFixed(1)} cm; chosen f2D ${Number(chosen.f2d).toExponential(2)}, ` +
      `θ ${deg(chosen.theta)}°, φ ${deg(chosen.phi)}°; dots: the ${ranked.length} ranked hand centres (bluer = lower f2D); ` +
      `${fingers.map((_, i) => FINGER_NAMES[i]).join(' / ')} = blue / orange / green, ○ open → ● touch, red: surface normal` +
      (selected ? `; red ring: the inspector's candidate (rank ${selected.rank})` : '')
    : `no approach found (${JSON.stringify(plan.counts ?? {})})`;
}

const deg = (r) => (Number.isFinite(r) ? ((r * 180) / Math.PI).toFixed(1) : '—');

// World (x right, y up) → canvas pixels, same scale on both axes, with a margin.
function fit(points, w, h, margin) {
  const xs = points.map((p) => p[0]);
  const ys = points.map((p) => p[1]);
  const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
  const s = Math.min((w - 2 * margin) / Math.max(x1 - x0, 1e-6), (h - 2 * margin) / Math.max(y1 - y0, 1e-6));
  const cx = (x0 + x1) / 2;
  const cy = (y0 + y1) / 2;
  const f = (p) => [w / 2 + (p[0] - cx) * s, h / 2 - (p[1] - cy) * s];
  f.scale = s;
  return f;
}

function drawRanked(g, ranked, toPx) {
  const scores = ranked.map((a) => a.f2d).filter(Number.isFinite);
  const lo = Math.min(...scores);
  const hi = Math.max(...scores);
  for (const a of ranked) {
    if (!Number.isFinite(a.x) || !Number.isFinite(a.y)) continue;
    const u = hi > lo ? (a.f2d - lo) / (hi - lo) : 0;
    g.fillStyle = `rgb(${Math.round(40 + 180 * u)}, ${Math.round(90 + 60 * u)}, ${Math.round(220 - 150 * u)})`;
    const [x, y] = toPx([a.x, a.y]);
    g.beginPath();
    g.arc(x, y, 2.5, 0, 2 * Math.PI);
    g.fill();
  }
}

function drawFinger(g, f, colour, toPx) {
  if (!Array.isArray(f.open_point) || !Array.isArray(f.touch_point)) return;
  const a = toPx(f.open_point);
  const b = toPx(f.touch_point);
  g.strokeStyle = colour;
  g.lineWidth = 2;
  g.beginPath();
  g.moveTo(...a);
  g.lineTo(...b);
  g.stroke();
  g.beginPath();
  g.arc(a[0], a[1], 4, 0, 2 * Math.PI);
  g.stroke();
  g.fillStyle = '#222';
  g.beginPath();
  g.arc(b[0], b[1], 3.5, 0, 2 * Math.PI);
  g.fill();
  if (Array.isArray(f.normal)) {
    const n = toPx([f.touch_point[0] + f.normal[0] * 0.012, f.touch_point[1] + f.normal[1] * 0.012]);
    g.strokeStyle = '#c62828';
    g.lineWidth = 1.5;
    g.beginPath();
    g.moveTo(...b);
    g.lineTo(...n);
    g.stroke();
  }
}

function cross(g, [x, y], colour) {
  g.strokeStyle = colour;
  g.lineWidth = 1.5;
  g.beginPath();
  g.moveTo(x - 6, y);
  g.lineTo(x + 6, y);
  g.moveTo(x, y - 6);
  g.lineTo(x, y + 6);
  g.stroke();
}

// The approach inspector's selected candidate.
function ring(g, [x, y], colour) {
  g.strokeStyle = colour;
  g.lineWidth = 2;
  g.beginPath();
  g.arc(x, y, 7, 0, 2 * Math.PI);
  g.stroke();
}

function scaleBar(g, canvas, toPx) {
  const len = 0.05 * toPx.scale;
  const y = canvas.height - 10;
  g.strokeStyle = '#333';
  g.lineWidth = 1.5;
  g.beginPath();
  g.moveTo(10, y);
  g.lineTo(10 + len, y);
  g.stroke();
  g.fillStyle = '#333';
  g.font = '11px sans-serif';
  g.fillText('5 cm', 12 + len, y + 4);
}

function note(g, canvas, text) {
  g.fillStyle = '#777';
  g.font = '13px sans-serif';
  g.textAlign = 'center';
  g.fillText(text, canvas.width / 2, canvas.height / 2);
  g.textAlign = 'start';
}
