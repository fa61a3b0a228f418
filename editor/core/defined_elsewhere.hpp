#pragma once
// The document holds only the file being edited, so a pointer always addresses this file. When a
// pointer names something this file does not define but the scene shows — a material or camera
// from an include, an entity a prefab or glTF placement brings — the edit cannot be written here;
// this finds the file that defines it so the refusal can name it.
#include <string>
#include <vector>

#include "editor/core/scene_document.hpp"

namespace eclat::editor {

// The message to refuse an edit at `tokens` with, naming the file that defines its target;
// "" when no include, prefab or glTF placement accounts for it.
std::string defined_elsewhere(const SceneDocument& doc, const std::vector<std::string>& tokens);

}  // namespace eclat::editor
