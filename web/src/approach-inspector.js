// The approach inspector: steps through the plan's verified candidates by rank (plan.json
// `candidates`, docs/approach-objective.md "Output"), draws the selected one in 3D (plan-layer.js)
// and describes it: status, f2D and its weighted terms, pose, and for a rejected one why (the
// phase, the colliding links and where). Keys (not while a list or text field has the focus):
// "[" / "]" previous / next rank (with shift: 10), "c" the chosen approach, "i" shows or hides
// the plan in 3D. Stepping shows it.
import { el } from './format.js';
import { chosenOf } from './plan-layer.js';

const TERMS = ['orth', 'force', 'torque', 'simultaneous'];

// The plan's candidates, best rank first. A plan.json from before `candidates` existed gives its
// ranked and best rejected approaches, ranked by score here.
export function candidatesOf(plan) {
  if (!plan) return [];
  if (Array.isArray(plan.candidates)) return [...plan.candidates].sort((a, b) => a.rank - b.rank);
  const known = [...(plan.ranked ?? []), ...(plan.best_rejected ?? [])];
  return known.sort((a, b) => a.score - b.score).map((c, i) => ({ ...c, rank: i + 1 }));
}

export class ApproachInspector {
  // dom: {show, prev, next, chosen, rank, info}; layer: the scene view's PlanLayer (or null
  // without WebGL); onShow(on): the plan is shown in 3D or hidden (the view fades the robot);
  // onSelect(candidate or null): the candidate shown (the 2D plan marks it); requestRender:
  // redraws the 3D view.
  constructor({ dom, layer, onShow, onSelect, requestRender }) {
    Object.assign(this, { dom, layer, onShow, onSelect, requestRender });
    this.candidates = [];
    this.index = -1;
    dom.show.addEventListener('change', () => this.show(dom.show.checked));
    dom.prev.addEventListener('click', () => this.step(-1));
    dom.next.addEventListener('click', () => this.step(1));
    dom.chosen.addEventListener('click', () => this.selectChosen());
    document.addEventListener('keydown', (e) => this.key(e));
    this.setPlan(null);
  }

  setPlan(plan) {
    this.plan = plan;
    this.candidates = candidatesOf(plan);
    this.layer?.setPlan(plan, this.candidates);
    const chosen = chosenOf(plan, this.candidates);
    this.index = chosen ? this.candidates.indexOf(chosen) : this.candidates.length ? 0 : -1;
    for (const b of [this.dom.prev, this.dom.next]) b.disabled = !this.candidates.length;
    this.dom.chosen.disabled = !chosen;
    this.redraw();
  }

  // The scene's body groups changed (another trial's scene): ghost hands use the new ones.
  setBodies(groups) {
    this.layer?.setHandBodies(groups.filter((g) => /^sdh_/.test(g.name)));
    this.redraw();
  }

  key(e) {
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    const tag = e.target.tagName;
    if (tag === 'SELECT' || (tag === 'INPUT' && e.target.type !== 'range' && e.target.type !== 'checkbox')) return;
    const steps = { BracketLeft: -1, BracketRight: 1 };
    if (steps[e.code]) this.step(steps[e.code] * (e.shiftKey ? 10 : 1));
    else if (e.code === 'KeyC' && !e.shiftKey) this.selectChosen();
    else if (e.code === 'KeyI' && !e.shiftKey) this.show(!this.dom.show.checked);
    else return;
    e.preventDefault();
  }

  step(k) {
    if (!this.candidates.length) return;
    this.index = Math.min(Math.max(0, this.index + k), this.candidates.length - 1);
    this.show(true);
  }

  selectChosen() {
    const chosen = chosenOf(this.plan, this.candidates);
    if (!chosen) return;
    this.index = this.candidates.indexOf(chosen);
    this.show(true);
  }

  show(on) {
    if (on !== this.shown) this.onShow?.(on);
    this.shown = on;
    this.dom.show.checked = on;
    this.redraw();
  }

  get selected() {
    return this.candidates[this.index] ?? null;
  }

  redraw() {
    const c = this.selected;
    const on = this.dom.show.checked;
    this.layer?.show(on);
    this.layer?.select(on ? c : null);
    this.onSelect?.(on ? c : null);
    this.dom.rank.textContent = c ? `rank ${c.rank} of ${this.candidates.length}` : 'no candidates';
    this.dom.info.replaceChildren(...(c ? describe(c, c === chosenOf(this.plan, this.candidates), this.plan) : []));
    this.requestRender();
  }

  // For tests/web: the selection and what the 3D layer drew.
  inspect() {
    return { selectedRank: this.selected?.rank ?? null, count: this.candidates.length, ...(this.layer?.drawn() ?? {}) };
  }
}

const cm = (v) => (Number.isFinite(v) ? (v * 100).toFixed(1) : '—');
const deg = (r) => (Number.isFinite(r) ? ((r * 180) / Math.PI).toFixed(1) : '—');
const sci = (v) => (Number.isFinite(v) ? Number(v).toExponential(2) : '—');

// Lines describing candidate c: status and why, f2D = Σ weight × term, the approach's pose.
function describe(c, chosen, plan) {
  const status = el('p', `candidate-status status-${c.status}`, chosen ? 'accepted: the chosen approach' : c.status.replace('_', ' '));
  const lines = [status];
  if (c.stage) status.append(el('span', 'muted', ` (${c.stage} stage)`));
  if (c.detail) lines.push(el('p', 'candidate-why', c.detail));
  for (const hit of c.rejection?.hits ?? []) {
    const at = Array.isArray(hit.point) ? ` at (${hit.point.map(cm).join(', ')}) cm` : '';
    lines.push(el('p', 'candidate-hit', `${hit.link} ↔ ${hit.obstacle.replace('_', ' ')}${at}`));
  }
  const w = plan?.config?.weights ?? {};
  const terms = TERMS.map((k) => `${w[k] ?? '?'} × ${k} ${sci(c.terms?.[k])}`).join(' + ');
  lines.push(el('p', 'candidate-f2d', `f2D ${sci(c.f2d)} = ${terms}`));
  lines.push(el('p', 'muted', `hand centre (${cm(c.x)}, ${cm(c.y)}) cm, θ ${deg(c.theta)}°, φ ${deg(c.phi)}°, ` +
    `touch at ${cm(c.h)} cm, palm at ${cm(c.z)} cm`));
  return lines;
}
