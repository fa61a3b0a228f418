// The three.js side of bench/peers/anim.mjs: a glTF posed by three's AnimationMixer at an exact
// time (mixer.setTime, no clock), drawn as a silhouette (MeshBasicMaterial white, double-sided,
// on black) from a camera given by the caller, and compared with Éclat's silhouette of the same
// pose (a PNG the caller serves). anim.mjs drives it through window.anim; see
// bench/peers/README.md ("Animation agreement").
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

let renderer = null;
let model = null;  // {scene, clips, mixer}

function ensureRenderer(width, height) {
  if (renderer && renderer.domElement.width === width && renderer.domElement.height === height) return renderer;
  if (renderer) renderer.dispose();
  // No MSAA: Éclat's mask pass has none, and a silhouette must be one sample per pixel on both.
  renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(width, height, false);
  renderer.setClearColor(0x000000, 1);
  document.body.appendChild(renderer.domElement);
  return renderer;
}

// A silhouette: every surface white whatever its side, nothing culled by a stale bounding
// sphere (three's sphere for a skinned mesh is the bind pose's unless recomputed).
const white = new THREE.MeshBasicMaterial({ color: 0xffffff, side: THREE.DoubleSide });

function boxOfPose(scene) {
  scene.updateMatrixWorld(true);
  const box = new THREE.Box3();
  scene.traverse((o) => {
    if (!o.isMesh) return;
    if (o.isSkinnedMesh) {
      o.skeleton.update();
      o.computeBoundingBox();  // the skinned vertices of the current pose, in the mesh's space
      box.union(o.boundingBox.clone().applyMatrix4(o.matrixWorld));
    } else {
      box.expandByObject(o);
    }
  });
  return box;
}

function pose(clip, time) {
  model.mixer.stopAllAction();
  model.mixer.uncacheRoot(model.scene);
  model.mixer = new THREE.AnimationMixer(model.scene);
  // LoopRepeat (the default) wraps time into [0, duration), as Éclat's looping player does.
  model.mixer.clipAction(model.clips[clip]).play();
  model.mixer.setTime(time);
  model.scene.updateMatrixWorld(true);
}

// Pixels with red > 127 of an RGBA byte array, bottom-up (GL) or top-down rows.
function mask(rgba, width, height, bottomUp) {
  const m = new Uint8Array(width * height);
  for (let y = 0; y < height; ++y) {
    const row = bottomUp ? height - 1 - y : y;
    for (let x = 0; x < width; ++x) m[y * width + x] = rgba[(row * width + x) * 4] > 127 ? 1 : 0;
  }
  return m;
}

async function decodePng(url) {
  const blob = await (await fetch(url)).blob();
  // No colour conversion and no premultiplication: the bytes as Éclat wrote them.
  const bitmap = await createImageBitmap(blob, { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
  const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
  const ctx = canvas.getContext('2d', { willReadFrequently: true });
  ctx.drawImage(bitmap, 0, 0);
  return { width: bitmap.width, height: bitmap.height, data: ctx.getImageData(0, 0, bitmap.width, bitmap.height).data };
}

// A picture of the disagreement: white both, red Éclat only, green three.js only.
function diffPng(a, b, width, height) {
  const canvas = new OffscreenCanvas(width, height);
  const ctx = canvas.getContext('2d');
  const img = ctx.createImageData(width, height);
  for (let i = 0; i < a.length; ++i) {
    const both = a[i] && b[i];
    img.data[i * 4] = both || a[i] ? 255 : 0;
    img.data[i * 4 + 1] = both || b[i] ? 255 : 0;
    img.data[i * 4 + 2] = both ? 255 : 0;
    img.data[i * 4 + 3] = 255;
  }
  ctx.putImageData(img, 0, 0);
  return canvas.convertToBlob({ type: 'image/png' });
}

async function blobToDataUrl(blob) {
  const bytes = new Uint8Array(await blob.arrayBuffer());
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return `data:image/png;base64,${btoa(s)}`;
}

window.anim = {
  info() {
    ensureRenderer(16, 16);
    const gl = renderer.getContext();
    const ext = gl.getExtension('WEBGL_debug_renderer_info');
    return { three: THREE.REVISION, renderer: ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER) };
  },
  // Loads the model; returns its clips and the box of the poses at `times` of clip `clip`
  // (the caller frames a camera on it, so both sides get the same fixed camera).
  async load(url, clip, times) {
    const gltf = await new GLTFLoader().loadAsync(url);
    model = { scene: gltf.scene, clips: gltf.animations, mixer: new THREE.AnimationMixer(gltf.scene) };
    model.scene.traverse((o) => {
      if (o.isMesh) { o.material = white; o.frustumCulled = false; }
    });
    const clips = model.clips.map((c) => ({ name: c.name, duration: c.duration }));
    if (!(clip >= 0 && clip < model.clips.length)) return { clips, box: null };
    const box = new THREE.Box3();
    for (const t of times) { pose(clip, t); box.union(boxOfPose(model.scene)); }
    return { clips, box: { min: box.min.toArray(), max: box.max.toArray() } };
  },
  // Poses clip `clip` at `time`, draws the silhouette from `cam`, compares it with the PNG at
  // `eclatUrl`. Returns the pixel counts, IoU, and (wantPngs) both masks' PNGs and a diff.
  async compare(clip, time, cam, width, height, eclatUrl, wantPngs) {
    ensureRenderer(width, height);
    pose(clip, time);
    const camera = new THREE.PerspectiveCamera(cam.fovY, width / height, cam.near, cam.far);
    camera.position.fromArray(cam.position);
    camera.up.fromArray(cam.up);
    camera.lookAt(new THREE.Vector3().fromArray(cam.target));
    camera.updateMatrixWorld(true);
    renderer.render(model.scene, camera);
    const gl = renderer.getContext();
    const pixels = new Uint8Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    const three = mask(pixels, width, height, true);
    const png = await decodePng(eclatUrl);
    if (png.width !== width || png.height !== height)
      throw new Error(`Éclat's image is ${png.width}x${png.height}, expected ${width}x${height}`);
    const eclat = mask(png.data, width, height, false);
    let both = 0, either = 0, onlyEclat = 0, onlyThree = 0;
    for (let i = 0; i < three.length; ++i) {
      if (eclat[i] && three[i]) ++both;
      if (eclat[i] || three[i]) ++either;
      if (eclat[i] && !three[i]) ++onlyEclat;
      if (three[i] && !eclat[i]) ++onlyThree;
    }
    const r = { both, either, onlyEclat, onlyThree, eclatPixels: both + onlyEclat, threePixels: both + onlyThree,
                iou: either ? both / either : 1 };
    if (wantPngs) {
      r.threePng = renderer.domElement.toDataURL('image/png');
      r.diffPng = await blobToDataUrl(await diffPng(eclat, three, width, height));
    }
    return r;
  },
};
window.animReady = true;
