#include "core/limits.hpp"

#include <array>
#include <atomic>
#include <cstdint>
#include <cstddef>

namespace eclat {

namespace {

constexpr std::uint64_t kKiB = 1024, kMiB = kKiB * 1024, kGiB = kMiB * 1024;

// Defaults are generous for real scenes: Sponza (a 10 MB .bin, 260 000 vertices, 69 images),
// FlightHelmet (2048² textures), Blender exports of a few million triangles; they refuse only
// what no such file needs and what would exhaust memory or the stack.
// clang-format off
const std::vector<LimitRow> kTable = {
    {Limit::file_bytes, "file_bytes", 4 * kGiB, "bytes", "size of any one file read: glTF, .glb, .bin, image, scene, pass graph, shader", "before the file is read (core/file_io, the glTF buffer reader, assets/image)"},
    {Limit::json_depth, "json_depth", 256, "levels", "nesting of arrays and objects in a glTF's JSON (tinygltf converts extras recursively)", "after the JSON parse, before tinygltf (assets/gltf_source)"},
    {Limit::image_edge, "image_edge", 16384, "pixels", "width and height of an image", "from the file header, before decoding (assets/image)"},
    {Limit::image_bytes, "image_bytes", 1 * kGiB, "bytes", "decoded size of an image (RGBA, its component type)", "from the file header, before decoding (assets/image)"},
    {Limit::images, "images", 4096, "images", "images in one glTF file (each decodes on a task of its own)", "from the JSON, before any image is read (assets/gltf_images)"},
    {Limit::accessor_elements, "accessor_elements", 128 * kMiB, "elements", "count of a glTF accessor", "from the JSON, before tinygltf (assets/gltf_limits)"},
    {Limit::vertices, "vertices", 64 * kMiB, "vertices", "vertices of one glTF primitive (its POSITION count)", "from the JSON, before tinygltf (assets/gltf_limits)"},
    {Limit::indices, "indices", 128 * kMiB, "indices", "indices of one glTF primitive", "from the JSON, before tinygltf (assets/gltf_limits)"},
    {Limit::instances, "instances", 1 * kMiB, "instances", "EXT_mesh_gpu_instancing instances of one glTF node", "from the JSON, before tinygltf (assets/gltf_limits)"},
    {Limit::joints, "joints", 4096, "joints", "joints of one glTF skin", "from the JSON, before tinygltf (assets/gltf_limits)"},
    {Limit::morph_targets, "morph_targets", 256, "targets", "morph targets of one glTF primitive", "from the JSON, before tinygltf (assets/gltf_limits)"},
    {Limit::passes, "passes", 256, "passes", "passes of a pass graph, includes merged", "as each file's passes are read (graph/pass_graph_parse)"},
    {Limit::resources, "resources", 256, "resources", "resources of a pass graph, includes merged", "as each file's resources are read (graph/pass_graph_parse)"},
    {Limit::render_edge, "render_edge", 16384, "pixels", "width and height of a render (--size)", "when the size is parsed (apps/cli_support/cli_common)"},
    {Limit::tessellation_level, "tessellation_level", 64, "level", "tessellation level of a displaced patch edge (at most 64, GL_MAX_TESS_GEN_LEVEL)", "when --limits sets it (core/limits_file); the tessellation shader's clamp (render/program_cache)"},
};
// clang-format on

constexpr std::size_t kLimitCount = static_cast<std::size_t>(Limit::tessellation_level) + 1;

// Read by image-decoding threads, written only before a load starts (main, tests).
struct Values {
    std::array<std::atomic<std::uint64_t>, kLimitCount> v;
    Values() {
        for (const auto& row : kTable) v[static_cast<std::size_t>(row.limit)].store(row.default_value);
    }
};

std::array<std::atomic<std::uint64_t>, kLimitCount>& values() {
    static Values values;
    return values.v;
}

}  // namespace

const std::vector<LimitRow>& limit_table() { return kTable; }
const LimitRow& limit_row(Limit l) { return kTable[static_cast<std::size_t>(l)]; }

std::uint64_t limit(Limit l) { return values()[static_cast<std::size_t>(l)].load(std::memory_order_relaxed); }
void set_limit(Limit l, std::uint64_t value) { values()[static_cast<std::size_t>(l)].store(value, std::memory_order_relaxed); }
void reset_limits() {
    for (const auto& row : kTable) set_limit(row.limit, row.default_value);
}

std::uint64_t limit_ceiling(Limit l) {
    // GL 4.x guarantees GL_MAX_TESS_GEN_LEVEL >= 64 (llvmpipe: exactly 64); a level above the
    // driver's maximum is an error in the shader, so the limit is refused before it is used.
    return l == Limit::tessellation_level ? 64 : UINT64_MAX;
}

std::string limit_text(Limit l) {
    return std::string("the limit ") + limit_row(l).name + " = " + std::to_string(limit(l)) +
           " (--limits FILE raises it; docs/limits.md)";
}

std::string over_limit(Limit l, std::uint64_t actual) {
    return std::to_string(actual) + " " + limit_row(l).unit + ", more than " + limit_text(l);
}

std::string limits_markdown() {
    std::string out = "| name | default | unit | bounds | checked |\n|---|---|---|---|---|\n";
    for (const auto& row : kTable)
        out += std::string("| `") + row.name + "` | " + std::to_string(row.default_value) + " | " + row.unit + " | " +
               row.bounds + " | " + row.checked + " |\n";
    return out;
}

}  // namespace eclat
