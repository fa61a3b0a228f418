#pragma once
// Checks on the JSON that tinygltf would trip over (internal to engine/assets): it indexes some
// arrays with values from the file unchecked, so those are checked here first; and when it
// refuses a file without saying where, the cause is looked up here to name the JSON pointer.
#include "assets/gltf_source.hpp"

namespace eclat::gltf_detail {

// Before tinygltf parses: every image's bufferView range, the extension fields read as indices,
// and KHR_draco_mesh_compression's indices and attribute ids (its data is decoded once to check
// them). Throws Error with the pointer of the first problem.
void check_before_tinygltf(const GltfSource& source);

// tinygltf refused the file: looks for the causes it reports without a place (buffers that
// cannot be read or have the wrong size, bad byteStride, index accessors without a usable
// bufferView) and throws Error naming the JSON pointer. Returns if the cause is none of these.
void explain_refusal(const GltfSource& source);

}  // namespace eclat::gltf_detail
