#!/usr/bin/env node
// Éclat beside three.js (r187, MeshPhongMaterial) in Debian's headless Chromium, ANGLE on the
// same llvmpipe, runs alternating so a noisy machine slows both sides alike.
//
//   node bench/peers/peer.mjs cold   MODEL [--runs 5] [--size 1280x720]
//   node bench/peers/peer.mjs steady MODEL [--runs 5] [--frames 60]
//   node bench/peers/peer.mjs batch  MODEL... [--repeat 5] [--runs 3]
//   node bench/peers/peer.mjs all    MODEL [MODEL...]        (the three above, in that order)
//   node bench/peers/peer.mjs shot   MODEL OUT.png           (three.js's image, to compare by eye)
//
// Options: --eclat PATH (default build/apps/eclat/eclat), --chromium PATH (default
// /usr/bin/chromium), --json (one JSON object per measurement on stdout). See README.md.
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync, existsSync, mkdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { launchBrowser, startServer, writeDataUrl } from './browser.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const repo = path.resolve(here, '../..');

function parseArgs(argv) {
  const o = { mode: argv[0], models: [], runs: 5, frames: 60, repeat: 5, size: '1280x720', json: false,
              eclat: path.join(repo, 'build/apps/eclat/eclat'), chromium: '/usr/bin/chromium', out: null };
  for (let i = 1; i < argv.length; ++i) {
    const a = argv[i];
    const next = () => { if (i + 1 >= argv.length) usage(`${a} needs a value`); return argv[++i]; };
    if (a === '--runs') o.runs = +next();
    else if (a === '--frames') o.frames = +next();
    else if (a === '--repeat') o.repeat = +next();
    else if (a === '--size') o.size = next();
    else if (a === '--eclat') o.eclat = path.resolve(next());
    else if (a === '--chromium') o.chromium = next();
    else if (a === '--json') o.json = true;
    else if (a.startsWith('--')) usage(`unknown option ${a}`);
    else o.models.push(path.resolve(a));
  }
  if (!['cold', 'steady', 'batch', 'all', 'shot'].includes(o.mode)) usage(`unknown mode '${o.mode ?? ''}'`);
  if (o.mode === 'shot') { o.out = o.models.pop(); if (!o.out) usage('shot needs MODEL OUT.png'); }
  if (!o.models.length) usage('no model given');
  for (const m of o.models) if (!existsSync(m)) usage(`no such file: ${m}`);
  const [w, h] = o.size.split('x').map(Number);
  if (!(w > 0 && h > 0)) usage(`bad --size '${o.size}' (WIDTHxHEIGHT)`);
  o.width = w; o.height = h;
  return o;
}

function usage(message) {
  process.stderr.write(`peer.mjs: ${message}\nusage: node bench/peers/peer.mjs cold|steady|batch|all|shot MODEL... [options]\n`);
  process.exit(2);
}

// ---- statistics -----------------------------------------------------------------------------
const median = (xs) => { const s = [...xs].sort((a, b) => a - b); const n = s.length;
  return n ? (n % 2 ? s[(n - 1) / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2])) : NaN; };
const fmt = (x) => (x >= 100 ? x.toFixed(0) : x.toFixed(1));
const range = (xs) => `${fmt(Math.min(...xs))}–${fmt(Math.max(...xs))}`;

// ---- three.js in Chromium (the server and browser: browser.mjs) ---------------------------
const modelUrl = (server, models, k) => `http://127.0.0.1:${server.address().port}/models/${k}/${path.basename(models[k])}`;

async function openPage(browser, server, o) {
  const page = await browser.newPage({ viewport: { width: o.width, height: o.height } });
  page.on('pageerror', (e) => process.stderr.write(`three.js page: ${e}\n`));
  await page.goto(`http://127.0.0.1:${server.address().port}/threejs/page.html`);
  await page.waitForFunction(() => window.peerReady === true);
  return page;
}

// Process start → PNG on disk, as a user of three.js in CI waits for it.
async function threeCold(o, server, models, outPng) {
  const t0 = performance.now();
  const browser = await launchBrowser(o.chromium);
  try {
    const page = await openPage(browser, server, o);
    const r = await page.evaluate(([u, w, h]) => window.peer.snapshot(u, w, h, true), [modelUrl(server, models, 0), o.width, o.height]);
    writeDataUrl(r.png, outPng);
    return { wall_ms: performance.now() - t0, ...r, png: undefined };
  } finally { await browser.close(); }
}

// ---- Éclat ----------------------------------------------------------------------------------
function run(cmd, args) {
  return new Promise((resolve, reject) => {
    const t0 = performance.now();
    const child = spawn(cmd, args, { env: { ...process.env, GALLIUM_DRIVER: 'llvmpipe', LIBGL_ALWAYS_SOFTWARE: '1' } });
    let stdout = '', stderr = '';
    child.stdout.on('data', (d) => { stdout += d; });
    child.stderr.on('data', (d) => { stderr += d; });
    child.on('error', reject);
    child.on('close', (code) => {
      const wall_ms = performance.now() - t0;
      resolve({ code, stdout, stderr, wall_ms });
    });
  });
}

async function eclatCold(o, model, outPng) {
  const r = await run(o.eclat, ['render', model, '-o', outPng, '--size', o.size]);
  if (r.code !== 0) throw new Error(`eclat render failed (${r.code}): ${r.stderr}`);
  return { wall_ms: r.wall_ms };
}

async function eclatSteady(o, model, outPng) {
  const r = await run(o.eclat, ['render', model, '-o', outPng, '--size', o.size, '--frames', String(o.frames + 1), '--timings']);
  if (r.code !== 0) throw new Error(`eclat render --frames failed (${r.code}): ${r.stderr}`);
  const m = r.stderr.match(/eclat: frames \d+ \| median ([\d.]+) ms/);
  if (!m) throw new Error(`no frames line in eclat's stderr (is --frames supported?):\n${r.stderr}`);
  return { frame_ms: +m[1] };
}

// ---- modes ----------------------------------------------------------------------------------
function report(o, what, eclat, three) {
  const e = median(eclat), t = median(three);
  if (o.json) process.stdout.write(JSON.stringify({ what, eclat_ms: eclat, three_ms: three, eclat_median: e, three_median: t, ratio: e / t }) + '\n');
  else console.log(`${what}: Éclat ${fmt(e)} ms (${range(eclat)}) | three.js ${fmt(t)} ms (${range(three)}) | ratio ${(e / t).toFixed(2)}`);
}

async function cold(o, server, work) {
  const model = o.models[0];
  const eclat = [], three = [];
  // One untimed run each: disk cache, Mesa's shader cache and Chromium's profile as a second run finds them.
  await eclatCold(o, model, path.join(work, 'eclat.png'));
  await threeCold(o, server, [model], path.join(work, 'three.png'));
  for (let i = 0; i < o.runs; ++i) {
    eclat.push((await eclatCold(o, model, path.join(work, 'eclat.png'))).wall_ms);
    three.push((await threeCold(o, server, [model], path.join(work, 'three.png'))).wall_ms);
  }
  report(o, `cold ${path.basename(model)} (process start → PNG)`, eclat, three);
}

async function steady(o, server, work) {
  const model = o.models[0];
  const eclat = [], three = [];
  const browser = await launchBrowser(o.chromium);
  try {
    const page = await openPage(browser, server, o);
    await page.evaluate(([u, w, h]) => window.peer.snapshot(u, w, h, false), [modelUrl(server, [model], 0), o.width, o.height]);
    for (let i = 0; i < o.runs; ++i) {
      eclat.push((await eclatSteady(o, model, path.join(work, 'eclat.png'))).frame_ms);
      const times = await page.evaluate((n) => window.peer.steady(n + 1), o.frames);
      three.push(median(times.slice(1)));
    }
  } finally { await browser.close(); }
  report(o, `steady ${path.basename(model)} (median ms per frame over ${o.frames}; medians of ${o.runs} runs)`, eclat, three);
}

// One `eclat snapshot` run over the batch against goldens it wrote first, against one Chromium
// rendering the same cases (load, draw, PNG each). Per snapshot: whole wall time / cases.
async function batch(o, server, work) {
  const cases = [];
  for (let r = 0; r < o.repeat; ++r) for (const m of o.models) cases.push(m);
  const goldens = path.join(work, 'goldens'), out = path.join(work, 'snap-out');
  mkdirSync(goldens, { recursive: true });
  // A suite file names each repetition apart (`eclat snapshot` refuses two cases with one name:
  // their goldens would be the same file), as bench/snapshot_batch.sh does.
  const suite = path.join(work, 'batch.snapshots.json');
  const named = cases.map((m, k) => ({ name: `${path.basename(m, path.extname(m))}-${k}`, subject: path.resolve(m) }));
  writeFileSync(suite, JSON.stringify({ options: { size: o.size }, cases: named }, null, 1));
  const args = ['snapshot', suite, '--goldens', goldens, '--out', out];
  const first = await run(o.eclat, [...args, '--update']);
  if (first.code !== 0) throw new Error(`eclat snapshot --update failed (${first.code}): ${first.stderr}${first.stdout}`);
  const eclat = [], three = [], threeInPage = [];
  const urls = cases.map((m) => modelUrl(server, o.models, o.models.indexOf(m)));
  for (let i = 0; i < o.runs; ++i) {
    const e = await run(o.eclat, args);
    if (e.code !== 0) throw new Error(`eclat snapshot failed (${e.code}): ${e.stdout}`);
    eclat.push(e.wall_ms / cases.length);
    const t0 = performance.now();
    const browser = await launchBrowser(o.chromium);
    let inPage = 0;
    try {
      const page = await openPage(browser, server, o);
      for (let k = 0; k < urls.length; ++k) {
        const r = await page.evaluate(([u, w, h]) => window.peer.snapshot(u, w, h, true), [urls[k], o.width, o.height]);
        writeDataUrl(r.png, path.join(work, `three-${k}.png`));
        inPage += r.total_ms;
      }
    } finally { await browser.close(); }
    three.push((performance.now() - t0) / cases.length);
    threeInPage.push(inPage / cases.length);
  }
  report(o, `batch of ${cases.length} (${o.models.map((m) => path.basename(m)).join(', ')} ×${o.repeat}), ms per snapshot, whole runs`, eclat, three);
  if (!o.json) console.log(`  three.js in-page only (no browser start): ${fmt(median(threeInPage))} ms (${range(threeInPage)})`);
}

async function shot(o, server) {
  const browser = await launchBrowser(o.chromium);
  try {
    const page = await openPage(browser, server, o);
    const info = await page.evaluate(() => window.peer.info());
    const r = await page.evaluate(([u, w, h]) => window.peer.snapshot(u, w, h, true), [modelUrl(server, o.models, 0), o.width, o.height]);
    writeDataUrl(r.png, o.out);
    console.log(`three.js r${info.three} on ${info.renderer}: ${o.out} (load ${fmt(r.load_ms)} ms, draw ${fmt(r.draw_ms)} ms)`);
  } finally { await browser.close(); }
}

async function main() {
  const o = parseArgs(process.argv.slice(2));
  if (!existsSync(o.chromium)) usage(`no Chromium at ${o.chromium} (apt-get install chromium, or --chromium PATH)`);
  if (o.mode !== 'shot' && !existsSync(o.eclat)) usage(`no eclat at ${o.eclat} (build first, or --eclat PATH)`);
  const server = await startServer(o.models);
  const work = mkdtempSync(path.join(tmpdir(), 'eclat-peer-'));
  try {
    if (o.mode === 'shot') return await shot(o, server);
    const browser = await launchBrowser(o.chromium);
    const page = await openPage(browser, server, o);
    const info = await page.evaluate(() => window.peer.info());
    await browser.close();
    if (!o.json) console.log(`three.js r${info.three}, WebGL on: ${info.renderer}; ${o.size}; ${o.runs} alternating runs`);
    if (!/llvmpipe/i.test(info.renderer)) process.stderr.write(`peer.mjs: warning: Chromium's WebGL is not on llvmpipe (${info.renderer})\n`);
    if (o.mode === 'cold' || o.mode === 'all') await cold(o, server, work);
    if (o.mode === 'steady' || o.mode === 'all') await steady(o, server, work);
    if (o.mode === 'batch' || o.mode === 'all') await batch(o, server, work);
  } finally {
    server.close();
    rmSync(work, { recursive: true, force: true });
  }
}

main().catch((e) => { process.stderr.write(`peer.mjs: ${e.stack ?? e}\n`); process.exit(1); });
