#include "editor/core/defined_elsewhere.hpp"

#include <set>

#include "core/file_io.hpp"
#include "editor/core/patch_ops.hpp"

namespace eclat::editor {

namespace {

constexpr int kMaxIncludeDepth = 32;  // deeper chains are cycles or mistakes; the loader reports those

// The include (as a path relative to the edited file's folder) whose `table` defines `name`, the
// last one in merge order (each include's own includes first), or "".
void find_in_includes(const std::filesystem::path& file, const std::filesystem::path& root_dir, const std::string& table,
                      const std::string& name, int depth, std::set<std::filesystem::path>& seen, std::string& found) {
    if (depth > kMaxIncludeDepth) return;
    DocJson value;
    try {
        value = DocJson::parse(read_text_file(file));
    } catch (const std::exception&) {
        return;  // an unreadable include is the loader's error to report, not this lookup's
    }
    auto list = value.find("include");
    if (list == value.end() || !list->is_array()) return;
    for (const auto& entry : *list) {
        if (!entry.is_string()) continue;
        std::filesystem::path included = (file.parent_path() / entry.get<std::string>()).lexically_normal();
        if (!seen.insert(included).second) continue;
        find_in_includes(included, root_dir, table, name, depth + 1, seen, found);
        try {
            DocJson inc = DocJson::parse(read_text_file(included));
            auto t = inc.find(table);
            if (t != inc.end() && t->is_object() && t->contains(name)) found = included.lexically_relative(root_dir).string();
        } catch (const std::exception&) {}
    }
}

std::string entity_name(const DocJson& entity, const std::string& pointer) {
    auto name = entity.find("name");
    return name != entity.end() && name->is_string() ? "'" + name->get<std::string>() + "'" : pointer;
}

}  // namespace

std::string defined_elsewhere(const SceneDocument& doc, const std::vector<std::string>& tokens) {
    const DocJson& root = doc.value();
    if (tokens.size() >= 2 && (tokens[0] == "materials" || tokens[0] == "cameras")) {
        auto table = root.find(tokens[0]);
        if (table != root.end() && table->is_object() && table->contains(tokens[1])) return "";
        std::set<std::filesystem::path> seen{doc.path().lexically_normal()};
        std::string found;
        find_in_includes(doc.path(), doc.path().parent_path(), tokens[0], tokens[1], 0, seen, found);
        if (found.empty()) return "";
        const std::string what = tokens[0] == "materials" ? "material" : "camera";
        // An include's tables have the scene's layout: the same pointer addresses the value there.
        return "the " + what + " '" + tokens[1] + "' is defined in " + found + ", included by " + doc.path().string() +
               "; the editor writes only the file it edits: edit " + join_pointer(tokens, tokens.size()) + " in " + found +
               ", or add '" + tokens[1] + "' to this file's " + tokens[0] + " to replace it";
    }
    // /entities/i(/children/j)*/children/...: an entity that places a prefab or a glTF has no
    // children of its own in this file; what it shows under it is defined in the placed file.
    if (tokens.empty() || tokens[0] != "entities" || !root.contains("entities")) return "";
    const DocJson* list = &root["entities"];
    for (std::size_t k = 1; k < tokens.size(); k += 2) {
        if (!list->is_array()) return "";
        const std::string& index = tokens[k];
        if (index.empty() || index.size() > 18 || index.find_first_not_of("0123456789") != std::string::npos) return "";
        std::size_t i = std::stoul(index);
        if (i >= list->size()) return "";
        const DocJson& entity = (*list)[i];
        if (!entity.is_object() || k + 1 >= tokens.size()) return "";
        const std::string pointer = join_pointer(tokens, k + 1);
        if (entity.contains(tokens[k + 1])) {
            if (tokens[k + 1] != "children") return "";
            list = &entity["children"];
            continue;
        }
        if (tokens[k + 1] != "children") return "";
        for (const char* placement : {"scene", "gltf"}) {
            auto file = entity.find(placement);
            if (file == entity.end() || !file->is_string()) continue;
            const bool prefab = std::string(placement) == "scene";
            return "entity " + entity_name(entity, pointer) + " places " + (prefab ? "the prefab " : "the glTF file ") +
                   file->get<std::string>() + "; its " + (prefab ? "entities" : "nodes") +
                   " are defined there: edit that file, or change this placement with " + pointer + "/overrides";
        }
        return "";
    }
    return "";
}

}  // namespace eclat::editor
