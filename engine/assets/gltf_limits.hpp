#pragma once
// The glTF counts bounded by core/limits.hpp (internal to engine/assets), read from the JSON
// before tinygltf or our conversion allocates anything for them.
#include "assets/gltf_source.hpp"

namespace eclat::gltf_detail {

// Accessor counts (accessor_elements), each primitive's POSITION count (vertices), index count
// (indices) and morph targets (morph_targets), each skin's joints (joints) and each node's
// EXT_mesh_gpu_instancing count (instances). Throws Error at the pointer of the first count
// above its limit, naming the limit, its value and how to raise it.
void check_count_limits(const GltfSource& source);

}  // namespace eclat::gltf_detail
