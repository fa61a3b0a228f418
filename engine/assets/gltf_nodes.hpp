#pragma once
// glTF cameras, lights and nodes → GltfCamera, GltfLight, GltfNode (internal to engine/assets).
#include "assets/gltf_context.hpp"

namespace eclat::gltf_detail {

// Cameras (perspective or orthographic) and KHR_lights_punctual lights, in file order.
void convert_cameras_and_lights(GltfContext& ctx);

// Nodes with their local transforms (TRS or matrix), mesh, camera, light and
// EXT_mesh_gpu_instancing matrices; the graph checked to be a forest (no second parent, no
// cycle); the roots of the chosen scene (or every parentless node without scenes). Needs the
// cameras and lights converted.
void convert_nodes(GltfContext& ctx);

}  // namespace eclat::gltf_detail
