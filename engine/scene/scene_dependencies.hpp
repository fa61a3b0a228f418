#pragma once
// The files a loaded scene was made from, for live reload (`eclat view` watches them).
#include <filesystem>
#include <vector>

#include "scene/scene.hpp"

namespace eclat {

// Appends to scene.dependencies what the scene itself records: its file, its pipeline file,
// every scene texture, every file an entity came from (SourceRef: scene files, prefabs, glTF
// files), and each glTF file's external buffers and images. Keeps what is already there (the
// loader pushes includes and prefab files); removes duplicates. Never throws: a glTF file that
// cannot be read again contributes only itself.
void add_scene_dependencies(Scene& scene);

// The external files (buffers[].uri, images[].uri that are not data: URIs) a .gltf or .glb
// file names, resolved against its directory. Empty when the file cannot be read.
std::vector<std::filesystem::path> gltf_external_files(const std::filesystem::path& gltf_file);

}  // namespace eclat
