#pragma once
// tinygltf's parse of a file the guard has checked (internal to engine/assets), and the model
// checks that come before conversion.
#include "assets/gltf_context.hpp"

namespace eclat::gltf_detail {

// Parses `source` with tinygltf into `model`: buffers read (a .bin into allocate_bytes()
// memory), Draco decoded, images kept encoded (ImageDecoder decodes them), external images not
// read. tinygltf's warnings go to `asset.warnings`. A refusal throws Error, with the JSON
// pointer where explain_refusal() finds the cause.
void parse_model(const GltfSource& source, tinygltf::Model& model, GltfAsset& asset);

// Copies extensionsUsed into the asset; a required extension we do not support throws Error,
// a used one is a warning.
void check_extensions(GltfContext& ctx);

}  // namespace eclat::gltf_detail
