#include "render/graph/pass_types.hpp"

#include <array>

namespace eclat {

namespace {

constexpr RasterState kSceneState{true, true, Cull::back, Blend::none};
// A fullscreen triangle covers every pixel once: no depth, no culling.
constexpr RasterState kFullscreenState{false, false, Cull::none, Blend::none};

const std::array<PassType, 2> kPassTypes{{
    // Draws the scene's meshes; reads are sampled (shadow maps are depth, so any format).
    {.name = "scene",
     .needs_program = true,
     .uses_view = true,
     .max_color = kMaxColorAttachments,
     .has_depth_slot = true,
     .takes_reads = true,
     .default_state = kSceneState},
    // One triangle over the target, sampling its reads (tonemap, post effects).
    {.name = "fullscreen",
     .needs_program = true,
     .max_color = kMaxColorAttachments,
     .takes_reads = true,
     .default_state = kFullscreenState},
}};

}  // namespace

bool accepts(FormatClass accepted, Format format) {
    switch (accepted) {
        case FormatClass::color: return !is_depth(format);
        case FormatClass::depth: return is_depth(format);
        case FormatClass::any: return true;
    }
    return false;
}

std::string_view format_class_name(FormatClass accepted) {
    switch (accepted) {
        case FormatClass::color: return "color formats";
        case FormatClass::depth: return "depth formats";
        case FormatClass::any: return "any format";
    }
    return "?";
}

const PassType* find_pass_type(std::string_view name) {
    for (const auto& type : kPassTypes)
        if (type.name == name) return &type;
    return nullptr;
}

std::vector<std::string> pass_type_names() {
    std::vector<std::string> names;
    for (const auto& type : kPassTypes) names.emplace_back(type.name);
    return names;
}

}  // namespace eclat
