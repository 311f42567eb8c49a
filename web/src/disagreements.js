// "Engines disagree": the trials of a campaign on several engines that succeeded on some engines
// and failed on others (summary.json's engines.disagreements, docs/engine-comparison.md), each
// with its runs' outcomes. Clicking a row opens the trial with a run that succeeded and one that
// did not side by side (onOpen(trial id, [left engine, right engine])).
import { el, outcomeBadge } from './format.js';
import { SUCCESS } from './results.js';

// summary: /api/campaign's summary (summary.json or null).
export function showDisagreements({ panel, count, table }, summary, onOpen) {
  const engines = summary?.engines;
  panel.hidden = !Array.isArray(engines?.disagreements);
  if (panel.hidden) return;
  const rows = engines.disagreements.filter((d) => d?.runs && typeof d.runs === 'object');
  const trials = engines.pairs?.[0]?.trials;
  count.textContent = Number.isFinite(trials) ? `${rows.length} of ${trials} trials` : `${rows.length} trials`;
  const body = table.querySelector('tbody');
  body.replaceChildren(...rows.map((d) => disagreementRow(d, onOpen)));
  if (rows.length === 0) {
    const cell = body.insertRow().insertCell();
    cell.className = 'empty';
    cell.textContent = 'every engine succeeded or failed alike';
  }
}

function disagreementRow(d, onOpen) {
  const runs = Object.entries(d.runs); // engine → {trial, outcome}
  const r = el('tr');
  r.dataset.label = d.trial;
  const outcomes = el('td');
  for (const [engine, run] of runs) outcomes.append(`${engine} `, outcomeBadge(run?.outcome), ' ');
  r.append(el('td', 'trial-id', d.trial ?? '—'), outcomes);
  const good = runs.find(([, run]) => run?.outcome === SUCCESS);
  const bad = runs.find(([, run]) => run?.outcome !== SUCCESS);
  if (good && bad) {
    r.title = `${good[0]} and ${bad[0]} side by side`;
    r.addEventListener('click', () => onOpen(good[1].trial, [good[0], bad[0]]));
  }
  return r;
}
