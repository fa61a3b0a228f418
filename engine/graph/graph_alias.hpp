#pragma once
// Transient aliasing: transients whose lifetimes do not overlap share one physical texture.
//
// Rules (docs/pass-graph.md):
// - Only transients used by live passes get a slot; imported resources, $output and resources
//   no live pass uses get -1 (the graph does not allocate them).
// - linearOutput gets a slot of its own that nothing joins: it is read back after the frame.
// - Two transients may share a slot when they have the same format, resolved pixel size, mips
//   and layers, and their lifetimes do not overlap. Lifetimes are positions in
//   CompiledPassGraph::order; one ending at step k and one starting at step k overlap (same pass).
// - Greedy, in order of first use (ties: declaration order): each transient takes the
//   lowest-numbered compatible slot free before its first use, or opens a new slot. The same
//   pipeline and output size always give the same plan.
// - An aliased texture holds another resource's leftovers at its first write, exactly as a new
//   texture holds undefined contents: the first pass that writes a transient must clear it or
//   cover every pixel.
#include <cstddef>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "graph/graph_compiler.hpp"
#include "graph/pass_graph.hpp"

namespace eclat {

struct AliasPlan {
    std::vector<int> slot_of_resource;     // one per PassGraph::resources; -1 = not allocated
    int slot_count = 0;
    std::size_t bytes_unaliased = 0;       // every allocated transient in its own texture
    std::size_t bytes_aliased = 0;         // one texture per slot
    std::vector<std::vector<int>> slots;   // per slot: its resources (indices), in order of first use
};

// Throws Error, at the resource, when a texture the renderer allocates at this output size (a live
// transient or an imported resource) has an edge above kMaxTextureDimension.
AliasPlan plan_aliases(const PassGraph& desc, const CompiledPassGraph& graph, glm::ivec2 output_size);

// Bytes of one texture: bytes_per_pixel × width × height × layers, summed over `mips` levels
// (level l is max(1, size >> l) per axis).
std::size_t texture_bytes(Format format, glm::ivec2 size, int mips, int layers);
// texture_bytes of resource `resource` (an index into desc.resources) at `output_size`.
std::size_t resource_bytes(const PassGraph& desc, int resource, glm::ivec2 output_size);

// The plan for people (`eclat graph`): each slot with its format, size, bytes and resources,
// then bytes unaliased / aliased / saved.
std::string describe_aliases(const PassGraph& desc, const AliasPlan& plan, glm::ivec2 output_size);

}  // namespace eclat
