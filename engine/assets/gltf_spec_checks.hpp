#pragma once
// Rules of the glTF 2.0 specification that tinygltf does not enforce (internal to
// engine/assets), checked on our parse of the JSON after tinygltf accepted the file. What would
// make the file unrenderable (a glTF 1.0 asset, a camera with no projection, a spot light whose
// cone is inside out) is refused with its JSON pointer; what is invalid but harmless here is a
// warning with its pointer saying what Éclat does instead. The rules are the ones Khronos'
// glTF-Validator reports as errors (tests/data/gltf-corpus, docs/gltf.md "Agreement with
// Khronos' glTF-Validator").
#include "assets/gltf_context.hpp"

namespace eclat::gltf_detail {

void check_spec_rules(GltfContext& ctx);

}  // namespace eclat::gltf_detail
