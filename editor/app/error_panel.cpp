// Errors: every failed edit, reload, save or frame as the CLI would print it (file:line:col and
// the JSON pointer), newest last; and, when the scene file changed on disk while the editor has
// unsaved changes, the choice between the disk's version and ours.
#include <imgui.h>

#include "panels.hpp"

namespace eclat::editor {

void draw_error_panel(Editor& editor) {
    if (begin_panel("Errors", editor.layout().errors)) {
        if (editor.disk_conflict()) {
            ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "%s changed on disk.", editor.doc().path().filename().c_str());
            if (ImGui::Button("Reload")) editor.resolve_disk_conflict(true);
            editor.note_widget("reload");
            ImGui::SameLine();
            if (ImGui::Button("Keep mine")) editor.resolve_disk_conflict(false);
            editor.note_widget("keep-mine");
            ImGui::Separator();
        }
        if (editor.errors().empty()) ImGui::TextDisabled("No errors.");
        else if (ImGui::SmallButton("Clear")) editor.clear_errors();
        for (const ErrorLine& line : editor.errors()) {
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
            ImGui::TextWrapped("%s", line.text.c_str());
            ImGui::PopStyleColor();
        }
        if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 1.0f) ImGui::SetScrollHereY(1.0f);
    }
    ImGui::End();
}

}  // namespace eclat::editor
