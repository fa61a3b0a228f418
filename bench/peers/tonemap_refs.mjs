#!/usr/bin/env node
// Writes tests/data/tonemap-refs/threejs-{agx,neutral}.json: three.js r187's AgXToneMapping and
// NeutralToneMapping (toneMappingExposure 1, sRGB output, 8 bits) of a fixed list of linear
// colours, rendered in Debian's headless Chromium (same set-up as peer.mjs: see README.md).
// render.ToneMapping.AgreesWithThreeJs reads them, so the test needs no Chromium.
//
//   node bench/peers/tonemap_refs.mjs [--chromium PATH] [--out DIR]
import { existsSync, mkdirSync, writeFileSync, renameSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { launchBrowser, startServer } from './browser.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const repo = path.resolve(here, '../..');

// Round to the nearest float16: Éclat's HDR target is rgba16f, so inputs that are exact halves
// reach both tone mappers unchanged.
function toHalf(v) {
  if (v === 0) return 0;
  const e = Math.floor(Math.log2(v));
  const step = 2 ** (e - 10);
  return Math.round(v / step) * step;
}

// Greys from 2^-10 to 2^6 in half stops (the whole of AgX's log range and Neutral's shoulder),
// then eight hues at seven intensities: primaries, secondaries and skin/sky-like mixtures.
function inputColors() {
  const colors = [[0, 0, 0]];
  for (let k = -20; k <= 12; ++k) { const g = toHalf(2 ** (k / 2)); colors.push([g, g, g]); }
  const hues = [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [0, 1, 1], [1, 0, 1], [0.9, 0.5, 0.2], [0.1, 0.8, 0.95]];
  for (const s of [0.05, 0.18, 0.5, 1, 2, 4, 16])
    for (const h of hues) colors.push(h.map((c) => toHalf(c * s)));
  return colors;
}

function parseArgs(argv) {
  const o = { chromium: '/usr/bin/chromium', out: path.join(repo, 'tests/data/tonemap-refs') };
  for (let i = 0; i < argv.length; ++i) {
    if (argv[i] === '--chromium' && i + 1 < argv.length) o.chromium = argv[++i];
    else if (argv[i] === '--out' && i + 1 < argv.length) o.out = path.resolve(argv[++i]);
    else { process.stderr.write(`tonemap_refs.mjs: unknown argument '${argv[i]}'\nusage: node bench/peers/tonemap_refs.mjs [--chromium PATH] [--out DIR]\n`); process.exit(2); }
  }
  return o;
}

async function main() {
  const o = parseArgs(process.argv.slice(2));
  if (!existsSync(o.chromium)) { process.stderr.write(`tonemap_refs.mjs: no Chromium at ${o.chromium}\n`); process.exit(2); }
  const server = await startServer();
  const browser = await launchBrowser(o.chromium);
  try {
    const page = await browser.newPage();
    page.on('pageerror', (e) => process.stderr.write(`three.js page: ${e}\n`));
    await page.goto(`http://127.0.0.1:${server.address().port}/threejs/tonemap.html`);
    await page.waitForFunction(() => window.tonemapReady === true);
    const info = await page.evaluate(() => window.tonemapRefs.info());
    const colors = inputColors();
    mkdirSync(o.out, { recursive: true });
    for (const mapper of ['agx', 'neutral']) {
      const srgb8 = await page.evaluate(([m, c]) => window.tonemapRefs.render(m, c), [mapper, colors]);
      const doc = { generator: 'bench/peers/tonemap_refs.mjs', three: `r${info.three}`, webgl: info.renderer,
        tone_mapping: mapper === 'agx' ? 'AgXToneMapping' : 'NeutralToneMapping', tone_mapping_exposure: 1,
        output: 'SRGBColorSpace, 8 bits per channel',
        patches: colors.map((c, i) => ({ linear: c, srgb8: srgb8[i] })) };
      const file = path.join(o.out, `threejs-${mapper}.json`);
      // One patch a line, so a diff of a regenerated file reads patch by patch.
      const text = JSON.stringify({ ...doc, patches: [] }, null, 1).replace('"patches": []',
        `"patches": [\n${doc.patches.map((p) => `  ${JSON.stringify(p)}`).join(',\n')}\n ]`);
      writeFileSync(`${file}.tmp`, text + '\n');
      renameSync(`${file}.tmp`, file);
      console.log(`${file}: ${colors.length} patches (three.js r${info.three} on ${info.renderer})`);
    }
  } finally {
    await browser.close();
    server.close();
  }
}

main().catch((e) => { process.stderr.write(`tonemap_refs.mjs: ${e.stack ?? e}\n`); process.exit(1); });
