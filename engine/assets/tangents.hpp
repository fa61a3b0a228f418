#pragma once
// Normals and tangents for meshes that lack them, as glTF 2.0 asks: flat normals when NORMAL is
// missing, MikkTSpace tangents when a normal map is used without TANGENT.
//
// Convention. MikkTSpace's bitangent points along +dP/dv; glTF's v grows downward and its
// bitangent cross(N, T.xyz) * w must point to the image's up (-dP/dv). So we run MikkTSpace on
// the glTF UVs as they are and store w = -(MikkTSpace's sign), which is what glTF-Transform's
// tangents() does. Running MikkTSpace on v' = 1 - v instead (Blender's exporter) gives the same
// T and w wherever a triangle has UV area; the two differ only in MikkTSpace's fallback for
// regions with no UV area at all, where we give w = +1. tests/data/tangents/make_reference.mjs
// measures both against the `mikktspace` npm package; the Blender-exported
// NormalTangentMirrorTest's own TANGENTs agree on 100 % of corners.
#include "assets/mesh.hpp"

namespace eclat {

// One normal per triangle, cross(p1 - p0, p2 - p0) normalised, so it faces the CCW side; a
// zero-area triangle gets (0, 0, 1). A vertex whose triangles disagree is split: it keeps the
// first triangle's normal and copies (all streams) are appended for the others, so shared
// vertices of coplanar triangles stay shared. Tangents are cleared: glTF says provided
// tangents must be ignored when normals are generated. Unreferenced vertices get (0, 0, 1).
// Throws eclat::Error if validate(mesh) does.
void generate_flat_normals(MeshData& mesh);

// MikkTSpace tangents from uv0 (uv_set 0) or uv1 (uv_set 1), in the convention above. As in
// MikkTSpace: vertices are identified by equal position, normal and UV; per-triangle dP/du and
// dP/dv are projected onto each corner's normal plane and summed with the corner angle as
// weight, separately for each group of triangles that share the vertex through edges and have
// the same UV orientation; zero-UV-area triangles join a neighbouring group. Where a vertex's
// corners get different tangents (mirrored UV seams, for one) it is split, copies appended
// with all streams. Results are unit, orthogonal to the normal and w = +-1; where MikkTSpace
// has no tangent (no UV area, zero sums) T is the unit vector orthogonal to N closest to +X
// (MikkTSpace's own default), w = +1. Leaves out MikkTSpace's angular sub-grouping, which its
// default 180-degree threshold only triggers for exactly opposite tangents, and quads.
// Throws eclat::Error naming what is missing (normals, the UV set) or wrong (uv_set, streams).
void generate_tangents(MeshData& mesh, int uv_set = 0);

}  // namespace eclat
