// Viewport: the scene's image (the renderer draws into a texture of exactly this rectangle's
// size, see viewport_target.hpp) with orbit (left drag), pan (right drag), zoom (wheel) and fly
// (W/A/S/D, Q/E down and up), a click picks; above it the toolbar: --view picker, map switches,
// displacement mode and the pass-graph picker over the pipelines folder.
#include <algorithm>
#include <cstdint>

#include <imgui.h>

#include "graph/view_mode.hpp"
#include "panels.hpp"
#include "scene/scene_loader.hpp"

namespace eclat::editor {

namespace fs = std::filesystem;

namespace {

// Pass graphs a user can pick: Éclat's own (scenes/pipelines/) and those next to the one in use.
std::vector<fs::path> pipeline_choices(const fs::path& current) {
    std::vector<fs::path> out;
    for (const fs::path& dir : {default_pipeline_path().parent_path(), current.parent_path()}) {
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(dir, ec))
            if (e.is_regular_file() && e.path().extension() == ".json") out.push_back(e.path().lexically_normal());
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

void toolbar(Editor& editor) {
    if (begin_panel("##toolbar", editor.layout().toolbar, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar)) {
        const ViewMode shown = editor.view_override.value_or(editor.world().settings().view);
        ImGui::SetNextItemWidth(110);
        if (ImGui::BeginCombo("view", std::string(view_mode_name(shown)).c_str())) {
            for (const std::string& name : view_mode_names())
                if (ImGui::Selectable(name.c_str(), name == view_mode_name(shown))) editor.command(ViewCommand{name});
            ImGui::EndCombo();
        }
        ImGui::SameLine();
        ImGui::Checkbox("AO", &editor.maps.occlusion);
        ImGui::SameLine();
        ImGui::Checkbox("normal", &editor.maps.normal);
        ImGui::SameLine();
        ImGui::Checkbox("height", &editor.maps.height);
        ImGui::SameLine();
        static const char* const kModes[] = {"scene's", "off", "vertex", "tessellated"};  // 1 + Displacement
        int mode = !editor.displacement_override ? 0 : 1 + static_cast<int>(*editor.displacement_override);
        ImGui::SetNextItemWidth(100);
        if (ImGui::Combo("displacement", &mode, kModes, 4))
            editor.displacement_override = mode == 0 ? std::nullopt : std::optional(static_cast<Displacement>(mode - 1));
        ImGui::SameLine();
        const fs::path current = editor.world().live().pipeline_path();
        ImGui::SetNextItemWidth(140);
        if (ImGui::BeginCombo("pass graph", current.filename().c_str())) {
            for (const fs::path& p : pipeline_choices(current))
                if (ImGui::Selectable(p.filename().c_str(), p == current)) {
                    ReloadResult r = editor.world().live().choose_pipeline(p, editor.world().live().pass_enabled());
                    if (!r.ok) editor.report(r.error);
                }
            ImGui::EndCombo();
        }
    }
    ImGui::End();
}

// Moves the camera along its own axes: W/S forward and back, A/D sideways, Q/E down and up.
bool fly(CameraSettings& camera, float seconds) {
    auto down = [](int key) { return ImGui::IsKeyDown(key); };
    glm::vec3 forward = camera.target - camera.position;
    const float distance = std::max(glm::length(forward), 1e-3f);
    forward /= distance;
    const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
    glm::vec3 move{0.0f};
    if (down('W')) move += forward;
    if (down('S')) move -= forward;
    if (down('D')) move += right;
    if (down('A')) move -= right;
    if (down('E')) move += camera.up;
    if (down('Q')) move -= camera.up;
    if (move == glm::vec3(0.0f)) return false;
    const glm::vec3 step = move * distance * std::min(seconds, 0.1f);
    camera.position += step;
    camera.target += step;
    return true;
}

}  // namespace

void draw_viewport_panel(Editor& editor, const InputState& input) {
    toolbar(editor);
    const PanelRect& rect = editor.layout().viewport;
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
    if (begin_panel("##viewport", rect,
                    ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
        const ImVec2 origin = ImGui::GetCursorScreenPos();
        const auto texture = static_cast<std::uintptr_t>(editor.world().target().texture());
        // GL's rows run bottom-up: v flipped.
        ImGui::Image(reinterpret_cast<ImTextureID>(texture),
                     ImVec2(static_cast<float>(rect.size.x), static_cast<float>(rect.size.y)), ImVec2(0, 1), ImVec2(1, 0));
        const bool hovered = ImGui::IsItemHovered();
        ImGuiIO& io = ImGui::GetIO();
        // A click (press and release without dragging) picks; a drag turns the camera.
        if (hovered && ImGui::IsMouseReleased(ImGuiMouseButton_Left) && io.MouseDragMaxDistanceSqr[0] < 9.0f) {
            const glm::ivec2 pixel{static_cast<int>(io.MousePos.x - origin.x), static_cast<int>(io.MousePos.y - origin.y)};
            editor.pick(pixel);
        }
        static bool dragging = false;  // a drag that began on the image goes on outside it
        const bool any_button = input.left_button || input.right_button || input.middle_button;
        if (!any_button) dragging = false;
        else if (hovered && (ImGui::IsMouseClicked(0) || ImGui::IsMouseClicked(1) || ImGui::IsMouseClicked(2))) dragging = true;
        if (editor.camera_input()) {
            InputState own = input;
            if (!dragging) own.left_button = own.right_button = own.middle_button = false;
            if (!hovered) own.scroll = 0.0;
            CameraSettings camera = editor.world().scene().camera;
            editor.orbit().update(own, rect.size, camera);
            bool moved = editor.orbit().moved();
            // Ctrl+S is a save, not a step back: fly keys count only without Ctrl (or Alt).
            if (hovered && !io.KeyCtrl && !io.KeyAlt && !io.WantTextInput && fly(camera, io.DeltaTime)) {
                editor.orbit() = cli::OrbitCamera(camera);
                moved = true;
            }
            if (moved) editor.user_camera = camera;
        }
    }
    ImGui::End();
    ImGui::PopStyleVar(2);
}

}  // namespace eclat::editor
