#pragma once
// A pass's fixed-function state and clears, set before its executor runs.
#include "graph/pass_graph.hpp"

namespace eclat {

// Depth test and write, culling and blending as `state` says.
void apply_raster_state(const RasterState& state);
// The pass's "clearColor" and "clearDepth" on the bound framebuffer; the depth mask is restored
// to what `pass.state` asks for. Integer attachments (`graph` gives the formats) are cleared as
// integers, the colour's components converted. `depth` false leaves the depth to the pass's
// executor (a light-view pass clears only the layers it renders: passes/light_view_pass.cpp).
void clear_pass_targets(const PassDesc& pass, const PassGraph& graph, bool depth = true);

}  // namespace eclat
