#include "graph/graph_compiler.hpp"

#include <algorithm>

#include "graph/graph_order.hpp"
#include "graph/pass_types.hpp"
#include "graph/graph_phases.hpp"

namespace eclat {

using namespace graph_detail;

namespace {

// Phase 7: first and last use of each transient.
std::vector<ResourceLifetime> lifetimes_of(const PassGraph& desc, const std::vector<int>& order) {
    std::vector<ResourceLifetime> spans(desc.resources.size());
    auto use = [&](const std::string& name, int step) {
        int r = resource_index(desc, name);
        if (r == output_index(desc) || is_imported(desc, r)) return;
        if (spans[r].resource < 0) spans[r] = {r, name, step, step};
        spans[r].last = step;
    };
    for (std::size_t step = 0; step < order.size(); ++step) {
        const PassDesc& pass = desc.passes[order[step]];
        for (const auto& name : pass.read) use(name, static_cast<int>(step));
        for (const auto& name : pass.color) use(name, static_cast<int>(step));
        if (!pass.depth.empty()) use(pass.depth, static_cast<int>(step));
    }
    std::vector<ResourceLifetime> lifetimes;
    for (auto& span : spans) {
        if (span.resource < 0) continue;
        if (span.name == desc.linear_output) span.last = static_cast<int>(order.size()) - 1;
        lifetimes.push_back(span);
    }
    std::stable_sort(lifetimes.begin(), lifetimes.end(),
                     [](const ResourceLifetime& a, const ResourceLifetime& b) { return a.first < b.first; });
    return lifetimes;
}

}  // namespace

namespace graph_detail {

// Phase 5: order the live passes. Every hazard edge points from an earlier-declared pass to a
// later one (a read sees only earlier writes), so no cycle can arise today and the order equals
// declaration order; the check stays so that a future ordering feature (explicit "after", reads
// of later writes) cannot silently produce a wrong order.
std::vector<int> execution_order(const PassGraph& desc, const VersionedGraph& graph, const std::vector<bool>& live) {
    std::vector<int> node_of(desc.passes.size(), -1), pass_of;
    for (std::size_t p = 0; p < desc.passes.size(); ++p) {
        if (!live[p]) continue;
        node_of[p] = static_cast<int>(pass_of.size());
        pass_of.push_back(static_cast<int>(p));
    }
    std::vector<std::pair<int, int>> edges;
    for (auto [before, after] : graph.hazards)
        if (live[before] && live[after] && before != after) edges.emplace_back(node_of[before], node_of[after]);

    TopologicalOrder sorted = stable_topological_order(static_cast<int>(pass_of.size()), edges);
    if (!sorted.cycle.empty()) {
        std::string path;
        for (int node : sorted.cycle) path += "'" + desc.passes[pass_of[node]].name + "' -> ";
        path += "'" + desc.passes[pass_of[sorted.cycle.front()]].name + "'";
        throw Error(desc.passes[pass_of[sorted.cycle.front()]].where.pass, "dependency cycle: " + path);
    }
    std::vector<int> order;
    for (int node : sorted.order) order.push_back(pass_of[node]);
    return order;
}

}  // namespace graph_detail

CompiledPassGraph compile(const PassGraph& desc) {
    check_names(desc);
    check_bindings(desc);
    VersionedGraph graph = build_versions(desc);
    std::vector<bool> live = live_passes(desc, graph);

    CompiledPassGraph compiled;
    compiled.order = execution_order(desc, graph, live);
    check_light_passes(desc, compiled.order);
    compiled.lifetimes = lifetimes_of(desc, compiled.order);
    for (std::size_t p = 0; p < desc.passes.size(); ++p) {
        const PassDesc& pass = desc.passes[p];
        compiled.pass_names.push_back(pass.name);
        compiled.kinds.push_back(find_pass_type(pass.type)->kind);  // check_bindings() refused unknown types
        if (pass.pass_through) compiled.passed_through.push_back(pass.name);
        if (!pass.enabled) compiled.disabled.push_back(pass.name);
        else if (!live[p]) compiled.culled.push_back(pass.name);
    }
    for (int pass : compiled.order)
        for (int version : graph.consumes[pass])
            compiled.edges.push_back(
                {graph.versions[version].writer, pass, resource_name(desc, graph.versions[version].resource)});
    return compiled;
}

}  // namespace eclat
