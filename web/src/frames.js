// The frames of one trial, sorted by time: loaded from /frames in chunks (the server answers at
// most 2000 frames per request) or appended one by one from the live stream. Lookup is by time,
// nearest frame, so the timeline never has to wait for the whole recording.
import { api } from './api.js';

// The server's cap per answer is 2000 frames; smaller windows show progress sooner.
const CHUNK_FRAMES = 500;
const OVERVIEW_FRAMES = 100;
const PARALLEL = 2;

export class FrameStore {
  constructor() {
    this.frames = [];
    this.generation = 0; // bumped by clear(): an old load stops appending to a new trial's store
    this.aborter = new AbortController(); // aborted by clear(): an old load's requests stop too
  }

  clear() {
    this.frames = [];
    this.generation += 1;
    this.aborter.abort();
    this.aborter = new AbortController();
  }

  get length() {
    return this.frames.length;
  }

  get lastTime() {
    return this.frames.length ? this.frames[this.frames.length - 1].t : -Infinity;
  }

  // Appends frames later than the newest one (the live stream: always in time order).
  append(list) {
    for (const f of list) if (f && Number.isFinite(f.t) && f.t > this.lastTime) this.frames.push(f);
  }

  // Merges frames from anywhere in time (an overview pass, then full-rate chunks); one per t.
  merge(list) {
    const fresh = list.filter((f) => f && Number.isFinite(f.t));
    if (fresh.length === 0) return;
    if (fresh[0].t > this.lastTime) {
      this.append(fresh);
      return;
    }
    const all = this.frames.concat(fresh).sort((a, b) => a.t - b.t);
    this.frames = all.filter((f, i) => i === 0 || f.t !== all[i - 1].t);
  }

  // The frame nearest to time t, or null when empty.
  at(t) {
    const i = this.indexAt(t);
    return i < 0 ? null : this.frames[i];
  }

  // The frame `step` recorded frames after (step < 0: before) the one nearest to t, clamped to
  // the first and last frame; null when empty.
  neighbour(t, step) {
    const i = this.indexAt(t);
    if (i < 0) return null;
    return this.frames[Math.min(this.frames.length - 1, Math.max(0, i + step))];
  }

  // Index of the frame nearest to t (the earlier one on a tie), −1 when empty.
  indexAt(t) {
    const a = this.frames;
    if (a.length === 0) return -1;
    let lo = 0;
    let hi = a.length - 1;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (a[mid].t < t) lo = mid + 1;
      else hi = mid;
    }
    if (lo > 0 && Math.abs(a[lo - 1].t - t) <= Math.abs(a[lo].t - t)) return lo - 1;
    return lo;
  }

  // Loads the whole recording in two passes, calling onChunk(store) after every answer: first
  // every k-th frame (≤ OVERVIEW_FRAMES, one request) so the whole timeline is usable at once,
  // then every frame in windows of ≤ CHUNK_FRAMES (by the recording's mean rate), PARALLEL at a
  // time (the server answers requests on several threads). A window the server still cuts
  // (truncated) is continued after the last frame received. Resolves with the number of frames
  // (early, without error, when clear() is called meanwhile: its requests are aborted); throws
  // on a server error.
  async load(trialId, { count, tEnd, dt }, onChunk) {
    const generation = this.generation;
    const { signal } = this.aborter;
    const stale = () => generation !== this.generation; // the store was cleared for another trial
    const get = (from, to, stride) => api.frames(trialId, from, to, stride, signal);
    try {
      const eps = Math.max(dt || 0, 1e-6) / 2;
      const known = count > 1 && tEnd > 0;
      const end = known ? tEnd + eps : 1e9; // unknown length: ask for everything, follow truncation
      if (known && count > 2 * OVERVIEW_FRAMES) {
        const answer = await get(0, end, Math.ceil(count / OVERVIEW_FRAMES));
        if (stale()) return this.frames.length;
        this.merge(answer?.frames ?? []);
        onChunk?.(this);
      }
      // Bounds are inclusive: a frame exactly on a window border comes twice and is kept once.
      const step = known ? (tEnd * (CHUNK_FRAMES - 10)) / count : Infinity;
      const windows = [];
      for (let a = 0; a < end; a += step) windows.push([a, Math.min(a + step, end)]);
      await this.loadWindows(windows, { get, stale, eps, onChunk });
    } catch (e) {
      if (!(e.name === 'AbortError' && stale())) throw e;
    }
    return this.frames.length;
  }

  // Loads time windows [from, to] PARALLEL at a time, following truncated answers.
  async loadWindows(windows, { get, stale, eps, onChunk }) {
    const loadWindow = async ([from, to]) => {
      while (!stale()) {
        const answer = await get(from, to, 1);
        if (stale()) return;
        const frames = Array.isArray(answer?.frames) ? answer.frames : [];
        this.merge(frames);
        onChunk?.(this);
        if (!answer?.truncated || frames.length === 0) return;
        from = frames[frames.length - 1].t + eps;
      }
    };
    let next = 0;
    const worker = async () => {
      while (next < windows.length && !stale()) await loadWindow(windows[next++]);
    };
    await Promise.all(Array.from({ length: PARALLEL }, worker));
  }
}
