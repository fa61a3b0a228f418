#include "graph/pass_types.hpp"

#include <array>

namespace eclat {

namespace {

constexpr RasterState kSceneState{true, true, Cull::back, Blend::none};
// A fullscreen triangle covers every pixel once: no depth, no culling.
constexpr RasterState kFullscreenState{false, false, Cull::none, Blend::none};
// Debug geometry (lines, points) is tested against the scene's depth but must not hide it, and
// lines have no front face to cull.
constexpr RasterState kDebugState{true, false, Cull::none, Blend::none};
// Far more inputs than texture units; the renderer reports the real limit.
constexpr int kManyReads = 64;

const std::array<PassType, 4> kPassTypes{{
    // Draws the scene's meshes; reads are sampled (shadow maps are depth, so any format).
    {.name = "scene",
     .kind = PassKind::scene,
     .needs_program = true,
     .uses_view = true,
     .draws_meshes = true,
     .max_color = kMaxColorAttachments,
     .has_depth_slot = true,
     .max_reads = kManyReads,
     .default_state = kSceneState},
    // One triangle over the target, sampling its reads (tonemap, post effects).
    {.name = "fullscreen",
     .kind = PassKind::fullscreen,
     .needs_program = true,
     .max_color = kMaxColorAttachments,
     .max_reads = kManyReads,
     .default_state = kFullscreenState},
    // Copies one colour image into another (glBlitFramebuffer, scaled if the sizes differ): no
    // program, so both ends must be colour; a depth copy would need its own rules.
    {.name = "blit",
     .kind = PassKind::blit,
     .min_color = 1,
     .max_color = 1,
     .min_reads = 1,
     .max_reads = 1,
     .read_formats = FormatClass::color,
     .default_state = kFullscreenState},
    // Lines and points over the scene (normals, TBN frames, light gizmos) from a program that
    // usually expands each vertex in a geometry shader; it needs a colour target to draw into,
    // and may test against the scene's depth.
    {.name = "debug",
     .kind = PassKind::debug,
     .needs_program = true,
     .uses_view = true,
     .draws_meshes = true,
     .min_color = 1,
     .max_color = kMaxColorAttachments,
     .has_depth_slot = true,
     .max_reads = kManyReads,
     .default_state = kDebugState,
     .default_draw = DrawMode::points},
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

std::string mesh_pass_type_names() {
    std::string names;
    std::size_t count = 0, seen = 0;
    for (const auto& type : kPassTypes) count += type.draws_meshes ? 1 : 0;
    for (const auto& type : kPassTypes) {
        if (!type.draws_meshes) continue;
        ++seen;
        names += (seen == 1 ? "" : seen == count ? " and " : ", ") + ("'" + std::string(type.name) + "'");
    }
    return names;
}

std::vector<std::string> pass_type_names() {
    std::vector<std::string> names;
    for (const auto& type : kPassTypes) names.emplace_back(type.name);
    return names;
}

}  // namespace eclat
