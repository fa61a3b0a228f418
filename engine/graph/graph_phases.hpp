#pragma once
// The compiler's phases, in the order compile() runs them. Internal to engine/graph.
// Each phase may assume the earlier ones passed, so an error is reported once, by the phase
// that owns it (an unknown resource is never also a format mismatch or a read-before-write).
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "graph/pass_graph.hpp"

namespace eclat::graph_detail {

// Resources are numbered as in PassGraph::resources, with $output last.
int output_index(const PassGraph& desc);
int resource_index(const PassGraph& desc, std::string_view name);  // -1 if unknown
const std::string& resource_name(const PassGraph& desc, int resource);
bool is_imported(const PassGraph& desc, int resource);

// Phase 1: pass names unique, pass types and programs known, every slot names a resource, view
// names (a pass's and the graph's "views") known, "relativeTo" chains name resources and end
// (check_relative_sizes, in resource_size.cpp).
void check_names(const PassGraph& desc);
void check_relative_sizes(const PassGraph& desc);
// Phase 2: slots the pass type has, formats each slot accepts, one size per pass, clears,
// $output alone and without depth, a depth attachment for a light-view pass.
void check_bindings(const PassGraph& desc);
// What attachments of one framebuffer must share: "WxH" for sizes known now, otherwise
// "scale s" (or "scale s1 * s2" along a relativeTo chain, since each step rounds) of the output.
// Equal text means equal size at every output size.
std::string size_class(const PassGraph& desc, int resource);

// Phase 3: versions. Every write makes a version; a pass consumes the versions it reads and,
// when it draws on top without clearing, the version it overwrites.
struct ResourceVersion {
    int resource = -1;
    int writer = -1;             // pass index
    std::vector<int> consumers;  // passes that use these contents
    bool is_root = false;        // the final version of an output: never culled
};

struct VersionedGraph {
    std::vector<ResourceVersion> versions;
    std::vector<std::vector<int>> produces;      // per pass: versions it writes
    std::vector<std::vector<int>> consumes;      // per pass: versions it uses
    std::vector<std::pair<int, int>> hazards;    // (before, after) passes: read/write ordering
};

VersionedGraph build_versions(const PassGraph& desc);

// Phase 4: which enabled passes contribute to an output.
std::vector<bool> live_passes(const PassGraph& desc, const VersionedGraph& graph);

// Phase 5: the live passes in a stable topological order of the hazards; a cycle is an Error
// at its first pass that prints the cycle ('a' -> 'b' -> 'a').
std::vector<int> execution_order(const PassGraph& desc, const VersionedGraph& graph, const std::vector<bool>& live);

// Phase 6: what the passes that run (`order`) may do together: one light-view (shadow-map) pass
// at most, since the frame has one shadow map. A second one that is disabled or culled is fine.
void check_light_passes(const PassGraph& desc, const std::vector<int>& order);

}  // namespace eclat::graph_detail
