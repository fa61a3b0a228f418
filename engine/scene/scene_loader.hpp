#pragma once
// Scene files (scenes/*.json): camera, ambient, lights, materials, entities with shapes and
// transforms, and the pipeline to use; "include" merges other scene files, an entity's "scene"
// places one as a prefab, "overrides" change what a prefab or glTF placement holds, "cameras"
// names alternative views. Paths resolve relative to the file that names them.
// Errors: file:line:col for syntax, file:line:col plus the JSON pointer for bad values.
#include <filesystem>

#include "core/json.hpp"
#include "scene/scene.hpp"
#include "scene/scene_load_options.hpp"

namespace eclat {

Scene load_scene(const std::filesystem::path& file, const SceneLoadOptions& options = {});
// The same from a document already in memory (the editor's unsaved text): paths resolve relative
// to doc.file() and are confined as for that file; errors name doc.file() with line:col.
Scene load_scene(const JsonDocument& doc, const SceneLoadOptions& options = {});

// The pipeline used when a scene names none.
std::filesystem::path default_pipeline_path();

}  // namespace eclat
