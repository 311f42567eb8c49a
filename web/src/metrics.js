// The result panel: outcome and the numbers a user needs to judge the grasp (docs/quality.md,
// docs/campaign-format.md). Quality values may be null (no contacts, no hull): they print as "—"
// with the quality note, never as "null".
import { el, mm, num, seconds, yesNo } from './format.js';

const instant = (t) => (typeof t === 'number' && t < 0 ? 'not reached' : seconds(t));
import { outcomeClass } from './outcome.js';

export function renderMetrics(container, result) {
  if (!result) {
    container.replaceChildren(el('p', 'empty', 'no result.json for this trial (still running, or it never finished)'));
    return;
  }
  const m = result.metrics ?? {};
  const q = result.quality ?? {};
  const inst = result.instants ?? {};
  const rows = [
    ['section', 'Trial'],
    ['outcome', el('span', outcomeClass(result.outcome), result.outcome ?? '—')],
    ['detail', result.detail || '—'],
    ['object / support / case', `${result.object ?? '—'} / ${result.support ?? '—'} / ${result.case ?? '—'}`],
    ['engine, seed', `${result.engine ?? '—'}, ${result.seed ?? '—'}`],
    ['section', 'Grasp'],
    ['slip in the hand', mm(m.slip, 2)],
    ['object lifted by', mm(m.lift, 1)],
    ['force closure', yesNo(m.force_closure)],
    ['ε (Ferrari–Canny, L1)', num(m.epsilon, 4)],
    ['f (force-space depth)', num(m.f, 4)],
    ['t (torque-space depth)', num(m.t, 4)],
    ['f2D (planner objective)', num(m.f2d, 6)],
    ['contacts in the hull', q.contacts ?? '—'],
    ['section', 'Instants'],
    // result.json writes -1 for an instant the trial never reached (e.g. no approach).
    ['first touch', instant(inst.first_touch)],
    ['grasp', instant(inst.grasp)],
    ['after lift', instant(inst.after_lift)],
    ['simulated / wall', `${seconds(result.simulated_time)} / ${seconds(result.wall_seconds)}`],
  ];
  if (q.note) rows.splice(14, 0, ['quality note', q.note]);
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
  container.replaceChildren(table);
}
