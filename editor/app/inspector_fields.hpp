#pragma once
// The inspector's sections, one file each: a scene material's parameters (inspector_panel.cpp)
// and a placed node's effective values with its overrides (node_inspector.cpp).
#include <string>

#include "editor.hpp"

namespace eclat::editor {

// The parameters of the material `name` of this file (/materials/NAME), from the engine's table.
void material_fields(Editor& editor, const std::string& name);

// A node a glTF or prefab placement brought (`ref.node` set): its effective transform,
// visibility and material — the glTF's or prefab's values with the placement's overrides
// applied, as the world holds them — each overridden field marked with a "revert" button; an
// edit writes /entities/N/overrides/nodes/<path>/… or …/overrides/materials/<Name>/….
void node_fields(Editor& editor, const EntityRef& ref);

}  // namespace eclat::editor
