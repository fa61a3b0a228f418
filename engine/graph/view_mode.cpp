#include "graph/view_mode.hpp"

namespace eclat {

const std::vector<std::string>& view_mode_names() {
    static const std::vector<std::string> names = {"lit",        "ambient",          "diffuse", "specular",  "normal", "uv",
                                                   "base-color", "geometric-normal", "tangent", "bitangent", "ao",     "height",
                                                   "tbn"};
    return names;
}

std::optional<ViewMode> parse_view_mode(const std::string& name) {
    const auto& names = view_mode_names();
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return static_cast<ViewMode>(i);
    return std::nullopt;
}

bool is_data_view(ViewMode mode) {
    switch (mode) {
        case ViewMode::normal:
        case ViewMode::uv:
        case ViewMode::geometric_normal:
        case ViewMode::tangent:
        case ViewMode::bitangent:
        case ViewMode::ao:
        case ViewMode::height: return true;
        default: return false;
    }
}

std::string view_mode_name(ViewMode mode) { return view_mode_names().at(static_cast<std::size_t>(mode)); }

}  // namespace eclat
