// tinygltf compiled once, here, the way Éclat needs it (see gltf_tinygltf.hpp): Draco decoding
// on (KHR_draco_mesh_compression), its stb image decoder off (OpenImageIO decodes images, in
// parallel), external images not read by tinygltf (we read them), nlohmann/json shared with
// the rest of the engine.
#define TINYGLTF_IMPLEMENTATION
#include "assets/gltf_tinygltf.hpp"

namespace eclat::gltf_detail {
std::string decode_base64(const std::string& text) { return tinygltf::base64_decode(text); }
}  // namespace eclat::gltf_detail
