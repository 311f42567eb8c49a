// The trial list: one row per trial of /api/trials (id, object, support, case, outcome), a filter
// by outcome, and selection. Rows are rebuilt from data on every update (a campaign has at most a
// few hundred trials), keeping the selection and the filter.
import { el } from './format.js';
import { outcomeClass } from './outcome.js';

export class TrialList {
  constructor({ table, filter, count, onSelect }) {
    this.body = table.querySelector('tbody');
    this.filter = filter;
    this.count = count;
    this.onSelect = onSelect;
    this.trials = [];
    this.selected = null;
    filter.addEventListener('change', () => this.render());
  }

  setTrials(trials) {
    this.trials = Array.isArray(trials) ? trials : [];
    this.updateFilterOptions();
    this.render();
  }

  select(id) {
    this.selected = id;
    for (const row of this.body.rows) row.classList.toggle('selected', row.dataset.id === id);
  }

  updateFilterOptions() {
    const outcomes = [...new Set(this.trials.map((t) => t.outcome))].sort();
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
    r.dataset.id = t.id;
    r.title = t.detail ? `${t.id}: ${t.detail}` : t.id;
    r.classList.toggle('selected', t.id === this.selected);
    // A running trial is listed with its id only; the id spells <object>_s<support>_c<case>_….
    const parsed = /^(.+)_s(\d+)_c(\d+)_/.exec(t.id ?? '') ?? [];
    const idCell = el('td', 'trial-id');
    // Break opportunities after each "_": long ids wrap instead of being cut.
    for (const [i, part] of String(t.id).split('_').entries()) {
      if (i > 0) idCell.append('_', el('wbr'));
      idCell.append(part);
    }
    r.append(idCell);
    for (const v of [t.object ?? parsed[1], t.support ?? parsed[2], t.case ?? parsed[3]]) r.append(el('td', '', v ?? '—'));
    const outcome = el('td');
    outcome.append(el('span', outcomeClass(t.outcome), t.outcome ?? '—'));
    r.append(outcome);
    r.addEventListener('click', () => this.onSelect(t.id));
    return r;
  }
}
