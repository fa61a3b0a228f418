#pragma once
// PassGraph → CompiledPassGraph: the passes to run, in order, and how long each transient
// resource must live. Pure C++ so every rule is unit-tested on JSON alone.
//
// Rules:
// - Each write to a resource makes a new version; a read sees the latest version written by an
//   enabled pass declared before it. A write that does not clear its attachment draws on top of
//   the previous version, so it depends on that version like a read.
// - Reading a resource no earlier enabled pass writes is an error unless it is "imported".
// - Passes with "enabled": false are dropped before versioning: a read then sees the latest
//   enabled writer before it (a disabled pass that drew on top of a resource passes it through);
//   if there is none, it is a read-before-write error that names the disabled pass.
// - Culling counts references backwards from the outputs (Filament's DependencyGraph::cull): the
//   final versions of $output, of linearOutput and of imported resources are kept, then every
//   pass whose versions nobody uses is culled and reported.
// - Order: stable topological order (ties keep declaration order).
// - Two passes writing one resource are ordered by declaration (each write is a new version);
//   one pass writing a resource through two slots is the "unordered writers" error.
// - Every rule that needs only the graph (and --pass) is checked here, so `eclat graph` refuses
//   what the renderer would: view names, $output alone and without depth, a depth attachment for
//   each light-view pass, one light-view pass among those that run.
// docs/pass-graph.md has the whole set of rules, and which ones the executor keeps; aliasing
// (and the texture limit at an output size) is in graph_alias.hpp, sizes in resource_size.hpp.
#include <string>
#include <vector>

#include "graph/pass_graph.hpp"
#include "graph/pass_types.hpp"

namespace eclat {

// The positions in CompiledPassGraph::order of the first and last live pass using a transient (not
// imported) resource. linearOutput lives to the end, since it is read back after the frame.
struct ResourceLifetime {
    int resource = -1;  // index into PassGraph::resources
    std::string name;
    int first = 0;
    int last = 0;
};

// `to` uses what `from` wrote to `resource` (indices into PassGraph::passes).
struct GraphEdge {
    int from = -1;
    int to = -1;
    std::string resource;
};

struct CompiledPassGraph {
    std::vector<int> order;                  // live passes in execution order (indices into PassGraph::passes)
    std::vector<std::string> culled;         // enabled passes whose results never reach an output, declaration order
    std::vector<std::string> disabled;       // passes with "enabled": false, declaration order
    std::vector<std::string> passed_through; // disabled passes running as copies (apply_pass_throughs)
    std::vector<ResourceLifetime> lifetimes; // transients used by live passes, by first use
    std::vector<GraphEdge> edges;            // data dependencies between live passes, in order of `to`
    std::vector<std::string> pass_names;     // PassGraph::passes[i].name, so describe() needs no desc
    std::vector<PassKind> kinds;             // PassGraph::passes[i]'s kind, from its "type"

    // The plan for people: order with each pass's inputs, culled and disabled passes, lifetimes.
    std::string describe() const;
};

// Throws Error naming file:line:col, the JSON pointer and (where relevant) the pass and slot.
CompiledPassGraph compile(const PassGraph& desc);

}  // namespace eclat
