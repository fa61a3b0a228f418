#pragma once
// Procedural meshes for tests, studies and placeholders. All follow the MeshData conventions
// (glTF 2.0 UVs and tangents, CCW front faces) and throw eclat::Error for bad parameters.
#include "assets/mesh.hpp"

namespace eclat {

// Centred at the origin, poles on ±Y. `segments` columns around the equator, `rings` bands
// from pole to pole. u runs around the longitude (increasing to the right as seen from
// outside), v from 0 at the north pole (+Y) to 1 at the south pole. The seam column is
// duplicated (u = 0 and u = 1) and each pole has one vertex per column, at that column's
// mid-u, so no triangle is degenerate and every tangent is defined. tangent.w = +1.
// (segments+1)*(rings-1) + 2*segments vertices, 2*segments*(rings-1) triangles;
// 3 <= segments <= 4096, 2 <= rings <= 4096.
MeshData make_uv_sphere(int segments, int rings, float radius = 1.0f);

// In the XY plane, centred, facing +Z: u = 0 at the left (-X), v = 0 at the top (+Y).
// tangent = (+1,0,0,+1). (subdivisions+1)^2 vertices, 1 <= subdivisions <= 4096.
MeshData make_plane(float width, float height, int subdivisions = 1);

// Centred cube, 24 vertices (4 per face, flat normals), each face's UV square seen upright
// from outside; tangent.w = +1.
MeshData make_cube(float size = 1.0f);

// Like make_plane, but split at x = 0 into two halves that each carry the whole UV square:
// the right half has u = 0 at the centre to 1 at the right edge (tangent +X, w = +1); the left
// half is its mirror image, u = 0 at the centre to 1 at the left edge (tangent -X, w = -1).
// The centre column is duplicated because its tangents differ. `subdivisions` (even, >= 2)
// counts quads across the whole width and down the height.
MeshData make_mirrored_uv_plane(float width, float height, int subdivisions = 2);

}  // namespace eclat
