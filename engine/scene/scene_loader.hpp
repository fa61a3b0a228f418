#pragma once
// Scene files (scenes/*.json): camera, ambient, lights, materials, entities with shapes and
// transforms, and the pipeline to use. Paths resolve relative to the file that names them.
// Errors: file:line:col for syntax, file:line:col plus the JSON pointer for bad values.
#include <filesystem>

#include "scene/scene.hpp"

namespace eclat {

Scene load_scene(const std::filesystem::path& file);

// The pipeline used when a scene names none.
std::filesystem::path default_pipeline_path();

}  // namespace eclat
