#pragma once
// Texture formats a pipeline may declare. Pure data (no GL): the renderer maps each one to a GL
// internal format; the graph compiler only needs to know colour vs depth and sizes.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace eclat {

enum class Format {
    rgba8,
    srgba8,
    rgba16f,
    rgba32f,
    r8,
    r16f,
    rg16f,
    depth24,
    depth32f,
    depth24_stencil8,
    r32ui,  // unsigned integers (the editor's entity IDs): cleared and written as integers, never filtered
};

// The name used in pipeline JSON ("depth24-stencil8").
std::string_view format_name(Format format);
std::optional<Format> parse_format(std::string_view name);
// Every name, in declaration order (for "did you mean" and "expected one of").
std::vector<std::string> format_names();

bool is_depth(Format format);
bool has_stencil(Format format);
// Unsigned-integer colour formats: a shader writes them through a `uint` output and GL clears
// them with glClearBufferuiv (glClear leaves them undefined).
bool is_integer(Format format);
// Storage per texel as GPUs allocate it (depth24 is padded to 4 bytes).
int bytes_per_pixel(Format format);

}  // namespace eclat
