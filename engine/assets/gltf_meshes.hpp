#pragma once
// glTF meshes → MeshData (internal to engine/assets): one MeshData per drawable primitive.
#include "assets/gltf_context.hpp"

namespace eclat::gltf_detail {

// Every mesh of the model into ctx.asset.meshes, its primitives into ctx.asset.mesh_data:
// triangles, strips and fans (as lists keeping the winding), attributes read through checked
// accessors, indices checked against the vertex count, flat normals and tangents generated where
// missing. Points and lines are skipped with a warning. Needs ctx.asset.materials converted.
void convert_meshes(GltfContext& ctx);

}  // namespace eclat::gltf_detail
