#include "editor/core/patch_pointers.hpp"

namespace eclat::editor {

std::vector<std::string> changed_pointers(const DocJson& patch) {
    std::vector<std::string> out;
    if (!patch.is_array()) return out;
    for (const DocJson& op : patch) {
        if (!op.is_object()) continue;
        const std::string name = op.value("op", std::string());
        if (name == "test") continue;
        if (op.contains("path") && op["path"].is_string()) out.push_back(op["path"].get<std::string>());
        if (name == "move" && op.contains("from") && op["from"].is_string()) out.push_back(op["from"].get<std::string>());
    }
    return out;
}

}  // namespace eclat::editor
