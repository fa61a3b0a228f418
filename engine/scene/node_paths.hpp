#pragma once
// Node paths: an entity's name and its ancestors' names joined by '/', as overrides and
// cameras address them ("rock-a/pebble"). A '/' inside a name is written "~1" and a '~' "~0",
// as in a JSON pointer, so every path names one place.
#include <string>
#include <vector>

#include "core/ecs.hpp"

namespace eclat {

// The path of `e` below `root` (root itself excluded; null root = from the world's roots).
// Unnamed entities take "" as their step.
std::string entity_path(const World& world, Entity e, Entity root = Entity::null());

// `root` and every entity below it, level by level (parents before children, siblings in order).
std::vector<Entity> subtree(const World& world, Entity root);

// The entity at `path` below `root`, or null. A path may match several entities when a glTF
// repeats a name among siblings: `ambiguous` is then set and the first is returned.
Entity find_by_path(const World& world, Entity root, const std::string& path, bool& ambiguous);

// Every path below `root` (for "did you mean").
std::vector<std::string> paths_below(const World& world, Entity root);

}  // namespace eclat
