#pragma once
// glTF skins and animations → GltfSkin, AnimationClip (internal to engine/assets). Everything
// is checked with its JSON pointer: sampler times (SCALAR float, >= 0, strictly increasing),
// output counts for the interpolation, value types per path, unresolved node, sampler and
// accessor references, a target animated twice in one clip.
#include "assets/gltf_context.hpp"

namespace eclat::gltf_detail {

// Skins: joints (existing nodes), inverseBindMatrices (MAT4 float, one per joint). Needs the
// nodes converted; checks each skinned node's joint indices against its skin.
void convert_skins(GltfContext& ctx);

// Animations, in file order; "weights" channels need the node's mesh to have morph targets.
// Needs the meshes and nodes converted.
void convert_animations(GltfContext& ctx);

}  // namespace eclat::gltf_detail
