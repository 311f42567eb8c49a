// What the viewer tests need around the browser: a real trial directory made by the graspsim
// binary, `graspsim serve` on a free port, the viewer built from web/, and Debian's chromium
// driven by playwright-core. Every missing prerequisite fails with a message saying what to
// install: CI installs all of them (scripts/setup.sh), so a skip would hide a broken setup.
import { spawn, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

export const repo = resolve(dirname(fileURLToPath(import.meta.url)), '..', '..');
export const webDir = join(repo, 'web');
export const CHROMIUM = '/usr/bin/chromium';

// Chromium without a GPU renders WebGL on SwiftShader; since Chrome 130 that fallback must be
// allowed explicitly, or WebGL silently disappears. The network flags keep it from calling home
// (this machine's network is closed; refused connections would slow every start).
export const CHROMIUM_ARGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader', '--disable-quic',
  '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync',
];

export function requirePrerequisites() {
  const problems = [];
  // CTest passes the binary it built; by hand, the default build's.
  const graspsim = process.env.GRASPSIM_BIN ?? join(repo, 'build', 'bin', 'graspsim');
  if (!existsSync(graspsim)) problems.push(`${graspsim} is missing: build graspsim first (or set GRASPSIM_BIN)`);
  if (!existsSync(join(webDir, 'node_modules', 'playwright-core'))) problems.push(`${webDir}/node_modules is missing: run "npm ci" in web/ (scripts/setup.sh does)`);
  if (!existsSync(join(webDir, 'node_modules', 'three'))) problems.push('web/node_modules/three is missing: run "npm ci" in web/');
  if (!existsSync(CHROMIUM)) problems.push(`${CHROMIUM} is missing: apt-get install chromium (scripts/setup.sh does)`);
  if (problems.length) throw new Error(`web viewer test prerequisites missing:\n  - ${problems.join('\n  - ')}`);
  return graspsim;
}

// playwright-core is resolved from web/node_modules, where npm ci put it.
export function loadPlaywright() {
  return createRequire(join(webDir, 'package.json'))('playwright-core');
}

export const makeTempDir = (prefix) => mkdtempSync(join(tmpdir(), prefix));

export function run(cmd, args, what) {
  const r = spawnSync(cmd, args, { encoding: 'utf8' });
  // graspsim trial exits 1 for a non-success outcome; that is data, not a harness failure.
  if (r.error || r.status === null || r.status > 1) {
    throw new Error(`${what} failed (${r.error?.message ?? `exit ${r.status}`}):\n${r.stdout}\n${r.stderr}`);
  }
  return r;
}

// Writes a small campaign file (JSON, read like the YAML ones: docs/campaign-format.md) into dir.
export function writeCampaignFile(dir, campaign) {
  const file = join(dir, `${campaign.name}.json`);
  writeFileSync(file, JSON.stringify(campaign));
  return file;
}

// Runs a campaign file to its end (one job) into outDir; returns outDir.
export function runCampaign(graspsim, file, outDir) {
  run(graspsim, ['run', file, '--out', outDir, '--jobs', '1'], 'graspsim run');
  return outDir;
}

export function buildViewer(outDir) {
  run(process.execPath, [join(webDir, 'scripts', 'build.mjs'), '--out', outDir], 'building the viewer');
  return outDir;
}

async function freePort() {
  return new Promise((ok, fail) => {
    const s = createServer();
    s.on('error', fail);
    s.listen(0, '127.0.0.1', () => {
      const { port } = s.address();
      s.close(() => ok(port));
    });
  });
}

// Starts `graspsim serve DIR` and resolves once /api/campaign answers; returns {url, stop()}.
export function startServer(graspsim, dir, webRoot) {
  return startServing(graspsim, ['serve', dir, '--web', webRoot]);
}

// Runs `graspsim ARGS… --port P` (serve, or run/trial with --serve) on a free port and resolves
// once /api/campaign answers; returns {url, output(), stop()}.
export async function startServing(graspsim, args) {
  const port = await freePort();
  const child = spawn(graspsim, [...args, '--port', String(port)], { stdio: ['ignore', 'pipe', 'pipe'] });
  let output = '';
  child.stdout.on('data', (d) => (output += d));
  child.stderr.on('data', (d) => (output += d));
  const url = `http://127.0.0.1:${port}/`;
  const deadline = Date.now() + 15000;
  for (;;) {
    if (child.exitCode !== null) throw new Error(`graspsim ${args[0]} exited (${child.exitCode}):\n${output}`);
    try {
      const r = await fetch(`${url}api/campaign`);
      if (r.ok) break;
    } catch {
      // not listening yet
    }
    if (Date.now() > deadline) {
      child.kill();
      throw new Error(`graspsim ${args[0]} did not answer on ${url} within 15 s:\n${output}`);
    }
    await new Promise((r) => setTimeout(r, 50));
  }
  return {
    url,
    output: () => output,
    stop: () => new Promise((ok) => {
      if (child.exitCode !== null) return ok();
      child.once('exit', ok);
      child.kill('SIGTERM');
    }),
  };
}

export async function launchBrowser() {
  const { chromium } = loadPlaywright();
  // A persistent context on a fresh directory is Chromium's --user-data-dir; closing the context
  // removes the directory (each run left tens of MB in /tmp before).
  const profile = makeTempDir('graspsim-chromium-');
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    args: CHROMIUM_ARGS,
    viewport: { width: 1500, height: 980 },
  });
  const close = context.close.bind(context);
  context.close = async (...args) => {
    try {
      await close(...args);
    } finally {
      rmSync(profile, { recursive: true, force: true });
    }
  };
  return context;
}

// Collects console errors and uncaught page errors of a page; the tests require none.
export function watchErrors(page) {
  const errors = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  return errors;
}

export function artifactsDir() {
  const dir = process.env.GRASPSIM_ARTIFACTS ?? join(repo, 'build', 'artifacts');
  mkdirSync(dir, { recursive: true });
  return dir;
}

// Waits for the viewer's own state (window.graspsimViewer, read-only) to satisfy `check`; on a
// timeout the error shows the state. polling: 'raf' (every animation frame) or an interval [ms]:
// on a software renderer an animation frame can take a few hundred ms.
export async function waitForState(page, check, what, arg = null, { timeout = 60000, polling = 'raf' } = {}) {
  try {
    await page.waitForFunction(check, arg, { timeout, polling });
  } catch {
    const state = await page.evaluate(() => window.graspsimViewer?.state ?? null);
    throw new Error(`timed out waiting for ${what}; viewer state: ${JSON.stringify(state)}`);
  }
}

// Moves the viewer's timeline to t [s] as a user drags it: value set, input event fired.
export function dragTimeline(page, t) {
  return page.locator('#timeline').evaluate((el, to) => {
    el.value = String(to);
    el.dispatchEvent(new Event('input', { bubbles: true }));
  }, t);
}

// The page's JS heap in use [bytes] after a full garbage collection (Chromium's DevTools
// protocol: HeapProfiler.collectGarbage, Runtime.getHeapUsage).
export async function heapUsedAfterGc(cdp) {
  await cdp.send('HeapProfiler.collectGarbage');
  await cdp.send('HeapProfiler.collectGarbage'); // a second pass frees what the first unlinked
  return (await cdp.send('Runtime.getHeapUsage')).usedSize;
}
