// Notes shown above the trial ("this trial has no recording", a failed request): what is
// missing is said, never silently left blank. Keyed, so a note can be replaced or withdrawn;
// keys starting with "app:" are about the whole page and outlive a change of trial.
import { el } from './format.js';

export class Messages {
  constructor(container) {
    this.container = container;
    this.notes = new Map();
  }

  set(key, text, level = 'info') {
    this.notes.set(key, { text, level });
    this.render();
  }

  remove(key) {
    if (this.notes.delete(key)) this.render();
  }

  // Removes every note except those whose key `keep(key)` accepts.
  clear(keep = () => false) {
    for (const key of [...this.notes.keys()]) if (!keep(key)) this.notes.delete(key);
    this.render();
  }

  render() {
    this.container.replaceChildren(
      ...[...this.notes.entries()].map(([key, n]) => {
        const p = el('p', `message ${n.level}`, n.text);
        p.dataset.key = key;
        return p;
      }),
    );
  }
}
