#pragma once
// Overrides of a glTF or prefab placement, written as JSON Patch on the document: a node's
// transform, visibility and material (/entities/N/overrides/nodes/<path>/…) and a placed
// material's keys (/entities/N/overrides/materials/<Name>/…), docs/scenes.md "Overrides". The
// inspector builds its edits with these, so an override edit is one undoable patch like any
// other, and a script can send the same operations.
#include <string>
#include <vector>

#include "editor/core/doc_json.hpp"

namespace eclat::editor {

// The keys, below a placement entity, of a node's override: {"overrides", "nodes", path}. `path`
// is the node path as the scene format writes it (names joined by '/', a '/' inside a name
// written "~1", a '~' "~0"); as one pointer token it is escaped again ("a~1b/c" → "a~01b~1c").
std::vector<std::string> node_override_keys(const std::string& node_path);
// {"overrides", "materials", name}.
std::vector<std::string> material_override_keys(const std::string& material);

// The value at `base` (a pointer to an object of the document) + `keys`, or nullptr.
const DocJson* value_at(const DocJson& root, const std::string& base, const std::vector<std::string>& keys);

// The patch (one operation) that makes `base` + `keys` hold `value`: a `replace` when the member
// exists, else one `add` of the first missing member holding the rest as nested objects (so
// "overrides", "nodes" and the node's object are created when absent, and one undo removes them
// all). A member on the way that is not an object is replaced by one. Throws eclat::Error when
// `base` is not an object of the document.
DocJson set_value_patch(const DocJson& root, const std::string& base, const std::vector<std::string>& keys, DocJson value);

// The patch that removes `base` + `keys` and the objects on the way that it leaves empty, down
// to keys[0] ("revert override": the last key of a node's override takes the node's object,
// the last node takes "nodes", the last part takes "overrides"). Empty when nothing is there.
DocJson remove_value_patch(const DocJson& root, const std::string& base, const std::vector<std::string>& keys);

// A selection address of a script's select, "rock-a/slab/pebble": the first step names an
// entity of the document (a '/' in its name written "~1", a '~' "~0"), the rest, still in the
// scene format's escaped node-path syntax, a node or entity below it. "rock-a" alone has an
// empty `below`.
struct EntityAddress {
    std::string entity;  // unescaped
    std::string below;   // escaped node path ("" = the entity itself)
};
EntityAddress split_entity_address(const std::string& address);

}  // namespace eclat::editor
