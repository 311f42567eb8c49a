// Number and text formatting shared by the panels. Missing values (null, undefined, NaN) print
// as an em dash so a table never shows "null" or "NaN".
import { outcomeClass, outcomeMeaning } from './results.js';

const missing = (v) => v === null || v === undefined || (typeof v === 'number' && !Number.isFinite(v));

export function num(v, digits = 3, unit = '') {
  if (missing(v)) return '—';
  if (typeof v !== 'number') return String(v);
  const a = Math.abs(v);
  let s = a !== 0 && (a < 1e-3 || a >= 1e5) ? v.toExponential(2) : v.toFixed(digits);
  if (/^-0\.?0*$/.test(s)) s = s.slice(1); // a rounded tiny negative reads as a sign error
  return unit ? `${s} ${unit}` : s;
}

export const mm = (metres, digits = 1) => (missing(metres) ? '—' : num(metres * 1000, digits, 'mm'));
export const seconds = (t) => (missing(t) ? '—' : `${t.toFixed(3)} s`);
export const yesNo = (b) => (b === true ? 'yes' : b === false ? 'no' : '—');

// Creates an element with a class and text: the viewer never writes server strings as HTML.
export function el(tag, className = '', text = '') {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== '') e.textContent = text;
  return e;
}

// An outcome as a coloured badge, its meaning as the tooltip.
export function outcomeBadge(outcome) {
  const badge = el('span', outcomeClass(outcome), outcome ?? '—');
  badge.title = outcomeMeaning(outcome);
  return badge;
}
