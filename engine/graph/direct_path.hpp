#pragma once
// The direct path: a rewrite of a pass graph whose post chain is trivial, so that a steady frame
// is one pass into the output instead of a scene pass into an rgba16f target plus a fullscreen
// tone-map pass that reads it back (docs/pass-graph.md, "Direct path").
//
// It applies when (and only when)
// - exactly one pass writes $output, and it is a fullscreen pass whose program is
//   fullscreen.vert + tonemap.frag with no defines (debug.json's data-view variant is left
//   alone), reading one resource (the HDR target) by position or as u_hdr;
// - that HDR target is written by exactly one pass that runs in every view: a camera-view
//   scene pass drawing into it alone, with a depth attachment and clearing it to black (the
//   tone mappers map black to black, so the cleared background is the same either way);
// - nothing else reads the HDR target; other writers are view-only debug passes (forward's
//   "tbn-lines"), which are dropped: frames showing their views take the full graph;
// - the graph has no editor passes.
// The rewritten scene pass writes $output with depth (PassDesc::direct_output) through a copy
// of its program with ECLAT_DIRECT_OUTPUT defined, which applies tonemap.frag's display formula
// at the end of phong.frag; a second copy (ECLAT_SRGB_TARGET too) stops before the sRGB encode,
// for outputs the executor can draw through an sRGB view, where the target encodes. linearOutput is dropped with the HDR target: a frame that needs the
// linear image, a non-analytic tone mapper, a blended material (blending would happen after the
// tone curve instead of before) or a window's back buffer (no depth texture can join it) uses the
// full graph; Renderer chooses per frame.
#include <optional>
#include <string>
#include <vector>

#include "graph/pass_graph.hpp"

namespace eclat {

// The define the direct program adds (shaders/include/direct_output.glsl).
inline constexpr const char* kDirectOutputDefine = "ECLAT_DIRECT_OUTPUT";
// The second direct program's define: it leaves the sRGB encode to the target
// (PassDesc::srgb_target_program), which the executor uses where the output's colour buffer has
// an sRGB view (render/direct_target.hpp).
inline constexpr const char* kSrgbTargetDefine = "ECLAT_SRGB_TARGET";

struct DirectPath {
    PassGraph graph;  // the rewritten graph (compile() it like any other)
    std::string scene_pass;  // the pass that now writes $output
    std::string merged_pass;  // the tone-map pass merged into it
    std::string hdr;  // the HDR target no longer drawn
    std::vector<std::string> dropped;  // view-only passes left out
    std::vector<std::string> full_views;  // views that need the full graph (the dropped passes')
};

struct DirectPathPlan {
    std::optional<DirectPath> direct;  // empty when the graph does not qualify
    std::string reason;  // why not, for `eclat graph`; empty when it does
};

// `graph` after apply_pass_throughs() and --pass switches.
DirectPathPlan plan_direct_path(const PassGraph& graph);

// One line for `eclat graph`: "direct path: forward writes $output (tonemap merged; ...)" or
// "direct path: off (<reason>)".
std::string describe_direct_path(const DirectPathPlan& plan);

}  // namespace eclat
