// resolved_size and the compiler's checks of "relativeTo" chains, which share one walk.
#include "graph/resource_size.hpp"

#include <algorithm>

#include <glm/common.hpp>

#include "core/json.hpp"
#include "core/suggest.hpp"
#include "graph/graph_phases.hpp"
#include "graph/graph_text.hpp"

namespace eclat {

namespace {

using namespace graph_detail;

constexpr float kMaxResolved = 16777216.0f;  // 2^24: far above any texture, far below INT_MAX
// Every resource walks its own chain; without a bound, n chained resources cost O(n²) steps of an
// O(n) name lookup (2000 chained resources took 7 s). Real pyramids are a dozen levels deep.
constexpr std::size_t kMaxChainSteps = 32;

bool relative_to_output(const ResourceDesc& r) { return r.relative_to.empty() || r.relative_to == kOutputResource; }

// `resource` first, then what it is relative to, up to the root: an absolute resource or one
// relative to the output.
std::vector<int> size_chain(const PassGraph& desc, int resource) {
    std::vector<int> chain{resource};
    for (;;) {
        const ResourceDesc& r = desc.resources[chain.back()];
        if (r.is_absolute() || relative_to_output(r)) return chain;
        const int next = resource_index(desc, r.relative_to);
        if (next < 0) {
            std::vector<std::string> names{std::string(kOutputResource)};
            for (const auto& other : desc.resources)
                if (other.name != r.name) names.push_back(other.name);
            throw Error(r.relative_to_where, "resource " + graph_detail::quoted(r.name) +
                                                 " is sized relative to unknown resource " + graph_detail::quoted(r.relative_to) +
                                                 did_you_mean(r.relative_to, names));
        }
        if (auto seen = std::find(chain.begin(), chain.end(), next); seen != chain.end()) {
            std::vector<int> cycle(seen, chain.end());
            std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
            std::string path;
            for (int k : cycle) path += graph_detail::quoted(desc.resources[k].name) + " -> ";
            path += graph_detail::quoted(desc.resources[cycle.front()].name);
            throw Error(desc.resources[cycle.front()].relative_to_where, "relativeTo cycle: " + path);
        }
        chain.push_back(next);
        if (chain.size() > kMaxChainSteps + 1)  // the chain holds the resource itself too
            throw Error(desc.resources[resource].relative_to_where,
                        "resource " + graph_detail::quoted(desc.resources[resource].name) + " is more than " +
                            std::to_string(kMaxChainSteps) + " relativeTo steps from an absolute or output-sized resource");
    }
}

glm::ivec2 scaled(glm::ivec2 base, float scale) {
    glm::vec2 exact = glm::min(glm::vec2(base) * scale + 0.5f, glm::vec2(kMaxResolved));
    return glm::max(glm::ivec2(1), glm::ivec2(exact));
}

}  // namespace

glm::ivec2 resolved_size(const PassGraph& desc, int resource, glm::ivec2 output_size) {
    const int count = static_cast<int>(desc.resources.size());
    if (resource == count) return output_size;
    if (resource < 0 || resource > count)
        throw Error("resolved_size: no resource " + std::to_string(resource) + " (the pipeline declares " +
                    std::to_string(count) + ")");
    std::vector<int> chain = size_chain(desc, resource);
    const ResourceDesc& root = desc.resources[chain.back()];
    glm::ivec2 size = root.is_absolute() ? root.size : scaled(output_size, root.scale);
    for (std::size_t k = chain.size() - 1; k-- > 0;) size = scaled(size, desc.resources[chain[k]].scale);
    return size;
}

namespace graph_detail {

void check_relative_sizes(const PassGraph& desc) {
    for (std::size_t r = 0; r < desc.resources.size(); ++r) size_chain(desc, static_cast<int>(r));
}

std::string size_class(const PassGraph& desc, int resource) {
    const std::string unit_scale = "scale " + Json(1.0f).dump();
    if (resource == output_index(desc)) return unit_scale;
    std::vector<int> chain = size_chain(desc, resource);
    if (desc.resources[chain.back()].is_absolute()) {
        glm::ivec2 size = resolved_size(desc, resource, {1, 1});
        return std::to_string(size.x) + "x" + std::to_string(size.y);
    }
    std::string steps;
    for (auto k = chain.rbegin(); k != chain.rend(); ++k) {
        float scale = desc.resources[*k].scale;
        if (scale != 1.0f) steps += (steps.empty() ? "" : " * ") + Json(scale).dump();
    }
    return steps.empty() ? unit_scale : "scale " + steps;
}

}  // namespace graph_detail

}  // namespace eclat
