// Pass graph: the passes of the renderer's compiled graph in execution order with what each
// reads and writes, its GPU time (GL timer queries, Renderer::pass_timings()) and a switch that
// rebuilds the graph with the pass on or off (--pass NAME=off); then the transient resources
// with their formats and lifetimes (first..last pass position).
#include <map>

#include <imgui.h>

#include "graph/formats.hpp"
#include "panels.hpp"

namespace eclat::editor {

namespace {

std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
    return out.empty() ? "-" : out;
}

}  // namespace

void draw_pass_graph_panel(Editor& editor) {
    if (begin_panel("Pass graph", editor.layout().pass_graph)) {
        Renderer& renderer = editor.world().renderer();
        const PassGraph& graph = renderer.graph();
        const CompiledPassGraph& compiled = renderer.compiled();
        std::map<std::string, double> ms;
        for (const auto& t : renderer.pass_timings()) ms[t.name] = t.gpu_ms;
        ImGui::TextDisabled("%s", editor.world().live().pipeline_path().filename().c_str());
        ImGui::SameLine();
        ImGui::Checkbox("GPU timings", &editor.gpu_timings);
        std::map<std::string, bool> switches = editor.world().live().pass_enabled();
        std::optional<std::string> toggled;
        const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingFixedFit;
        if (ImGui::BeginTable("passes", 5, flags)) {
            ImGui::TableSetupColumn("on");
            ImGui::TableSetupColumn("pass");
            ImGui::TableSetupColumn("GPU ms");
            ImGui::TableSetupColumn("reads");
            ImGui::TableSetupColumn("writes");
            ImGui::TableHeadersRow();
            auto row = [&](const PassDesc& pass, bool live) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                bool on = live;
                ImGui::PushID(pass.name.c_str());
                if (ImGui::Checkbox("##on", &on)) toggled = pass.name;
                editor.note_widget("pass:" + pass.name);
                ImGui::PopID();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(pass.name.c_str());
                ImGui::TableNextColumn();
                if (auto it = ms.find(pass.name); it != ms.end() && live) ImGui::Text("%.3f", it->second);
                else ImGui::TextDisabled("-");
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(joined(pass.read).c_str());
                ImGui::TableNextColumn();
                std::vector<std::string> writes = pass.color;
                if (!pass.depth.empty()) writes.push_back(pass.depth);
                ImGui::TextUnformatted(joined(writes).c_str());
            };
            for (int index : compiled.order) row(graph.passes[static_cast<std::size_t>(index)], true);
            for (const PassDesc& pass : graph.passes)
                if (std::find(compiled.disabled.begin(), compiled.disabled.end(), pass.name) != compiled.disabled.end() ||
                    std::find(compiled.culled.begin(), compiled.culled.end(), pass.name) != compiled.culled.end())
                    row(pass, false);
            ImGui::EndTable();
        }
        if (toggled) {
            const bool live = std::find(compiled.disabled.begin(), compiled.disabled.end(), *toggled) == compiled.disabled.end();
            switches[*toggled] = !live;
            ReloadResult r = editor.world().live().choose_pipeline(editor.world().live().pipeline_path(), switches);
            if (!r.ok) editor.report(r.error);
        }
        if (ImGui::TreeNode("resources and lifetimes")) {
            for (const ResourceLifetime& l : compiled.lifetimes) {
                const ResourceDesc& res = graph.resources[static_cast<std::size_t>(l.resource)];
                ImGui::Text("%-16s %-8s passes %d..%d", l.name.c_str(), std::string(format_name(res.format)).c_str(), l.first,
                            l.last);
            }
            ImGui::TreePop();
        }
    }
    ImGui::End();
}

}  // namespace eclat::editor
