#pragma once
// tinygltf's declarations, configured as in tinygltf_impl.cpp (internal to engine/assets).
#include <nlohmann/json.hpp>

#define TINYGLTF_ENABLE_DRACO
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_INCLUDE_JSON
#define TINYGLTF_NO_EXTERNAL_IMAGE
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#pragma GCC diagnostic ignored "-Wshadow"
#endif
#include <tiny_gltf.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace eclat::gltf_detail {
// tinygltf's own base64 decoder, so a data: URI buffer decodes to the bytes tinygltf will see
// (the guard checks Draco data before tinygltf does). Its header declares the decoder only in
// the implementation section, so the call lives in tinygltf_impl.cpp.
std::string decode_base64(const std::string& text);
}  // namespace eclat::gltf_detail
