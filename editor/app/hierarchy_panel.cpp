// Hierarchy: the world's entities as the scene placed them (top-level entities, their children,
// the nodes of each glTF placement and the entities of each prefab), the selection highlighted.
// A click selects that row: a document entity, or a node a glTF or prefab placement brought
// (whose inspector then edits the placement's overrides).
#include <string>

#include <imgui.h>

#include "core/transform.hpp"
#include "panels.hpp"

namespace eclat::editor {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string row_label(const World& world, Entity e, const std::string& doc_file) {
    const Name* name = world.try_get<Name>(e);
    std::string label = name && !name->value.empty() ? name->value : "(unnamed)";
    if (const SourceRef* ref = world.try_get<SourceRef>(e)) {
        if (ends_with(ref->file, ".gltf") || ends_with(ref->file, ".glb")) label += "  [glTF node]";
        else if (ref->file != doc_file) label += "  [prefab: " + std::filesystem::path(ref->file).filename().string() + "]";
    }
    if (world.has<MeshRenderer>(e)) label += "  mesh";
    if (world.has<Light>(e)) label += "  light";
    return label;
}

void draw_row(Editor& editor, const World& world, Entity e, const std::string& doc_file, int depth) {
    const Hierarchy* h = world.try_get<Hierarchy>(e);
    const bool leaf = !h || !h->first_child;
    std::optional<EntityRef> ref = editor.world().ref_of(e);
    const bool selected = ref && editor.selection() && *ref == *editor.selection();
    ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_SpanAvailWidth;
    if (leaf) flags |= ImGuiTreeNodeFlags_Leaf | ImGuiTreeNodeFlags_NoTreePushOnOpen;
    if (selected) flags |= ImGuiTreeNodeFlags_Selected;
    // Placements start open down to their first level of nodes; deep glTF trees stay folded.
    if (depth < 2) flags |= ImGuiTreeNodeFlags_DefaultOpen;
    const bool open = ImGui::TreeNodeEx(reinterpret_cast<void*>(static_cast<std::uintptr_t>(e.bits())), flags, "%s",
                                        row_label(world, e, doc_file).c_str());
    if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) editor.select_ref(ref);
    if (const Name* name = world.try_get<Name>(e); name && !name->value.empty()) editor.note_widget("row:" + name->value);
    if (open && !leaf) {
        for (Entity c = h->first_child; c; c = world.get<Hierarchy>(c).next_sibling)
            draw_row(editor, world, c, doc_file, depth + 1);
        ImGui::TreePop();
    }
}

}  // namespace

void draw_hierarchy_panel(Editor& editor) {
    if (begin_panel("Hierarchy", editor.layout().hierarchy)) {
        const World& world = editor.world().scene().world;
        const std::string doc_file = editor.doc().path().string();
        ImGui::TextDisabled("%s%s", editor.doc().path().filename().c_str(), editor.history().dirty() ? " *" : "");
        ImGui::Separator();
        world.view<SourceRef>().each([&](Entity e, const SourceRef&) {
            const Hierarchy* h = world.try_get<Hierarchy>(e);
            if (!h || !h->parent) draw_row(editor, world, e, doc_file, 0);
        });
    }
    ImGui::End();
}

}  // namespace eclat::editor
