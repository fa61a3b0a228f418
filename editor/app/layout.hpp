#pragma once
// Where each panel of the editor window sits: fixed fractions of the window, recomputed every
// frame, so a scripted screenshot has the same layout at the same --size (Dear ImGui 1.86 has
// no docking). The window tests read the same rectangles to know which pixels are which panel.
#include <algorithm>

#include <glm/vec2.hpp>

namespace eclat::editor {

struct PanelRect {
    glm::ivec2 pos{0};   // top-left, window pixels
    glm::ivec2 size{0};
    bool contains(glm::ivec2 p) const { return p.x >= pos.x && p.y >= pos.y && p.x < pos.x + size.x && p.y < pos.y + size.y; }
};

struct Layout {
    PanelRect hierarchy;   // left, top
    PanelRect assets;      // left, bottom
    PanelRect toolbar;     // centre, above the viewport: view, maps, displacement, pass graph
    PanelRect viewport;    // centre: the scene's image, exactly the renderer's output size
    PanelRect inspector;   // right
    PanelRect pass_graph;  // below the viewport, left half
    PanelRect errors;      // below the viewport, right half
};

inline constexpr int kToolbarHeight = 30;

inline Layout editor_layout(glm::ivec2 window) {
    const int left = std::max(1, window.x * 22 / 100);
    const int right = std::max(1, window.x * 26 / 100);
    const int bottom = std::max(1, window.y * 28 / 100);
    const int centre = std::max(1, window.x - left - right);
    const int top = std::max(1, window.y - bottom);
    const int hierarchy_h = std::max(1, window.y * 62 / 100);
    Layout l;
    l.hierarchy = {{0, 0}, {left, hierarchy_h}};
    l.assets = {{0, hierarchy_h}, {left, std::max(1, window.y - hierarchy_h)}};
    const int toolbar_h = std::min(kToolbarHeight, top / 2);
    l.toolbar = {{left, 0}, {centre, toolbar_h}};
    l.viewport = {{left, toolbar_h}, {centre, std::max(1, top - toolbar_h)}};
    l.inspector = {{left + centre, 0}, {right, window.y}};
    l.pass_graph = {{left, top}, {centre / 2, bottom}};
    l.errors = {{left + centre / 2, top}, {centre - centre / 2, bottom}};
    return l;
}

}  // namespace eclat::editor
