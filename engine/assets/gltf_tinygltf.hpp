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

namespace tinygltf {
// Defined in tinygltf's implementation section (tinygltf_impl.cpp) but declared only there: the
// loader decodes a data: URI buffer with it to check Draco data before tinygltf does.
std::string base64_decode(std::string const& s);
}  // namespace tinygltf
