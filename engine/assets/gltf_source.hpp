#pragma once
// A glTF file as read before tinygltf sees it (internal to engine/assets): its bytes, the .glb
// chunk layout and the JSON, parsed once by us so every error can name line:col and the JSON
// pointer. tinygltf parses the same text again: its API takes only text (docs/gltf.md).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "core/json.hpp"
#include "core/path_policy.hpp"

namespace eclat::gltf_detail {

struct GlbLayout {
    std::size_t json_length = 0;
    bool has_bin = false;
    std::size_t bin_length = 0;  // as the BIN chunk header says (tinygltf checks it against the file)
};

struct GltfSource {
    std::filesystem::path file;
    std::string bytes;              // the whole file
    std::optional<GlbLayout> glb;   // set for .glb
    JsonDocument json;              // the .gltf, or the .glb's JSON chunk
    PathPolicy paths;               // where the files it names may be (gltf_paths.hpp)
    bool decode_images = true;      // GltfLoadOptions::decode_images

    // Throws Error naming the file, line:col and `pointer`.
    [[noreturn]] void fail(const std::string& pointer, const std::string& message) const { json.fail(pointer, message); }
};

// Reads and parses `file` (.gltf or .glb). Throws Error for a file that is not glTF, a bad .glb
// header or chunk table, a JSON syntax error, or JSON nested deeper than the limit json_depth
// (tinygltf converts extras and extensions recursively: a megabyte of '[' overflows the stack).
GltfSource read_gltf_source(const std::filesystem::path& file);

// The member `key` of `object` if it is an array, else nullptr.
const Json* member_array(const Json& object, const char* key);

// A non-negative integer member, or nullopt (tinygltf then complains about it itself).
std::optional<std::uint64_t> member_unsigned(const Json& object, const char* key);

// A uri's %XX escapes decoded: the file name it names next to the glTF.
std::string url_decode(const std::string& s);

}  // namespace eclat::gltf_detail
