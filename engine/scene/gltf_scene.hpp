#pragma once
// A bare glTF file as a scene: the file's first camera (or one that frames its bounds), its own
// lights (or a default key light), the shipped forward pipeline.
#include <filesystem>

#include "assets/gltf_asset.hpp"
#include "scene/scene.hpp"
#include "scene/scene_load_options.hpp"

namespace eclat {

// The ambient intensity of a file that has lights (see scene_from_gltf); 1 without lights.
inline constexpr float kGltfWorldAmbient = 0.2f;

Scene scene_from_gltf(const std::filesystem::path& file, const SceneLoadOptions& options = {});

// .json → load_scene, .gltf / .glb → scene_from_gltf.
Scene load_any_scene(const std::filesystem::path& file, const SceneLoadOptions& options = {});

}  // namespace eclat
