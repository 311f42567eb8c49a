// The result panel: outcome and the numbers a user needs to judge the grasp (docs/quality.md,
// docs/campaign-format.md), for one run or, side by side, for a trial's runs on two engines with
// what differs highlighted. Values may be missing (no contacts, no hull): they print as "—" with
// the quality note, never as "null".
import { el, mm, num, outcomeBadge, seconds, yesNo } from './format.js';
import { INSTANTS } from './results.js';

const instant = (t) => (t === null ? 'not reached' : seconds(t));
const orDash = (v) => v ?? '—';
const placementText = (p) =>
  p ? `${mm(p.x)}, ${mm(p.y)}, ${num((p.yaw * 180) / Math.PI, 1, '°')} (${p.index})` : '—';

// b − a, or null unless both are numbers.
const difference = (a, b) => (Number.isFinite(a) && Number.isFinite(b) ? b - a : null);
// A formatted difference with its sign ("+0.012", "-1.3 mm"); "0" stays unsigned.
const signed = (text, d) => (d > 0 && !/^0(\.0*)?( |$)/.test(text) ? `+${text}` : text);

// A row of a number: its value formatted, and side by side its difference (right − left).
function numberRow(label, pick, format) {
  return {
    label,
    value: (r) => format(pick(r)),
    delta: (a, b) => {
      const d = difference(pick(a), pick(b));
      return d === null ? '' : signed(format(d), d);
    },
  };
}

// The rows of the panel, in order. value(result) → text or a Node; kind 'outcome' is the row whose
// difference means the engines disagree, 'label' a row that differs by design (the engine, the
// wall time) and is never highlighted; optional rows are shown only when some run has a value.
const ROWS = [
  { section: 'Trial' },
  { label: 'outcome', kind: 'outcome', value: (r) => outcomeBadge(r.outcome) },
  { label: 'detail', value: (r) => orDash(r.detail) },
  { label: 'object / support / case', value: (r) => `${orDash(r.object)} / ${orDash(r.support)} / ${orDash(r.caseId)}` },
  { label: 'engine, seed', kind: 'label', value: (r) => `${orDash(r.engine)}, ${orDash(r.seed)}` },
  { label: 'placed at x, y, yaw (placement)', value: (r) => placementText(r.placement) },
  { section: 'Grasp' },
  numberRow('slip in the hand', (r) => r.metrics.slip, (v) => mm(v, 2)),
  numberRow('object lifted by', (r) => r.metrics.lift, (v) => mm(v, 1)),
  { label: 'force closure', value: (r) => yesNo(r.metrics.forceClosure) },
  numberRow('ε (Ferrari–Canny, L1)', (r) => r.metrics.epsilon, (v) => num(v, 4)),
  numberRow('f (force-space depth)', (r) => r.metrics.f, (v) => num(v, 4)),
  numberRow('t (torque-space depth)', (r) => r.metrics.t, (v) => num(v, 4)),
  numberRow('f2D (planner objective)', (r) => r.metrics.f2d, (v) => num(v, 6)),
  { label: 'contacts in the hull', value: (r) => orDash(r.quality?.contacts) },
  { label: 'quality note', optional: true, value: (r) => r.quality?.note ?? null },
  { section: 'Instants' },
  ...INSTANTS.map(({ key, label }) => numberRow(label, (r) => r.instants[key], instant)),
  { label: 'simulated / wall', kind: 'label', value: (r) => `${seconds(r.simulatedTime)} / ${seconds(r.wallSeconds)}` },
];

// The rows shown for these results: optional ones only where a result has a value.
const rowsFor = (results) => ROWS.filter((row) => !row.optional || results.some((r) => r && row.value(r) !== null));

// result: readResult() of the trial's result.json, or null.
export function renderMetrics(container, result) {
  if (!result) {
    container.replaceChildren(el('p', 'empty', 'no result.json for this trial (still running, or it never finished)'));
    return;
  }
  const table = el('table', 'kv');
  for (const row of rowsFor([result])) {
    const tr = table.insertRow();
    if (row.section) {
      tr.append(heading(row.section, 2));
      continue;
    }
    tr.dataset.key = row.label;
    tr.append(el('td', 'key', row.label), valueCell(row.value(result)));
  }
  container.replaceChildren(table);
}

// Side by side: runs [left, right], each {engine, result (readResult, or null)}, in columns with
// the difference right − left of each number. The outcome row is marked `disagree` when the
// outcomes differ (and a line above says so), any other row `differs` when its values do.
export function renderMetricsComparison(container, runs) {
  const results = runs.map((r) => r.result);
  const table = el('table', 'kv compare');
  table.createTHead().insertRow().append(el('th', '', ''), ...runs.map((r) => engineHeading(r.engine)), el('th', 'delta', 'Δ'));
  const body = table.createTBody();
  for (const row of rowsFor(results)) {
    const tr = body.insertRow();
    if (row.section) {
      tr.append(heading(row.section, 4));
      continue;
    }
    const cells = runs.map(({ engine, result }) => valueCell(result ? row.value(result) : '—', engine));
    tr.dataset.key = row.label;
    const mark = comparisonMark(row, results, cells);
    if (mark) tr.className = mark;
    const delta = row.delta && results.every(Boolean) ? row.delta(results[0], results[1]) : '';
    tr.append(el('td', 'key', row.label), ...cells, el('td', 'value delta', delta));
  }
  container.replaceChildren(verdict(runs), table);
}

// 'disagree' for the outcome row when the outcomes differ, 'differs' for another row whose values
// read differently, else ''.
function comparisonMark(row, [a, b], cells) {
  if (row.kind === 'label' || !a || !b) return '';
  if (row.kind === 'outcome') return a.outcome === b.outcome ? '' : 'disagree';
  return cells[0].textContent === cells[1].textContent ? '' : 'differs';
}

// The line above the comparison: do the engines agree on the outcome?
function verdict([left, right]) {
  const missing = [left, right].filter((r) => !r.result).map((r) => r.engine);
  if (missing.length) return el('p', 'compare-verdict', `no result.json for ${missing.join(' and ')}`);
  const [a, b] = [left.result.outcome, right.result.outcome];
  if (a === b) return el('p', 'compare-verdict agree', `${left.engine} and ${right.engine} agree: ${a}; numbers that differ are shaded`);
  return el('p', 'compare-verdict disagree', `${left.engine} and ${right.engine} disagree: ${a} on ${left.engine}, ${b} on ${right.engine}`);
}

function heading(text, span) {
  const th = el('th', '', text);
  th.colSpan = span;
  return th;
}

function engineHeading(engine) {
  const th = el('th', 'engine', engine);
  th.dataset.engine = engine;
  return th;
}

function valueCell(value, engine = null) {
  const td = el('td', 'value');
  if (engine) td.dataset.engine = engine;
  if (value instanceof Node) td.append(value);
  else td.textContent = String(value ?? '—');
  return td;
}
