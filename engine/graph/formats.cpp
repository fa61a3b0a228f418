#include "graph/formats.hpp"

#include <array>

namespace eclat {

namespace {

struct FormatInfo {
    Format format;
    std::string_view name;
    bool depth;
    bool stencil;
    int bytes;
    bool integer = false;
};

// One row per Format, in enum order (checked by format_info below).
constexpr std::array<FormatInfo, 11> kFormats{{
    {Format::rgba8, "rgba8", false, false, 4},
    {Format::srgba8, "srgba8", false, false, 4},
    {Format::rgba16f, "rgba16f", false, false, 8},
    {Format::rgba32f, "rgba32f", false, false, 16},
    {Format::r8, "r8", false, false, 1},
    {Format::r16f, "r16f", false, false, 2},
    {Format::rg16f, "rg16f", false, false, 4},
    {Format::depth24, "depth24", true, false, 4},
    {Format::depth32f, "depth32f", true, false, 4},
    {Format::depth24_stencil8, "depth24-stencil8", true, true, 4},
    {Format::r32ui, "r32ui", false, false, 4, true},
}};

constexpr bool table_matches_enum() {
    for (std::size_t i = 0; i < kFormats.size(); ++i)
        if (static_cast<std::size_t>(kFormats[i].format) != i) return false;
    return true;
}
static_assert(table_matches_enum(), "kFormats rows must follow the Format enum order");

const FormatInfo& format_info(Format format) { return kFormats[static_cast<std::size_t>(format)]; }

}  // namespace

std::string_view format_name(Format format) { return format_info(format).name; }

std::optional<Format> parse_format(std::string_view name) {
    for (const auto& info : kFormats)
        if (info.name == name) return info.format;
    return std::nullopt;
}

std::vector<std::string> format_names() {
    std::vector<std::string> names;
    for (const auto& info : kFormats) names.emplace_back(info.name);
    return names;
}

bool is_depth(Format format) { return format_info(format).depth; }
bool has_stencil(Format format) { return format_info(format).stencil; }
bool is_integer(Format format) { return format_info(format).integer; }
int bytes_per_pixel(Format format) { return format_info(format).bytes; }

}  // namespace eclat
