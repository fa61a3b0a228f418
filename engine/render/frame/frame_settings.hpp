#pragma once
// What the caller chooses per frame, on top of the scene: the view, map switches, a displacement
// override and the debug views' sizes.
#include <optional>
#include <vector>

#include "assets/material.hpp"
#include "core/ecs.hpp"
#include "graph/tone_mapping.hpp"
#include "graph/view_mode.hpp"
#include "scene/scene.hpp"

namespace eclat {

struct FrameSettings {
    ViewMode view = ViewMode::lit;
    MapToggles maps;                            // ANDed with the scene's toggles
    std::optional<Displacement> displacement;   // overrides scene and materials when set
    float tessellation_edge_pixels = 8.0f;      // target on-screen edge length when tessellating
    float tbn_line_length = 0.06f;              // view-space length of the TBN debug lines
    DisplaySettings display;                    // --exposure, --tonemap: over the scene's and the graph's
    bool shadows = true;                        // false (--no-shadows): no shadow map this frame
    // Outlined in the output by the editor's outline pass (graph/editor_passes.hpp), if the graph has it.
    std::vector<Entity> selected;
    // Measure each pass with GL timer queries (Renderer::pass_timings()).
    bool gpu_timings = false;
    // Draw-list stages (render/frame/draw_list.hpp), each on by default; off for comparisons
    // (the images are the same) and benchmarks: frustum culling per view (camera, each light's),
    // automatic instancing of repeated (mesh, material) pairs, state sorting of opaque draws.
    bool cull = true;
    bool auto_instance = true;
    bool sort_draws = true;
    // Let a frame take the pass graph's direct path when it has one (graph/direct_path.hpp);
    // false (--no-direct, or a render that reads the linear image) draws the full graph.
    bool direct_path = true;
    // Draw with the shader variant of each draw's features and the frame's light set
    // (render/frame/shader_variant.hpp); false draws with each pass's all-features program, one
    // program with runtime branches for everything (the fallback, and the reference in tests).
    bool shader_variants = true;
};

}  // namespace eclat
