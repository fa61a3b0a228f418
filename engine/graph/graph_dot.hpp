#pragma once
// The compiled plan as Graphviz (`eclat graph --dot`): passes as boxes, resources as ellipses,
// an edge per read (resource → pass) and per write (pass → resource) labelled with the slot;
// culled and disabled passes and their edges dashed grey; resources that share an aliasing slot
// filled with the same colour and labelled with the slot.
#include <string>

#include <glm/vec2.hpp>

#include "graph/graph_alias.hpp"
#include "graph/graph_compiler.hpp"
#include "graph/pass_graph.hpp"

namespace eclat {

std::string graph_to_dot(const PassGraph& desc, const CompiledPassGraph& graph, const AliasPlan& plan, glm::ivec2 output_size);

}  // namespace eclat
