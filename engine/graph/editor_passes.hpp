#pragma once
// The editor's passes, added to any pass graph so that picking and the selection outline work
// whatever pipeline the user chose (docs/pass-graph.md, "Editor passes"):
// - "editor-id", a scene pass drawing every mesh with shaders/editor_id.frag into the R32UI
//   resource "editor-id" (entity index + 1, 0 = background) with its own depth "editor-depth";
//   its vertex stages are phong.vert/.tesc/.tese, so skinned, morphed, instanced and displaced
//   meshes land on exactly the pixels the graph's own passes draw them on;
// - "editor-outline", a fullscreen pass reading "editor-id" that draws a 2-pixel band around the
//   selected entities (FrameSettings::selected) onto $output, after everything else: a
//   display colour, independent of exposure and tone mapping.
// Both are ordinary passes: compile() orders, culls and aliases them like any other.
#include <string_view>

#include "graph/pass_graph.hpp"

namespace eclat {

inline constexpr std::string_view kEditorIdPass = "editor-id";
inline constexpr std::string_view kEditorOutlinePass = "editor-outline";
inline constexpr std::string_view kEditorIdResource = "editor-id";
inline constexpr std::string_view kEditorDepthResource = "editor-depth";

// `graph` with the two passes (their resources and programs) appended. Throws Error at the
// graph's file when it already declares one of those names (including calling this twice).
PassGraph with_editor_passes(PassGraph graph);

// Whether `graph` declares the editor's ID resource (so a renderer can pick).
bool has_editor_passes(const PassGraph& graph);

}  // namespace eclat
