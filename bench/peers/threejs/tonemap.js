// The three.js side of bench/peers/tonemap_refs.mjs: one unlit patch per linear colour, drawn
// with MeshBasicMaterial (its output is the colour as given, unclamped) straight to the canvas,
// where three.js applies renderer.toneMapping and the sRGB encoding in the material's shader.
// Returns each patch's 8-bit RGB, after checking every pixel of the patch agrees.
import * as THREE from 'three';

const PATCH = 8;  // pixels per patch side; the patch is read whole, so a rasterisation edge shows

window.tonemapRefs = {
  info() {
    const gl = document.createElement('canvas').getContext('webgl2');
    const ext = gl.getExtension('WEBGL_debug_renderer_info');
    return { three: THREE.REVISION, renderer: ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER) };
  },
  render(mapperName, colors) {
    const columns = 16, rows = Math.ceil(colors.length / columns);
    const width = columns * PATCH, height = rows * PATCH;
    const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
    renderer.setPixelRatio(1);
    renderer.setSize(width, height, false);
    renderer.outputColorSpace = THREE.SRGBColorSpace;
    renderer.toneMapping = { agx: THREE.AgXToneMapping, neutral: THREE.NeutralToneMapping }[mapperName];
    renderer.toneMappingExposure = 1;
    const scene = new THREE.Scene();
    const camera = new THREE.OrthographicCamera(0, width, 0, -height, -1, 1);  // one unit = one pixel
    const geometry = new THREE.PlaneGeometry(PATCH, PATCH);
    colors.forEach((c, i) => {
      const material = new THREE.MeshBasicMaterial();
      material.color.setRGB(c[0], c[1], c[2], THREE.LinearSRGBColorSpace);  // linear, values above 1 kept
      const mesh = new THREE.Mesh(geometry, material);
      mesh.position.set((i % columns) * PATCH + PATCH / 2, -(Math.floor(i / columns) * PATCH + PATCH / 2), 0);
      scene.add(mesh);
    });
    renderer.render(scene, camera);
    const gl = renderer.getContext();
    const pixels = new Uint8Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    const out = colors.map((c, i) => {
      const x0 = (i % columns) * PATCH, yTop = Math.floor(i / columns) * PATCH;
      let first = null;
      for (let y = yTop; y < yTop + PATCH; ++y)
        for (let x = x0; x < x0 + PATCH; ++x) {
          const k = ((height - 1 - y) * width + x) * 4;  // readPixels rows run bottom-up
          const rgb = [pixels[k], pixels[k + 1], pixels[k + 2]];
          if (!first) first = rgb;
          else if (rgb.some((v, j) => v !== first[j])) throw new Error(`patch ${i} is not uniform at ${x},${y}`);
        }
      return first;
    });
    renderer.dispose();
    return out;
  },
};
window.tonemapReady = true;
