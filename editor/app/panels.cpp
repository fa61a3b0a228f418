#include "panels.hpp"

#include <imgui.h>

namespace eclat::editor {

bool begin_panel(const char* title, const PanelRect& rect, int extra_flags) {
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(rect.pos.x), static_cast<float>(rect.pos.y)), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(static_cast<float>(rect.size.x), static_cast<float>(rect.size.y)), ImGuiCond_Always);
    return ImGui::Begin(title, nullptr,
                        ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                            ImGuiWindowFlags_NoSavedSettings | extra_flags);
}

void draw_panels(Editor& editor, const InputState& input) {
    // Ctrl+Z / Ctrl+Y (and Ctrl+Shift+Z) / Ctrl+S, unless a text field has the keyboard.
    ImGuiIO& io = ImGui::GetIO();
    if (io.KeyCtrl && !io.WantTextInput) {
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z), false)) {
            if (io.KeyShift) editor.command(RedoCommand{});
            else editor.command(UndoCommand{});
        }
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Y), false)) editor.command(RedoCommand{});
        if (ImGui::IsKeyPressed('S', false)) editor.command(SaveCommand{});
    }
    draw_viewport_panel(editor, input);
    draw_hierarchy_panel(editor);
    draw_asset_panel(editor);
    draw_inspector_panel(editor);
    draw_pass_graph_panel(editor);
    draw_error_panel(editor);
}

}  // namespace eclat::editor
