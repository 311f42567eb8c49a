// Timeline, play/pause, speed and time label. Owns the current time; calls onTime(t) whenever it
// changes (slider, playing, a jump to a marker). Playing advances in real time × speed and stops
// at the end. Markers show the result's instants (first touch, grasp, after lift); clicking one
// jumps there. Keys: space plays or pauses; "," or ← and "." or → pause and step one recorded
// frame back or forward (onStep(−1 | +1): the frames are the trial view's). onPlaying(bool) says
// when playing starts and stops.
import { el } from './format.js';
import { INSTANTS } from './results.js';

const STEP_KEYS = { Comma: -1, ArrowLeft: -1, Period: 1, ArrowRight: 1 };

export class Playback {
  constructor({ play, slider, label, speed, markers, onTime, onStep, onPlaying }) {
    Object.assign(this, { playButton: play, slider, label, speedSelect: speed, markerBox: markers, onTime, onStep, onPlaying });
    this.t = 0;
    this.tEnd = 0;
    this.ranges = new Map(); // key → tEnd [s] of each recording shown (setRange)
    this.playing = false;
    slider.addEventListener('input', () => this.seek(Number(slider.value)));
    play.addEventListener('click', () => this.toggle());
    document.addEventListener('keydown', (e) => this.key(e));
    this.setEnabled(false);
  }

  key(e) {
    if (e.altKey || e.ctrlKey || e.metaKey) return; // Alt+← is the browser's back
    const tag = e.target.tagName;
    if (e.code === 'Space' && !['INPUT', 'SELECT', 'BUTTON'].includes(tag)) {
      e.preventDefault();
      this.toggle();
      return;
    }
    const step = STEP_KEYS[e.code];
    // Arrows keep their meaning in lists and text fields; on the timeline they step frames.
    const ownsArrows = tag === 'SELECT' || (tag === 'INPUT' && e.target.type !== 'range' && e.target.type !== 'checkbox');
    if (!step || !this.enabled || ownsArrows) return;
    e.preventDefault();
    this.pause();
    this.onStep?.(step);
  }

  setEnabled(on) {
    this.enabled = on;
    this.slider.disabled = !on;
    this.playButton.disabled = !on;
    if (!on) {
      this.stop();
      this.label.textContent = 't = –';
    }
  }

  // Sets the time range [0, tEnd] of one recording shown (key: 'trial', or 'companion' for the
  // second engine side by side; null tEnd: no longer shown): the timeline spans the longest.
  // Keeps the current time when it still fits.
  setRange(tEnd, key = 'trial') {
    if (tEnd === null) this.ranges.delete(key);
    else this.ranges.set(key, Math.max(0, tEnd || 0));
    this.tEnd = Math.max(0, ...this.ranges.values());
    this.slider.max = String(this.tEnd);
    if (this.t > this.tEnd) this.t = this.tEnd;
    this.slider.value = String(this.t);
    this.updateLabel();
    this.placeMarkers();
  }

  // instants: readResult(…).instants, {first_touch, grasp, after_lift} [s], null when not reached.
  setMarkers(instants) {
    this.instants = instants ?? {};
    this.placeMarkers();
  }

  placeMarkers() {
    this.markerBox.replaceChildren();
    if (!(this.tEnd > 0)) return;
    for (const { key, label } of INSTANTS) {
      const t = this.instants?.[key];
      if (!Number.isFinite(t)) continue;
      const m = el('button', 'marker', label);
      m.type = 'button';
      m.dataset.instant = key;
      m.title = `${label}: ${t.toFixed(3)} s`;
      m.style.left = `${(100 * Math.min(t, this.tEnd)) / this.tEnd}%`;
      m.addEventListener('click', () => this.seek(t));
      this.markerBox.append(m);
    }
  }

  seek(t) {
    this.t = Math.min(Math.max(0, t), this.tEnd);
    this.slider.value = String(this.t);
    this.updateLabel();
    this.onTime(this.t);
  }

  updateLabel() {
    this.label.textContent = this.enabled ? `t = ${this.t.toFixed(3)} / ${this.tEnd.toFixed(2)} s` : 't = –';
  }

  toggle() {
    if (this.playing) this.pause();
    else this.play();
  }

  play() {
    if (!this.enabled || this.playing) return;
    if (this.t >= this.tEnd) this.seek(0);
    this.playing = true;
    this.playButton.textContent = '❚❚';
    this.onPlaying?.(true);
    this.lastTick = performance.now();
    const step = (now) => {
      if (!this.playing) return;
      this.advanceTo(now);
      if (this.t >= this.tEnd) this.pause();
      else requestAnimationFrame(step);
    };
    requestAnimationFrame(step);
  }

  // Moves the time on by the wall time since the last tick × speed.
  advanceTo(now) {
    const speed = Number(this.speedSelect.value) || 1;
    this.seek(this.t + (Math.max(0, now - this.lastTick) / 1000) * speed);
    this.lastTick = now;
  }

  // A pause between animation frames (which a software renderer can space by hundreds of ms)
  // still stops at the time reached then.
  pause() {
    if (this.playing) this.advanceTo(performance.now());
    this.stop();
  }

  stop() {
    if (this.playing) this.onPlaying?.(false);
    this.playing = false;
    this.playButton.textContent = '▶';
  }
}
