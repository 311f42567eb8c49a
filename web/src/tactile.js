// The six tactile pads as heatmaps on canvases, drawn like report.png: grouped per finger, distal
// pad above proximal, fingertip up (row i runs along the pad's x from base to tip), one colour
// scale 0–100 kPa for all pads, the pad's total normal force underneath.
import { cssColour, magnitudeColour, PRESSURE_MAX_PA, samePressures } from './colormap.js';
import { el } from './format.js';

const CELL = 9; // px per cell

const FINGERS = ['f1', 'f2', 'thumb'];

// Pads of the scene → [{label, pads: [{index, name, rows, cols}]}], distal first in each finger.
function fingerStacks(pads) {
  const stacks = FINGERS.map((label) => ({ label, pads: [] }));
  const others = [];
  pads.forEach((p, index) => {
    const pad = { index, name: p.name ?? `pad ${index}`, rows: p.rows | 0, cols: p.cols | 0 };
    if (pad.rows <= 0 || pad.cols <= 0) return;
    const f = FINGERS.findIndex((f) => pad.name.includes(`_${f}_`) || pad.name.startsWith(`${f}_`));
    if (f < 0) others.push({ label: pad.name, pads: [pad] });
    else if (pad.name.includes('distal')) stacks[f].pads.unshift(pad);
    else stacks[f].pads.push(pad);
  });
  return [...stacks.filter((s) => s.pads.length), ...others];
}

export class TactilePanel {
  // timeLabel: where the shown frame's time is written; legend: with the colour bar and caption
  // (the second engine's pads, side by side, share the first one's).
  constructor(container, timeLabel, { legend = true } = {}) {
    this.container = container;
    this.timeLabel = timeLabel;
    this.legend = legend;
    this.canvases = []; // by pad index
    this.drawn = new WeakMap(); // canvas → the pressures it shows (null: none)
    this.forceLabels = [];
    this.pads = [];
  }

  // Builds the canvases for a scene's pads; an empty list shows a note instead.
  setPads(pads) {
    this.releaseCanvases();
    this.pads = pads ?? [];
    this.forceLabels = [];
    if (this.pads.length === 0) {
      this.showNote('this scene has no tactile pads');
      return;
    }
    const row = el('div', 'tactile-row');
    for (const stack of fingerStacks(this.pads)) {
      const column = el('div', 'finger');
      column.append(el('div', 'finger-label', stack.label));
      for (const pad of stack.pads) {
        const canvas = el('canvas', 'pad');
        canvas.width = pad.cols * CELL;
        canvas.height = pad.rows * CELL;
        canvas.title = pad.name;
        canvas.dataset.pad = pad.name;
        const force = el('div', 'pad-force', '– N');
        column.append(canvas, force);
        this.canvases[pad.index] = canvas;
        this.forceLabels[pad.index] = force;
        this.drawPad(pad.index, null);
      }
      row.append(column);
    }
    if (this.legend) row.append(colourBar(), legendCaption());
    this.container.replaceChildren(row);
  }

  // Writes the shown frame's time into `label` from now on (the old label is emptied).
  setTimeLabel(label) {
    if (label === this.timeLabel) return;
    label.textContent = this.timeLabel.textContent;
    this.timeLabel.textContent = '';
    this.timeLabel = label;
  }

  showNote(text) {
    this.releaseCanvases();
    this.container.replaceChildren(el('p', 'empty', text));
    this.timeLabel.textContent = '';
  }

  // Empties the old heatmap canvases: their pixel buffers are freed now, not at some later
  // garbage collection.
  releaseCanvases() {
    for (const c of this.canvases) if (c) c.width = c.height = 0;
    this.canvases = [];
  }

  // frame: a recorded or live frame (may lack tactile arrays: pads are then drawn empty). A pad
  // whose pressures and force are those already drawn is left as it is: while playing, most
  // frames change few pads (none before the first touch), and every redraw costs a fill per cell
  // and a relayout of the label.
  show(frame) {
    if (this.canvases.length === 0) return;
    setText(this.timeLabel, frame ? `t = ${frame.t.toFixed(3)} s` : '');
    for (let i = 0; i < this.pads.length; ++i) {
      this.drawPad(i, frame?.tactile?.[i] ?? null);
      const f = frame?.tactile_force?.[i];
      if (this.forceLabels[i]) setText(this.forceLabels[i], Number.isFinite(f) ? `${f.toFixed(2)} N` : '– N');
    }
  }

  drawPad(index, pressures) {
    const canvas = this.canvases[index];
    if (!canvas || (this.drawn.has(canvas) && samePressures(this.drawn.get(canvas), pressures))) return;
    this.drawn.set(canvas, pressures);
    const { rows, cols } = this.pads[index];
    const g = canvas.getContext('2d');
    const ok = Array.isArray(pressures) && pressures.length === rows * cols;
    for (let i = 0; i < rows; ++i) {
      for (let j = 0; j < cols; ++j) {
        g.fillStyle = ok ? cssColour(magnitudeColour(pressures[i * cols + j] / PRESSURE_MAX_PA)) : '#d9dce1';
        g.fillRect(j * CELL, (rows - 1 - i) * CELL, CELL, CELL);
      }
    }
  }
}

// Changing a text node relayouts its line: only when the text changes.
function setText(node, text) {
  if (node.textContent !== text) node.textContent = text;
}

function legendCaption() {
  return el('p', 'caption tactile-caption',
    'Cell pressure, 0–100 kPa on one scale for all pads (the reports\' colour map); each pad drawn ' +
    'with the finger\'s base down and tip up, distal pad above proximal; N = the pad\'s total ' +
    'normal force. The same colours are on the pads in 3D ("pad cells").');
}

function colourBar() {
  const box = el('div', 'colour-bar');
  box.append(el('div', 'bar-title', 'kPa'));
  const inner = el('div', 'bar-inner');
  const canvas = el('canvas');
  canvas.width = 14;
  canvas.height = 200;
  const g = canvas.getContext('2d');
  for (let y = 0; y < canvas.height; ++y) {
    g.fillStyle = cssColour(magnitudeColour(1 - y / (canvas.height - 1)));
    g.fillRect(0, y, canvas.width, 1);
  }
  const ticks = el('div', 'bar-ticks');
  for (const kpa of [100, 75, 50, 25, 0]) ticks.append(el('span', '', String(kpa)));
  inner.append(canvas, ticks);
  box.append(inner);
  return box;
}
