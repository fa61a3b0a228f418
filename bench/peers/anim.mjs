#!/usr/bin/env node
// Animation agreement with three.js (issue 11 item 8): the same glTF, clip, time and camera
// posed by three.js's AnimationMixer (r187, in Debian's headless Chromium) and by
// `eclat render MODEL --animation N --time T`, each drawn as a silhouette (three.js:
// MeshBasicMaterial white, double-sided, on black; Éclat: bench/peers/anim/mask.json, constant
// white on black, no culling), and the IoU of the two silhouettes printed per time.
//
//   node bench/peers/anim.mjs MODEL... [--times 0.3,1.1,1.9] [--animation 0] [--size 640x480]
//                            [--camera PX,PY,PZ/TX,TY,TZ/FOVY] [--out DIR] [--min-iou 0.98]
//
// The camera is fixed and given to both sides: by default framed on the union of three.js's
// skinned boxes at the requested times (Éclat's automatic camera formula: 45° vertical fov, from
// +Z and a little above, the bounding sphere fitted), printed, then written into Éclat's scene
// file and set on three.js's PerspectiveCamera. Exit status: 0 when every IoU ≥ --min-iou, 1 when
// one is below, 2 for bad usage, 77 (with --skip-missing) when Chromium, three, eclat or a model
// is absent.
// Options: --eclat PATH, --chromium PATH, --json (one object per comparison). See README.md.
import { spawn } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { launchBrowser, startServer, writeDataUrl } from './browser.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const repo = path.resolve(here, '../..');
const maskPipeline = path.join(here, 'anim/mask.json');

function usage(message) {
  process.stderr.write(`anim.mjs: ${message}\nusage: node bench/peers/anim.mjs MODEL... [--times T,T,...] [--animation N] ` +
                       '[--size WxH] [--camera PX,PY,PZ/TX,TY,TZ/FOVY] [--out DIR] [--min-iou X] [--json]\n');
  process.exit(2);
}

function numbers(text, count, what) {
  const xs = text.split(',').map(Number);
  if ((count && xs.length !== count) || xs.some((x) => !Number.isFinite(x))) usage(`bad ${what} '${text}'`);
  return xs;
}

function parseArgs(argv) {
  const o = { models: [], times: [0.3, 1.1, 1.9], clip: 0, size: '640x480', camera: null, out: null, minIou: 0.98,
              json: false, skipMissing: false, eclat: path.join(repo, 'build/apps/eclat/eclat'), chromium: '/usr/bin/chromium' };
  for (let i = 0; i < argv.length; ++i) {
    const a = argv[i];
    const next = () => { if (i + 1 >= argv.length) usage(`${a} needs a value`); return argv[++i]; };
    if (a === '--times') o.times = numbers(next(), 0, '--times');
    else if (a === '--animation') { o.clip = Number(next()); if (!Number.isInteger(o.clip) || o.clip < 0) usage('--animation: a 0-based index'); }
    else if (a === '--size') o.size = next();
    else if (a === '--camera') {
      const parts = next().split('/');
      if (parts.length !== 3) usage('--camera: PX,PY,PZ/TX,TY,TZ/FOVY');
      o.camera = { position: numbers(parts[0], 3, 'camera position'), target: numbers(parts[1], 3, 'camera target'),
                   fovY: numbers(parts[2], 1, 'camera fovY')[0] };
    } else if (a === '--out') o.out = path.resolve(next());
    else if (a === '--min-iou') o.minIou = Number(next());
    else if (a === '--eclat') o.eclat = path.resolve(next());
    else if (a === '--chromium') o.chromium = next();
    else if (a === '--json') o.json = true;
    else if (a === '--skip-missing') o.skipMissing = true;
    else if (a.startsWith('--')) usage(`unknown option ${a}`);
    else o.models.push(path.resolve(a));
  }
  if (!o.models.length) usage('no model given');
  if (!o.times.length) usage('--times: no time given');
  for (const m of o.models) if (!existsSync(m) && !o.skipMissing) usage(`no such file: ${m}`);
  const [w, h] = o.size.split('x').map(Number);
  if (!(w > 0 && h > 0)) usage(`bad --size '${o.size}' (WIDTHxHEIGHT)`);
  o.width = w; o.height = h;
  return o;
}

// What the comparison needs but CI may lack: a ctest passes --skip-missing and reads 77 as a skip.
function missingPrerequisite(o) {
  for (const m of o.models) if (!existsSync(m)) return `no such file: ${m} (the samples of ../shared/gltf-samples?)`;
  if (!existsSync(o.chromium)) return `no Chromium at ${o.chromium} (apt-get install chromium, or --chromium PATH)`;
  if (!existsSync(path.join(here, 'node_modules/three')) || !existsSync(path.join(here, 'node_modules/playwright-core')))
    return 'no three / playwright-core in bench/peers/node_modules (cd bench/peers && npm ci)';
  if (!existsSync(o.eclat)) return `no eclat at ${o.eclat} (build first, or --eclat PATH)`;
  return null;
}

function run(cmd, args) {
  return new Promise((resolve, reject) => {
    const child = spawn(cmd, args, { env: { ...process.env, GALLIUM_DRIVER: 'llvmpipe', LIBGL_ALWAYS_SOFTWARE: '1' } });
    let stdout = '', stderr = '';
    child.stdout.on('data', (d) => { stdout += d; });
    child.stderr.on('data', (d) => { stderr += d; });
    child.on('error', reject);
    child.on('close', (code) => resolve({ code, stdout, stderr }));
  });
}

// Éclat's automatic camera formula (engine/scene/gltf_instance.cpp, frame_bounds), on a box.
function frameBox(box) {
  const centre = [0, 1, 2].map((k) => 0.5 * (box.min[k] + box.max[k]));
  const radius = Math.max(0.5 * Math.hypot(...[0, 1, 2].map((k) => box.max[k] - box.min[k])), 1e-4);
  const fovY = 45;
  const distance = radius / Math.sin((fovY * Math.PI) / 360) * 1.05;
  const dir = [0, 0.25, 1].map((x) => x / Math.hypot(0, 0.25, 1));
  return { position: centre.map((c, k) => c + distance * dir[k]), target: centre, fovY };
}

function withPlanes(camera) {
  const d = Math.hypot(...camera.position.map((p, k) => p - camera.target[k]));
  // Generous planes: nothing of the model is clipped on either side.
  return { ...camera, up: [0, 1, 0], near: d * 0.01, far: d * 100 };
}

const vec = (v) => v.map((x) => +x.toFixed(4)).join(',');

async function renderEclat(o, model, camera, time, work, name) {
  const scene = path.join(work, `${name}.json`);
  writeFileSync(scene, JSON.stringify({
    description: 'bench/peers/anim.mjs: a fixed camera on one glTF placement',
    camera: { position: camera.position, target: camera.target, up: camera.up, fovY: camera.fovY, near: camera.near, far: camera.far },
    entities: [{ name: 'model', gltf: path.relative(work, model) }],  // relative: scenes name no absolute paths
  }, null, 1));
  const png = path.join(work, `${name}.png`);
  const r = await run(o.eclat, ['--allow-path', path.dirname(model), '--allow-path', path.dirname(maskPipeline), 'render', scene,
                                '-o', png, '--size', o.size, '--pipeline', maskPipeline,
                                '--animation', String(o.clip), '--time', String(time)]);
  if (r.code !== 0) throw new Error(`eclat render failed (${r.code}): ${r.stderr}`);
  return png;
}

async function main() {
  const o = parseArgs(process.argv.slice(2));
  const missing = missingPrerequisite(o);
  if (missing) {
    process.stderr.write(`anim.mjs: ${missing}\n`);
    process.exit(o.skipMissing ? 77 : 2);
  }
  const work = mkdtempSync(path.join(tmpdir(), 'eclat-anim-'));
  const server = await startServer(o.models, work);
  const port = server.address().port;
  const browser = await launchBrowser(o.chromium);
  let worst = 1;
  try {
    const page = await browser.newPage({ viewport: { width: o.width, height: o.height } });
    page.on('pageerror', (e) => process.stderr.write(`three.js page: ${e}\n`));
    await page.goto(`http://127.0.0.1:${port}/threejs/anim.html`);
    await page.waitForFunction(() => window.animReady === true);
    const info = await page.evaluate(() => window.anim.info());
    if (!o.json) console.log(`three.js r${info.three}, WebGL on: ${info.renderer}; ${o.size}; clip ${o.clip}`);
    if (!/llvmpipe/i.test(info.renderer)) process.stderr.write(`anim.mjs: warning: Chromium's WebGL is not on llvmpipe (${info.renderer})\n`);
    if (o.out) mkdirSync(o.out, { recursive: true });
    for (let k = 0; k < o.models.length; ++k) {
      const model = o.models[k];
      const base = path.basename(model, path.extname(model));
      const url = `http://127.0.0.1:${port}/models/${k}/${path.basename(model)}`;
      const loaded = await page.evaluate(([u, c, ts]) => window.anim.load(u, c, ts), [url, o.clip, o.times]);
      if (!loaded.box) throw new Error(`${model}: no clip ${o.clip} (three.js sees ${loaded.clips.length})`);
      const clip = loaded.clips[o.clip];
      const camera = withPlanes(o.camera ?? frameBox(loaded.box));
      if (!o.json)
        console.log(`${path.basename(model)}: clip ${o.clip} '${clip.name}' (${clip.duration.toFixed(3)} s); camera ` +
                    `${vec(camera.position)}/${vec(camera.target)}/${camera.fovY}`);
      for (const t of o.times) {
        const name = `${base}-t${t}`;
        await renderEclat(o, model, camera, t, work, `${k}-${name}`);
        const r = await page.evaluate(([c, time, cam, w, h, u, want]) => window.anim.compare(c, time, cam, w, h, u, want),
          [o.clip, t, camera, o.width, o.height, `/work/${k}-${name}.png`, Boolean(o.out)]);
        worst = Math.min(worst, r.iou);
        if (o.out) {
          writeFileSync(path.join(o.out, `${name}-eclat.png`), readFileSync(path.join(work, `${k}-${name}.png`)));
          writeDataUrl(r.threePng, path.join(o.out, `${name}-three.png`));
          writeDataUrl(r.diffPng, path.join(o.out, `${name}-diff.png`));
        }
        if (o.json) {
          process.stdout.write(JSON.stringify({ model: path.basename(model), clip: o.clip, time: t, camera, iou: r.iou,
            eclat_pixels: r.eclatPixels, three_pixels: r.threePixels, eclat_only: r.onlyEclat, three_only: r.onlyThree }) + '\n');
        } else {
          console.log(`  t = ${t} s: IoU ${r.iou.toFixed(4)} (Éclat ${r.eclatPixels} px, three.js ${r.threePixels} px; ` +
                      `Éclat only ${r.onlyEclat}, three.js only ${r.onlyThree})`);
        }
        if (r.eclatPixels === 0 || r.threePixels === 0) throw new Error(`${name}: an empty silhouette (camera misses the model?)`);
      }
    }
  } finally {
    await browser.close();
    server.close();
    rmSync(work, { recursive: true, force: true });
  }
  if (!o.json) console.log(`lowest IoU ${worst.toFixed(4)} (target ≥ ${o.minIou})`);
  process.exit(worst >= o.minIou ? 0 : 1);
}

main().catch((e) => { process.stderr.write(`anim.mjs: ${e.stack ?? e}\n`); process.exit(1); });
