// The result panel: outcome and the numbers a user needs to judge the grasp (docs/quality.md,
// docs/campaign-format.md). Values may be missing (no contacts, no hull): they print as "—"
// with the quality note, never as "null".
import { el, mm, num, outcomeBadge, seconds, yesNo } from './format.js';
import { INSTANTS } from './results.js';

const instant = (t) => (t === null ? 'not reached' : seconds(t));
const orDash = (v) => v ?? '—';

const placementText = (p) =>
  p ? `${mm(p.x)}, ${mm(p.y)}, ${num((p.yaw * 180) / Math.PI, 1, '°')} (${p.index})` : '—';

// result: readResult() of the trial's result.json, or null.
export function renderMetrics(container, result) {
  if (!result) {
    container.replaceChildren(el('p', 'empty', 'no result.json for this trial (still running, or it never finished)'));
    return;
  }
  const { metrics: m, quality: q, instants: at } = result;
  const rows = [
    ['section', 'Trial'],
    ['outcome', outcomeBadge(result.outcome)],
    ['detail', orDash(result.detail)],
    ['object / support / case', `${orDash(result.object)} / ${orDash(result.support)} / ${orDash(result.caseId)}`],
    ['engine, seed', `${orDash(result.engine)}, ${orDash(result.seed)}`],
    ['placed at x, y, yaw (placement)', placementText(result.placement)],
    ['section', 'Grasp'],
    ['slip in the hand', mm(m.slip, 2)],
    ['object lifted by', mm(m.lift, 1)],
    ['force closure', yesNo(m.forceClosure)],
    ['ε (Ferrari–Canny, L1)', num(m.epsilon, 4)],
    ['f (force-space depth)', num(m.f, 4)],
    ['t (torque-space depth)', num(m.t, 4)],
    ['f2D (planner objective)', num(m.f2d, 6)],
    ['contacts in the hull', orDash(q?.contacts)],
    ...(q?.note ? [['quality note', q.note]] : []),
    ['section', 'Instants'],
    ...INSTANTS.map(({ key, label }) => [label, instant(at[key])]),
    ['simulated / wall', `${seconds(result.simulatedTime)} / ${seconds(result.wallSeconds)}`],
  ];
  container.replaceChildren(kvTable(rows));
}

// [key, value] rows → a two-column table; key 'section' makes a heading row.
function kvTable(rows) {
  const table = el('table', 'kv');
  for (const [key, value] of rows) {
    const tr = table.insertRow();
    if (key === 'section') {
      const th = el('th', '', value);
      th.colSpan = 2;
      tr.append(th);
      continue;
    }
    tr.append(el('td', 'key', key));
    const td = el('td', 'value');
    if (value instanceof Node) td.append(value);
    else td.textContent = String(value);
    tr.append(td);
  }
  return table;
}
