// Writes the MikkTSpace reference tangents that tests/unit/tangents_test.cpp checks
// eclat::generate_tangents against. See README.md in this folder for how to run it.
//
// For each listed glTF primitive it takes only POSITION, NORMAL, TEXCOORD_0 and the indices
// (the asset's own TANGENT, where present, is compared and reported but never used as input),
// unwelds the triangles because the `mikktspace` package wants one vertex per corner, runs
// MikkTSpace and stores the result in the glTF convention (see CONVENTION below).
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

// The npm packages live outside the repository (in the working directory, or MIKK_MODULES).
const require = createRequire(path.join(process.env.MIKK_MODULES ?? process.cwd(), 'package.json'));
const { generateTangents } = require('mikktspace');
const { NodeIO } = require('@gltf-transform/core');

const here = path.dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const includeNonCommercial = args.includes('--include-nc');
const [samples = '/work/shared/gltf-samples', outDir = here] = args.filter((a) => !a.startsWith('--'));

// `mesh`: the glTF mesh's name (its first primitive is used). `nc`: licensed for
// non-commercial use only, so left out of the committed data unless --include-nc.
const MESHES = [
    { name: 'DamagedHelmet', file: 'DamagedHelmet/glTF-Binary/DamagedHelmet.glb', nc: true,
      licence: 'CC BY-NC (theblueturtle_, per the 2018 DamagedHelmet/README.md)' },
    { name: 'NormalTangentMirrorTest', file: 'NormalTangentMirrorTest/glTF-Binary/NormalTangentMirrorTest.glb',
      licence: 'CC-BY-4.0, Khronos (NormalTangentMirrorTest/LICENSE.md)' },
    { name: 'NormalTangentTest', file: 'NormalTangentTest/glTF-Binary/NormalTangentTest.glb',
      licence: 'CC-BY-4.0, Copyright 2017 Analytical Graphics, Inc., model by Ed Mackey (README.md)' },
    { name: 'Avocado', file: 'Avocado/glTF/Avocado.gltf',
      licence: 'Donated by Microsoft for glTF testing (README.md); CC0-1.0 in glTF-Sample-Assets' },
    { name: 'WaterBottle', file: 'WaterBottle/glTF/WaterBottle.gltf',
      licence: 'Donated by Microsoft for glTF testing, created by Patrick Ryan (README.md)' },
    { name: 'FlightHelmetGlassPlastic', file: 'FlightHelmet/glTF/FlightHelmet.gltf', mesh: 'GlassPlastic_low',
      licence: 'CC0-1.0 (FlightHelmet/LICENSE.md)' },
    { name: 'FlightHelmetLeatherParts', file: 'FlightHelmet/glTF/FlightHelmet.gltf', mesh: 'LeatherParts_low',
      licence: 'CC0-1.0 (FlightHelmet/LICENSE.md)' },
];

// CONVENTION: MikkTSpace makes its bitangent point along +dP/dv. glTF's v grows downward and
// its bitangent, cross(N, T) * w, must point to the image's up (-dP/dv), so the stored w is
// MikkTSpace's sign negated (as glTF-Transform's tangents() does). Running MikkTSpace on
// v' = 1 - v instead is equivalent; main() checks that and reports the agreement.
function mikk(pos, nor, uv, flipV) {
    const uvIn = Float32Array.from(uv, (x, i) => (flipV && i % 2 === 1 ? 1 - x : x));
    const t = generateTangents(pos, nor, uvIn);
    if (!flipV) for (let i = 3; i < t.length; i += 4) t[i] = -t[i];
    return t;
}

function floats(prim, semantic) {
    const a = prim.getAttribute(semantic);
    if (!a) return null;
    const arr = a.getArray();
    if (!(arr instanceof Float32Array)) throw new Error(`${semantic} is not float32`);
    return arr;
}

function angleDeg(a, ai, b, bi) {
    let d = 0, la = 0, lb = 0;
    for (let k = 0; k < 3; k++) { d += a[ai + k] * b[bi + k]; la += a[ai + k] ** 2; lb += b[bi + k] ** 2; }
    const c = d / Math.sqrt(la * lb || 1);
    return (Math.acos(Math.max(-1, Math.min(1, c))) * 180) / Math.PI;
}

// Fraction of corners whose tangents are within 1 degree and whose w agree.
function agreement(a, aCorner, b, bCorner, corners) {
    let angleOk = 0, wOk = 0;
    for (let c = 0; c < corners; c++) {
        const ai = 4 * aCorner(c), bi = 4 * bCorner(c);
        if (angleDeg(a, ai, b, bi) < 1) angleOk++;
        if (Math.sign(a[ai + 3]) === Math.sign(b[bi + 3])) wOk++;
    }
    return `angle<1deg ${((100 * angleOk) / corners).toFixed(2)}%, w ${((100 * wOk) / corners).toFixed(2)}%`;
}

async function main() {
    if (new Uint8Array(new Uint16Array([1]).buffer)[0] !== 1) throw new Error('needs a little-endian machine');
    const io = new NodeIO();
    const index = { generator: 'make_reference.mjs', mikktspace: require('mikktspace/package.json').version,
                    convention: 'glTF: w = -(MikkTSpace sign on the glTF UVs)', meshes: [] };
    for (const m of MESHES) {
        if (m.nc && !includeNonCommercial) {
            console.log(`${m.name}: skipped (non-commercial licence; --include-nc adds it)`);
            continue;
        }
        const doc = await io.read(path.join(samples, m.file));
        const meshes = doc.getRoot().listMeshes();
        const mesh = m.mesh ? meshes.find((x) => x.getName() === m.mesh) : meshes[0];
        if (!mesh) throw new Error(`${m.file} has no mesh ${m.mesh}`);
        const prim = mesh.listPrimitives()[0];
        const pos = floats(prim, 'POSITION'), nor = floats(prim, 'NORMAL'), uv = floats(prim, 'TEXCOORD_0');
        const own = floats(prim, 'TANGENT');
        const V = pos.length / 3;
        const indices = prim.getIndices()
            ? Uint32Array.from(prim.getIndices().getArray())
            : Uint32Array.from({ length: V }, (_, i) => i);
        const corners = indices.length;

        const gather = (src, n) => {
            const out = new Float32Array(corners * n);
            for (let c = 0; c < corners; c++) for (let k = 0; k < n; k++) out[c * n + k] = src[indices[c] * n + k];
            return out;
        };
        const cp = gather(pos, 3), cn = gather(nor, 3), cu = gather(uv, 2);
        const ref = mikk(cp, cn, cu, false);
        const flipped = mikk(cp, cn, cu, true);
        let report = `${m.name}: ${V} vertices, ${corners / 3} triangles; ` +
                     `v-flip vs w-negate: ${agreement(ref, (c) => c, flipped, (c) => c, corners)}`;
        if (own) report += `; vs asset TANGENT: ${agreement(ref, (c) => c, own, (c) => indices[c], corners)}`;

        // Per vertex: the first corner's tangent; corners that differ from it are exceptions.
        const perVertex = new Float32Array(V * 4);
        const first = new Int32Array(V).fill(-1);
        const exceptions = [];
        for (let c = 0; c < corners; c++) {
            const v = indices[c];
            if (first[v] < 0) { first[v] = c; perVertex.set(ref.subarray(4 * c, 4 * c + 4), 4 * v); continue; }
            for (let k = 0; k < 4; k++) {
                if (ref[4 * c + k] !== perVertex[4 * v + k]) { exceptions.push(c); break; }
            }
        }
        const exc = new DataView(new ArrayBuffer(exceptions.length * 20));
        exceptions.forEach((c, i) => {
            exc.setUint32(20 * i, c, true);
            for (let k = 0; k < 4; k++) exc.setFloat32(20 * i + 4 + 4 * k, ref[4 * c + k], true);
        });
        const parts = [pos, nor, uv, indices, perVertex, new Uint8Array(exc.buffer)];
        const file = `${m.name}.bin`;
        // Typed arrays are in the machine's byte order, checked to be little-endian in main().
        const bytes = parts.map((p) => Buffer.from(p.buffer, p.byteOffset, p.byteLength));
        fs.writeFileSync(path.join(outDir, file), Buffer.concat(bytes));
        index.meshes.push({ name: m.name, source: `gltf-samples/${m.file}, mesh ${m.mesh ?? '0'}, primitive 0`,
                            licence: m.licence, file, vertices: V, triangles: corners / 3,
                            exceptions: exceptions.length });
        console.log(`${report}; ${exceptions.length} split corners`);
    }
    index.layout = 'little-endian, in order: positions f32[3V], normals f32[3V], uv0 f32[2V], indices u32[3T], ' +
                   'tangents f32[4V] (first corner of each vertex), exceptions E x {u32 corner, f32[4] tangent}';
    fs.writeFileSync(path.join(outDir, 'meshes.json'), JSON.stringify(index, null, 2) + '\n');
}

await main();
