// Where a played frame's time goes in headless Chromium: a DevTools timeline trace (CDP Tracing)
// of `ms` of playback, summed per thread. Without a GPU, Chromium composites the page in
// software, so the renderer's main thread reads every WebGL frame back from the GPU process
// (GLES2::ReadPixels) and waits there while SwiftShader rasterises it (the GPU process's WebGL
// tasks); the viewer's own work is its animation-frame callbacks (posing, heatmaps, three.js's
// render call). web/README.md, "Performance", quotes these figures.

const CATEGORIES = 'devtools.timeline,disabled-by-default-devtools.timeline,gpu';

// [ms] covered by the union of intervals [[start, end], …] [µs]: tasks nest (a task run inside
// another's wait), and the time is counted once.
function coveredMs(intervals) {
  let total = 0;
  let end = -Infinity;
  for (const [a, b] of intervals.sort((x, y) => x[0] - y[0])) {
    if (b <= end) continue;
    total += b - Math.max(a, end);
    end = b;
  }
  return total / 1000;
}

// Sums complete events' durations [ms] by thread name and event name ({'CrRendererMain':
// {busy, FireAnimationFrame, …}}; busy: the time in any task). Of several processes with a thread
// of one name, the busiest's (the viewer's renderer).
function sumByThread(events) {
  const names = new Map();
  for (const e of events) if (e.ph === 'M' && e.name === 'thread_name') names.set(`${e.pid}:${e.tid}`, e.args.name);
  const perThread = new Map(); // "pid:tid" → {event name → ms}
  const tasks = new Map(); // "pid:tid" → [[start, end] µs of each task]
  for (const e of events) {
    if (e.ph !== 'X' || !e.dur) continue;
    const key = `${e.pid}:${e.tid}`;
    const sums = perThread.get(key) ?? {};
    sums[e.name] = (sums[e.name] ?? 0) + e.dur / 1000;
    perThread.set(key, sums);
    if (e.name !== 'RunTask') continue;
    if (!tasks.has(key)) tasks.set(key, []);
    tasks.get(key).push([e.ts, e.ts + e.dur]);
  }
  for (const [key, sums] of perThread) sums.busy = coveredMs(tasks.get(key) ?? []);
  const byName = {};
  for (const [key, sums] of perThread) {
    const name = names.get(key) ?? key;
    if (!byName[name] || sums.busy > byName[name].busy) byName[name] = sums;
  }
  return byName;
}

// Plays from the first touch for `ms` under a trace; per animation frame [ms]: mainBusy (the
// renderer main thread's tasks), readPixels (of it, waiting for the GPU process's pixels),
// animationFrame (the viewer's callbacks), gpuWebgl (the GPU process rasterising WebGL).
export async function tracePlayback(page, ms) {
  await page.locator('.marker[data-instant="first_touch"]').click();
  const cdp = await page.context().newCDPSession(page);
  const events = [];
  cdp.on('Tracing.dataCollected', (d) => events.push(...d.value));
  const complete = new Promise((ok) => cdp.once('Tracing.tracingComplete', ok));
  await cdp.send('Tracing.start', { categories: CATEGORIES, transferMode: 'ReportEvents' });
  const frames = await page.evaluate(async (ms) => {
    const play = document.getElementById('play');
    play.click();
    let n = 0;
    const t0 = performance.now();
    await new Promise((ok) => {
      const tick = (t) => (++n, t - t0 < ms ? requestAnimationFrame(tick) : ok());
      requestAnimationFrame(tick);
    });
    play.click();
    return n;
  }, ms);
  await cdp.send('Tracing.end');
  await complete;
  await cdp.detach();
  const { CrRendererMain: main = {}, CrGpuMain: gpu = {} } = sumByThread(events);
  const per = (x) => (x ?? 0) / Math.max(1, frames);
  return {
    frames,
    mainBusy: per(main.busy),
    readPixels: per(main['GLES2::ReadPixels']),
    animationFrame: per(main.FireAnimationFrame),
    gpuWebgl: per(gpu.WebGL),
  };
}
