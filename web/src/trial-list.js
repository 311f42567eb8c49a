// The trial list: one row per trial of /api/trials (id, object, support, case, outcome), a filter
// by outcome, and selection. Rows are rebuilt from data on every update (a campaign has at most a
// few hundred trials), keeping the selection and the filter. In a campaign on several engines
// (docs/engine-comparison.md) a row's ⇆ opens the trial side by side with its run on the next
// engine (onCompare(id)); `runs` groups the runs of each trial.
import { EngineRuns } from './engine-runs.js';
import { el, outcomeBadge } from './format.js';
import { readResult } from './results.js';

export class TrialList {
  // onTrials(): the list (and its runs) changed.
  constructor({ table, filter, count, onSelect, onCompare, onTrials }) {
    this.body = table.querySelector('tbody');
    this.filter = filter;
    this.count = count;
    this.onSelect = onSelect;
    this.onCompare = onCompare;
    this.onTrials = onTrials;
    this.runs = new EngineRuns();
    this.trials = [];
    this.selected = null;
    filter.addEventListener('change', () => this.render());
  }

  // trials: /api/trials (result lines with their id; the running trial by id only).
  setTrials(trials) {
    this.trials = (Array.isArray(trials) ? trials : []).map(readResult).filter((t) => t?.trial);
    this.runs.setTrials(this.trials);
    this.updateFilterOptions();
    this.render();
    this.onTrials?.();
  }

  select(id) {
    this.selected = id;
    for (const row of this.body.rows) row.classList.toggle('selected', row.dataset.id === id);
  }

  updateFilterOptions() {
    const outcomes = [...new Set(this.trials.map((t) => t.outcome).filter(Boolean))].sort();
    const keep = this.filter.value;
    this.filter.replaceChildren(new Option('all', ''));
    for (const o of outcomes) {
      const n = this.trials.filter((t) => t.outcome === o).length;
      this.filter.add(new Option(`${o} (${n})`, o));
    }
    this.filter.value = outcomes.includes(keep) ? keep : '';
  }

  render() {
    const wanted = this.filter.value;
    const shown = this.trials.filter((t) => !wanted || t.outcome === wanted);
    this.body.replaceChildren(...shown.map((t) => this.row(t)));
    this.count.textContent = `${shown.length} of ${this.trials.length} trials`;
    if (this.trials.length === 0) {
      const r = this.body.insertRow();
      const c = r.insertCell();
      c.colSpan = 5;
      c.className = 'empty';
      c.textContent = 'no trials in this directory yet';
    }
  }

  row(t) {
    const r = el('tr');
    r.dataset.id = t.trial;
    r.title = t.detail ? `${t.trial}: ${t.detail}` : t.trial;
    r.classList.toggle('selected', t.trial === this.selected);
    const idCell = el('td', 'trial-id');
    // Break opportunities after each "_": long ids wrap instead of being cut.
    for (const [i, part] of t.trial.split('_').entries()) {
      if (i > 0) idCell.append('_', el('wbr'));
      idCell.append(part);
    }
    r.append(idCell);
    // A running trial is listed by id only: readResult takes object, support and case from it.
    for (const v of [t.object, t.support, t.caseId]) r.append(el('td', '', v ?? '—'));
    const outcome = el('td');
    outcome.append(outcomeBadge(t.outcome));
    if (this.runs.defaultPair(t.trial)) outcome.append(this.compareButton(t.trial));
    r.append(outcome);
    r.addEventListener('click', () => this.onSelect(t.trial));
    return r;
  }

  compareButton(id) {
    const [own, other] = this.runs.defaultPair(id);
    const b = el('button', 'compare-button', '⇆');
    b.type = 'button';
    b.title = `${own} and ${other} side by side`;
    b.addEventListener('click', (e) => {
      e.stopPropagation(); // not also a plain selection of the row
      this.onCompare?.(id);
    });
    return b;
  }
}
