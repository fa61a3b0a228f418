#pragma once
// The JSON pointers a patch changes: what decides whether the world is patched in place or
// loaded again (scene/scene_patch.hpp's scene_pieces()).
#include <string>
#include <vector>

#include "editor/core/doc_json.hpp"

namespace eclat::editor {

// Every "path" of the patch's operations, in order, and the "from" of each move (which takes its
// value away from there); "test" changes nothing and a copy's "from" stays as it was.
std::vector<std::string> changed_pointers(const DocJson& patch);

}  // namespace eclat::editor
