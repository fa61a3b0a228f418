#pragma once
#include <optional>
#include <string>
#include <vector>

namespace eclat {

// What the image shows: the full Phong sum or one component/input alone. The numeric values
// are the VIEW_* constants of shaders/include/interface.glsl.
enum class ViewMode {
    lit = 0,
    ambient = 1,
    diffuse = 2,
    specular = 3,
    normal = 4,            // view-space shading normal (after normal or height mapping)
    uv = 5,
    base_color = 6,
    geometric_normal = 7,  // view-space normal of the rasterised triangle
    tangent = 8,
    bitangent = 9,
    ao = 10,
    height = 11,
    tbn = 12,              // lit, with per-vertex tangent/bitangent/normal lines on top
};

// Views that show data (vectors, coordinates, map values) rather than light: the output pass
// writes them unencoded, so a normal (0, 0, 1) reads back as (0.5, 0.5, 1.0).
bool is_data_view(ViewMode mode);

const std::vector<std::string>& view_mode_names();  // "lit", "ambient", ... "base-color"
std::optional<ViewMode> parse_view_mode(const std::string& name);
std::string view_mode_name(ViewMode mode);

}  // namespace eclat
