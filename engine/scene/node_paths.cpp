#include "scene/node_paths.hpp"

#include <algorithm>

#include "core/json.hpp"
#include "core/transform.hpp"
#include "scene/components.hpp"

namespace eclat {

namespace {

std::string name_of(const World& world, Entity e) {
    const Name* n = world.try_get<Name>(e);
    return n ? n->value : std::string();
}

// "a~1b/c" → {"a/b", "c"}.
std::vector<std::string> split_path(const std::string& path) {
    std::vector<std::string> steps(1);
    for (std::size_t i = 0; i < path.size(); ++i) {
        if (path[i] == '/') {
            steps.emplace_back();
        } else if (path[i] == '~' && i + 1 < path.size() && (path[i + 1] == '0' || path[i + 1] == '1')) {
            steps.back() += path[i + 1] == '1' ? '/' : '~';
            ++i;
        } else {
            steps.back() += path[i];
        }
    }
    return steps;
}

}  // namespace

std::string entity_path(const World& world, Entity e, Entity root) {
    std::vector<std::string> steps;
    for (Entity at = e; at && at != root; at = parent_of(world, at)) steps.push_back(pointer_token(name_of(world, at)));
    std::string path;
    for (auto it = steps.rbegin(); it != steps.rend(); ++it) path += (path.empty() ? "" : "/") + *it;
    return path;
}

std::vector<Entity> subtree(const World& world, Entity root) {
    std::vector<Entity> out{root};
    for (std::size_t i = 0; i < out.size(); ++i) {
        std::vector<Entity> children = children_of(world, out[i]);
        out.insert(out.end(), children.begin(), children.end());
    }
    return out;
}

Entity find_by_path(const World& world, Entity root, const std::string& path, bool& ambiguous) {
    ambiguous = false;
    std::vector<Entity> at{root};
    for (const std::string& step : split_path(path)) {
        std::vector<Entity> next;
        for (Entity e : at)
            for (Entity child : children_of(world, e))
                if (name_of(world, child) == step) next.push_back(child);
        if (next.empty()) return Entity::null();
        at = std::move(next);
    }
    ambiguous = at.size() > 1;
    return at.front();
}

std::vector<std::string> paths_below(const World& world, Entity root) {
    std::vector<std::string> out;
    for (Entity e : subtree(world, root))
        if (e != root) out.push_back(entity_path(world, e, root));
    return out;
}

}  // namespace eclat
