#pragma once
#include <optional>
#include <string>
#include <vector>

namespace eclat {

// What the image shows: the full Phong sum or one component/input alone. The numeric values
// are the VIEW_* constants of shaders/include/interface.glsl.
enum class ViewMode { lit = 0, ambient = 1, diffuse = 2, specular = 3, normal = 4, uv = 5, base_color = 6 };

const std::vector<std::string>& view_mode_names();  // "lit", "ambient", ... "base-color"
std::optional<ViewMode> parse_view_mode(const std::string& name);
std::string view_mode_name(ViewMode mode);

}  // namespace eclat
