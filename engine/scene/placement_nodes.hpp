#pragma once
// What a glTF or prefab placement brings into the world, addressed as its "overrides" address it
// (docs/scenes.md, "Overrides"): a node path below the placement's override root. The editor
// selects, shows and overrides a single node through this mapping.
#include <optional>
#include <string>

#include "core/ecs.hpp"

namespace eclat {

// Where a placement's node paths start: for a glTF placement the instance root the loader adds
// under the placement entity (the entity named after the file, whose SourceRef has no
// pointer), for a prefab placement (or any other entity) the entity itself.
Entity override_root(const World& world, Entity placement);

// An entity a placement brought: the placement (the nearest ancestor, or itself, whose SourceRef
// names `doc_file` with a pointer) and the entity's node path below its override root.
struct PlacedNode {
    Entity placement;
    Entity node;       // `e`, or for a glTF primitive's extra entity ("Mesh #1") its node
    std::string path;  // escaped node path; "" when `e` is the placement or its glTF instance root
};
// nullopt when no ancestor comes from `doc_file`.
std::optional<PlacedNode> placed_node(const World& world, Entity e, const std::string& doc_file);

}  // namespace eclat
