#pragma once
// The files a glTF names, confined to the load's roots (internal to engine/assets; rules in
// core/path_policy.hpp): buffer and image URIs and the height texture in material extras.
#include <filesystem>
#include <string>
#include <vector>

#include "assets/gltf_source.hpp"

namespace eclat::gltf_detail {

// Every buffer and image uri and every materials[].extras.height_texture in the JSON, checked
// before anything they name is opened. Throws Error naming the file, line:col, the JSON pointer
// and the resolved path of the first one refused.
void check_named_paths(const GltfSource& source);

// The file a buffer's or image's `uri` (not a data: URI) names, %XX-decoded; throws Error at
// `pointer` when the policy refuses it.
std::filesystem::path uri_path(const GltfSource& source, const std::string& uri, const std::string& pointer);

// A path written as-is (the height texture in extras), relative to the glTF's folder.
std::filesystem::path named_path(const GltfSource& source, const std::string& named, const std::string& pointer);

// tinygltf's file callbacks, refusing every path the policy does not allow (it builds base +
// uri itself, so its reads are guarded too, not only ours). `user_data` = &source.paths.
bool policy_file_exists(const std::string& path, void* user_data);
bool policy_read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user_data);
std::string identity_expand_path(const std::string& path, void*);

}  // namespace eclat::gltf_detail
