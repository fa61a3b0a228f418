#pragma once
// What every conversion step of the glTF loader reads and writes (internal to engine/assets):
// the checked file, tinygltf's model of it, and the asset being built.
#include <string>

#include "assets/gltf_asset.hpp"
#include "assets/gltf_source.hpp"
#include "assets/gltf_tinygltf.hpp"

namespace eclat::gltf_detail {

struct GltfContext {
    const GltfSource& source;
    const tinygltf::Model& model;
    GltfAsset& asset;

    // Throws Error naming the file, line:col and `pointer`.
    [[noreturn]] void fail(const std::string& pointer, const std::string& message) const { source.fail(pointer, message); }
    // Records what was skipped or assumed: "/pointer: message" in GltfAsset::warnings.
    void warn(const std::string& pointer, const std::string& message) const {
        asset.warnings.push_back(pointer + ": " + message);
    }
};

}  // namespace eclat::gltf_detail
