// The three.js side of bench/peers: the scene Éclat builds for a glTF file, rebuilt with
// MeshPhongMaterial, so both engines draw the same geometry, textures, camera and lights.
// peer.mjs drives it through window.peer; see bench/peers/README.md for what is matched.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { DRACOLoader } from 'three/addons/loaders/DRACOLoader.js';

let renderer = null;
let current = null;  // {scene, camera}

function ensureRenderer(width, height) {
  if (renderer && renderer.domElement.width === width && renderer.domElement.height === height) return renderer;
  if (renderer) renderer.dispose();
  // No MSAA and no tone mapping: Éclat's forward pass graph has neither. preserveDrawingBuffer
  // so a PNG can be taken after the frame, as a snapshot does.
  renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true, powerPreference: 'high-performance' });
  renderer.setPixelRatio(1);
  renderer.setSize(width, height, false);
  renderer.outputColorSpace = THREE.SRGBColorSpace;
  renderer.toneMapping = THREE.NoToneMapping;
  renderer.shadowMap.enabled = false;
  document.body.appendChild(renderer.domElement);
  return renderer;
}

// Éclat's glTF → Phong mapping (engine/assets/gltf_materials.cpp, phong_from_metallic_roughness).
function phongFromMetallicRoughness(metallic, roughness) {
  metallic = Math.min(Math.max(metallic, 0), 1);
  roughness = Math.min(Math.max(roughness, 0), 1);
  const alpha = Math.max(roughness * roughness, 1e-3);
  return {
    shininess: Math.min(Math.max(2 / (alpha * alpha) - 2, 2), 1024),
    ks: (0.04 + 0.96 * metallic) * (1 - 0.7 * roughness),
    kd: 1 - metallic,
  };
}

// Phong has one k_s and shininess per material, so Éclat takes the metallicRoughness texture's
// mean (green = roughness, blue = metallic) times the factors; a 64×64 reduction of the image
// gives the same mean to well under 1 % at a fraction of the cost.
const meanCanvas = document.createElement('canvas');
meanCanvas.width = meanCanvas.height = 64;
function textureMean(texture) {
  const ctx = meanCanvas.getContext('2d', { willReadFrequently: true });
  ctx.drawImage(texture.image, 0, 0, 64, 64);
  const px = ctx.getImageData(0, 0, 64, 64).data;
  let g = 0, b = 0;
  for (let i = 0; i < px.length; i += 4) { g += px[i + 1]; b += px[i + 2]; }
  const n = 255 * (px.length / 4);
  return { roughness: g / n, metallic: b / n };
}

function toPhong(std) {
  let metallic = std.metalness ?? 0, roughness = std.roughness ?? 1;
  const mr = std.metalnessMap ?? std.roughnessMap;
  if (mr && mr.image) { const mean = textureMean(mr); metallic *= mean.metallic; roughness *= mean.roughness; }
  const p = phongFromMetallicRoughness(metallic, roughness);
  const m = new THREE.MeshPhongMaterial({
    color: std.color.clone().multiplyScalar(p.kd),
    map: std.map, aoMap: std.aoMap, aoMapIntensity: std.aoMapIntensity,
    normalMap: std.normalMap, normalScale: std.normalScale,
    emissive: std.emissive, emissiveMap: std.emissiveMap, emissiveIntensity: std.emissiveIntensity,
    specular: new THREE.Color(p.ks, p.ks, p.ks), shininess: p.shininess,
    transparent: std.transparent, alphaTest: std.alphaTest, side: std.side, opacity: std.opacity,
    vertexColors: std.vertexColors,
  });
  return m;
}

// Éclat's automatic camera (engine/scene/gltf_instance.cpp, frame_bounds): fov 45° vertical,
// looking from +Z and a little above at the centre of the world box, the bounding sphere fitted.
function frameBounds(scene, aspect) {
  const box = new THREE.Box3().setFromObject(scene);
  const centre = box.getCenter(new THREE.Vector3());
  const radius = Math.max(0.5 * box.getSize(new THREE.Vector3()).length(), 1e-4);
  const halfFov = THREE.MathUtils.degToRad(45) * 0.5;
  const distance = radius / Math.sin(halfFov) * 1.05;
  const dir = new THREE.Vector3(0, 0.25, 1).normalize();
  const near = Math.max(distance - radius * 1.5, distance * 1e-3);
  const camera = new THREE.PerspectiveCamera(45, aspect, near, distance + radius * 1.5);
  camera.position.copy(centre).addScaledVector(dir, distance);
  camera.lookAt(centre);
  camera.updateMatrixWorld();
  return camera;
}

// Éclat's default key light for a file without lights (engine/scene/gltf_scene.cpp) and its
// white ambient of intensity 1. three.js divides diffuse by π (BRDF_Lambert), Éclat's Phong does
// not, so the intensities carry the π.
function addDefaultLights(scene, camera) {
  const forward = new THREE.Vector3(); camera.getWorldDirection(forward);
  const right = new THREE.Vector3().crossVectors(forward, camera.up).normalize();
  const up = new THREE.Vector3().crossVectors(right, forward);
  const travel = forward.clone().addScaledVector(up, -0.6).addScaledVector(right, 0.5).normalize();
  const key = new THREE.DirectionalLight(0xffffff, Math.PI);
  key.position.copy(travel).multiplyScalar(-1);
  key.target.position.set(0, 0, 0);
  scene.add(key, key.target);
  scene.add(new THREE.AmbientLight(0xffffff, Math.PI * 0.25));
}

async function build(url, width, height) {
  const loader = new GLTFLoader();
  const draco = new DRACOLoader();
  draco.setDecoderPath('/node_modules/three/examples/jsm/libs/draco/gltf/');
  loader.setDRACOLoader(draco);
  const gltf = await loader.loadAsync(url);
  const scene = gltf.scene;
  scene.traverse((o) => {
    if (o.isMesh) o.material = Array.isArray(o.material) ? o.material.map(toPhong) : toPhong(o.material);
  });
  scene.updateMatrixWorld(true);
  let camera = gltf.cameras.length ? gltf.cameras[0] : null;
  if (camera && camera.isPerspectiveCamera) { camera.aspect = width / height; camera.updateProjectionMatrix(); }
  if (!camera) camera = frameBounds(scene, width / height);
  let lights = 0;
  scene.traverse((o) => { if (o.isLight) ++lights; });
  if (lights === 0) addDefaultLights(scene, camera);
  return { scene, camera };
}

// Waits until the GPU has finished the frame: a one-pixel read cannot return before it.
const pixel = new Uint8Array(4);
function finish() {
  const gl = renderer.getContext();
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
}

function disposeCurrent() {
  if (!current) return;
  current.scene.traverse((o) => {
    if (o.geometry) o.geometry.dispose();
    if (o.material) for (const m of [].concat(o.material))
      for (const v of Object.values(m)) if (v && v.isTexture) v.dispose();
  });
  current = null;
}

function pngDataUrl() {
  return renderer.domElement.toDataURL('image/png');
}

window.peer = {
  info() {
    ensureRenderer(16, 16);
    const gl = renderer.getContext();
    const ext = gl.getExtension('WEBGL_debug_renderer_info');
    return { three: THREE.REVISION, renderer: ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER) };
  },
  // One snapshot: load, build, draw, wait, encode. Returns the PNG as a data URL and ms per phase.
  async snapshot(url, width, height, wantPng) {
    const t0 = performance.now();
    ensureRenderer(width, height);
    disposeCurrent();
    current = await build(url, width, height);
    const t1 = performance.now();
    renderer.render(current.scene, current.camera);
    finish();
    const t2 = performance.now();
    const png = wantPng ? pngDataUrl() : null;
    const t3 = performance.now();
    return { png, load_ms: t1 - t0, draw_ms: t2 - t1, encode_ms: t3 - t2, total_ms: t3 - t0 };
  },
  // n frames of the current scene, each finished; ms per frame.
  steady(n) {
    const times = [];
    for (let i = 0; i < n; ++i) {
      const t = performance.now();
      renderer.render(current.scene, current.camera);
      finish();
      times.push(performance.now() - t);
    }
    return times;
  },
};
window.peerReady = true;
