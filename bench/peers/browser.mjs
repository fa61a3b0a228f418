// What every peer script (peer.mjs, anim.mjs, tonemap_refs.mjs) needs to run three.js: a static
// server for the pages, three's modules, the models and a scratch folder, and Debian's headless
// Chromium with WebGL on the same Mesa llvmpipe as Éclat.
import { createServer } from 'node:http';
import { existsSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));

const mime = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.json': 'application/json',
  '.wasm': 'application/wasm', '.gltf': 'model/gltf+json', '.glb': 'model/gltf-binary', '.bin': 'application/octet-stream',
  '.png': 'image/png', '.jpg': 'image/jpeg', '.jpeg': 'image/jpeg', '.ktx2': 'image/ktx2', '.webp': 'image/webp' };

// /models/<k>/... serves model k's folder, so a .gltf's relative URIs resolve as on disk;
// /work/... the `work` folder (where Éclat's images are written); /node_modules/ and /threejs/
// this folder's.
export function startServer(models = [], work = null) {
  const dirs = models.map((m) => path.dirname(m));
  const server = createServer((req, res) => {
    const url = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    let file = null;
    const m = url.match(/^\/models\/(\d+)\/(.*)$/);
    if (m && dirs[+m[1]]) file = path.join(dirs[+m[1]], m[2]);
    else if (work && url.startsWith('/work/')) file = path.join(work, url.slice('/work/'.length));
    else if (url.startsWith('/node_modules/') || url.startsWith('/threejs/')) file = path.join(here, url);
    if (!file || !existsSync(file) || !statSync(file).isFile()) { res.writeHead(404); res.end(); return; }
    res.writeHead(200, { 'Content-Type': mime[path.extname(file).toLowerCase()] ?? 'application/octet-stream',
                         'Cache-Control': 'no-store' });
    res.end(readFileSync(file));
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

export const serverUrl = (server, rest) => `http://127.0.0.1:${server.address().port}${rest}`;

export async function launchBrowser(chromiumPath) {
  const { chromium } = await import('playwright-core');
  // ANGLE over Mesa's EGL (GLES 3.2 on llvmpipe, like Éclat; each page reports its renderer).
  // Without --use-angle=gl-egl and the headless Ozone platform, Chromium 156 falls back to
  // SwiftShader, another rasteriser. No vsync or frame-rate cap: frames are timed.
  return chromium.launch({ executablePath: chromiumPath, headless: true,
    args: ['--use-gl=angle', '--use-angle=gl-egl', '--ignore-gpu-blocklist', '--ozone-platform=headless',
           '--disable-gpu-vsync', '--disable-frame-rate-limit', '--no-sandbox'],
    env: { ...process.env, GALLIUM_DRIVER: 'llvmpipe', LIBGL_ALWAYS_SOFTWARE: '1' } });
}

export function writeDataUrl(dataUrl, file) {
  writeFileSync(file, Buffer.from(dataUrl.slice(dataUrl.indexOf(',') + 1), 'base64'));
}
