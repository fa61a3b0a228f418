#pragma once
// `--pass NAME=on|off`: switches passes of a pass graph before it compiles. GL-free, so
// `eclat graph` and every verb that renders apply (and refuse) the same switches.
#include <map>
#include <string>

#include "graph/pass_graph.hpp"

namespace eclat {

// Sets PassDesc::enabled for each named pass; an unknown name is an Error naming the graph's
// file, with a did-you-mean over its pass names.
void set_passes_enabled(PassGraph& graph, const std::map<std::string, bool>& enabled);

}  // namespace eclat
