// Builds the static viewer into web/dist (or --out DIR): index.html, style.css, the app's ES
// modules (src/) and the three.js files the app imports, copied from node_modules. No bundler:
// the browser resolves "three" through the import map in index.html, so what is served is
// exactly what is in the repository, one file per module.
import { cpSync, existsSync, mkdirSync, rmSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const webDir = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const outArg = process.argv.indexOf('--out');
const outDir = outArg > 0 ? resolve(process.argv[outArg + 1]) : join(webDir, 'dist');

const three = join(webDir, 'node_modules', 'three');
if (!existsSync(join(three, 'build', 'three.module.js'))) {
  console.error(`build: ${three} is missing; run "npm ci" in ${webDir} first`);
  process.exit(1);
}

// Only what the app imports: three.module.js pulls in three.core.js; OrbitControls imports "three".
const copies = [
  ['index.html', 'index.html'],
  ['live.html', 'live.html'],
  ['style.css', 'style.css'],
  ['src', 'src'],
  ['node_modules/three/build/three.module.js', 'vendor/three.module.js'],
  ['node_modules/three/build/three.core.js', 'vendor/three.core.js'],
  ['node_modules/three/examples/jsm/controls/OrbitControls.js', 'vendor/addons/controls/OrbitControls.js'],
  ['node_modules/three/LICENSE', 'vendor/LICENSE-three.txt'],
];

rmSync(outDir, { recursive: true, force: true });
for (const [from, to] of copies) {
  const target = join(outDir, to);
  mkdirSync(dirname(target), { recursive: true });
  cpSync(join(webDir, from), target, { recursive: true });
}
console.log(`build: wrote ${outDir}`);
