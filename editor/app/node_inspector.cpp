// The inspector of one node a glTF or prefab placement brought. What it shows is the world's
// (the loader applied the overrides: the glTF's or prefab's values, then the placement's), what
// it writes is the placement's "overrides" in the document (editor/core/override_patch.hpp):
// the node's transform, visibility and material by node path, and the material's parameters
// by material name, each an undoable patch that adds the missing parent objects.
#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include <imgui.h>

#include "assets/material_params.hpp"
#include "core/json.hpp"
#include "core/transform.hpp"
#include "editor/core/override_patch.hpp"
#include "inspector_fields.hpp"
#include "json_fields.hpp"
#include "scene/node_paths.hpp"
#include "scene/placement_nodes.hpp"

namespace eclat::editor {

namespace {

const ImVec4 kOverriddenFrame{0.45f, 0.3f, 0.05f, 1.0f};  // amber: this field is an override

std::vector<std::string> joined(std::vector<std::string> keys, const std::vector<std::string>& more) {
    keys.insert(keys.end(), more.begin(), more.end());
    return keys;
}

std::string pointer_of(const std::string& base, const std::vector<std::string>& keys) {
    std::string p = base;
    for (const std::string& k : keys) p += "/" + pointer_token(k);
    return p;
}

// One overridable value of the placement at `ref.pointer` + `keys`. Its field is drawn between
// begin() and end(): an overridden one gets an amber frame and a "revert" button in front that
// removes the override (with the objects it leaves empty). Widgets: field:POINTER, revert:POINTER.
struct OverrideSlot {
    Editor& editor;
    std::string base;
    std::vector<std::string> keys;

    std::string pointer() const { return pointer_of(base, keys); }
    bool overridden() const { return value_at(editor.doc().value(), base, keys) != nullptr; }
    void write(DocJson value, bool drag) const {
        const std::string b = base;
        const std::vector<std::string> k = keys;
        editor.edit_built([b, k, value](const DocJson& root) { return set_value_patch(root, b, k, value); },
                          drag ? pointer() : std::string{});
    }
    bool begin() const {
        const bool over = overridden();
        ImGui::PushID(pointer().c_str());
        if (over) {
            const float start = ImGui::GetCursorPosX();
            if (ImGui::SmallButton("revert")) {
                const std::string b = base;
                const std::vector<std::string> k = keys;
                editor.edit_built([b, k](const DocJson& root) { return remove_value_patch(root, b, k); });
            }
            editor.note_widget("revert:" + pointer());
            ImGui::SameLine();
            ImGui::SetNextItemWidth(std::max(40.0f, ImGui::CalcItemWidth() - (ImGui::GetCursorPosX() - start)));
            ImGui::PushStyleColor(ImGuiCol_FrameBg, kOverriddenFrame);
        }
        return over;
    }
    // Right after the field's widget: its name for scripts, the end of a drag.
    void end(bool over) const {
        editor.note_widget("field:" + pointer());
        if (ImGui::IsItemDeactivated()) editor.end_gesture();
        if (over) ImGui::PopStyleColor();
        ImGui::PopID();
    }
};

DocJson numbers(const double* v, int n) {
    DocJson a = DocJson::array();
    for (int i = 0; i < n; ++i) a.push_back(tidy(v[i]));
    return a;
}

// A vector field showing `shown` (the effective value), writing the override when dragged.
void vector_field(const OverrideSlot& slot, const char* label, std::vector<double> shown, float speed) {
    const int n = static_cast<int>(shown.size());
    const bool over = slot.begin();
    if (ImGui::DragScalarN(label, ImGuiDataType_Double, shown.data(), n, speed, nullptr, nullptr, "%.3f"))
        slot.write(numbers(shown.data(), n), true);
    slot.end(over);
}

// The values an override gives win over the world's while a drag's rebuild is a frame behind.
std::vector<double> given_or(const DocJson* given, std::vector<double> world) {
    if (!given || !given->is_array() || given->size() != world.size()) return world;
    for (std::size_t i = 0; i < world.size(); ++i)
        if ((*given)[i].is_number()) world[i] = (*given)[i].get<double>();
    return world;
}

void transform_fields(Editor& editor, const EntityRef& ref, const std::vector<std::string>& node_keys, const Transform& t) {
    const DocJson& root = editor.doc().value();
    auto slot = [&](const char* key) { return OverrideSlot{editor, ref.pointer, joined(node_keys, {"transform", key})}; };
    auto given = [&](const char* key) { return value_at(root, ref.pointer, joined(node_keys, {"transform", key})); };
    vector_field(slot("translation"), "translation",
                 given_or(given("translation"), {t.translation.x, t.translation.y, t.translation.z}), 0.01f);
    if (given("rotationEuler")) {  // the override's own spelling (degrees) stays the one edited
        vector_field(slot("rotationEuler"), "rotation (degrees)", given_or(given("rotationEuler"), {0, 0, 0}), 0.5f);
    } else {
        vector_field(slot("rotation"), "rotation (x y z w)",
                     given_or(given("rotation"), {t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w}), 0.005f);
    }
    vector_field(slot("scale"), "scale", given_or(given("scale"), {t.scale.x, t.scale.y, t.scale.z}), 0.01f);
}

// The entity carrying the node's mesh: the node, or its first primitive's entity.
const MeshRenderer* node_mesh(const World& world, Entity node) {
    if (const MeshRenderer* r = world.try_get<MeshRenderer>(node)) return r;
    for (Entity c : children_of(world, node)) {
        const SourceRef* s = world.try_get<SourceRef>(c);
        if (s && s->pointer.empty())
            if (const MeshRenderer* r = world.try_get<MeshRenderer>(c)) return r;
    }
    return nullptr;
}

DocJson param_json(const MaterialParam& row, const ParamValue& v) {
    switch (row.type) {
        case ParamType::number: return tidy(std::get<float>(v));
        case ParamType::boolean: return std::get<bool>(v);
        case ParamType::rgb: {
            const glm::vec3 c = std::get<glm::vec3>(v);
            return DocJson::array({tidy(c.x), tidy(c.y), tidy(c.z)});
        }
        case ParamType::rgba: {
            const glm::vec4 c = std::get<glm::vec4>(v);
            return DocJson::array({tidy(c.x), tidy(c.y), tidy(c.z), tidy(c.w)});
        }
        case ParamType::choice:
            for (const ParamChoice& c : row.choices)
                if (c.value == std::get<int>(v)) return std::string(c.name);
            return nullptr;
    }
    return nullptr;
}

// The placed material `name` (the glTF's or the prefab's), as the world holds it for this
// placement, each parameter written to …/overrides/materials/<name>/[group/]key.
void placed_material_fields(Editor& editor, const EntityRef& ref, const std::string& name, const Material& shown) {
    const std::vector<std::string> material_keys = material_override_keys(name);
    for (const MaterialParam& row : material_params()) {
        if (row.scene_key.empty()) continue;
        std::vector<std::string> keys = material_keys;
        if (!row.scene_group.empty()) keys.emplace_back(row.scene_group);
        keys.emplace_back(row.scene_key);
        const OverrideSlot slot{editor, ref.pointer, keys};
        const DocJson* given = value_at(editor.doc().value(), ref.pointer, keys);
        ParamValue value = row.get(shown);
        if (given) check_param(row, *given, value);  // a value the world has not caught up with yet
        const std::string label(row.name);
        const bool over = slot.begin();
        switch (row.type) {
            case ParamType::number: {
                double d = std::get<float>(value);
                if (ImGui::DragScalar(label.c_str(), ImGuiDataType_Double, &d, 0.005f, &row.min, &row.max, "%.3f"))
                    slot.write(tidy(d), true);
                break;
            }
            case ParamType::boolean: {
                bool b = std::get<bool>(value);
                if (ImGui::Checkbox(label.c_str(), &b)) slot.write(b, false);
                break;
            }
            case ParamType::rgb: {
                glm::vec3 c = std::get<glm::vec3>(value);
                if (ImGui::ColorEdit3(label.c_str(), &c.x)) slot.write(param_json(row, c), true);
                break;
            }
            case ParamType::rgba: {
                glm::vec4 c = std::get<glm::vec4>(value);
                if (ImGui::ColorEdit4(label.c_str(), &c.x)) slot.write(param_json(row, c), true);
                break;
            }
            case ParamType::choice: {
                const DocJson current = param_json(row, value);
                const std::string shown_name = current.is_string() ? current.get<std::string>() : std::string("?");
                if (ImGui::BeginCombo(label.c_str(), shown_name.c_str())) {
                    for (const ParamChoice& c : row.choices)
                        if (ImGui::Selectable(std::string(c.name).c_str(), c.name == shown_name))
                            slot.write(std::string(c.name), false);
                    ImGui::EndCombo();
                }
                break;
            }
        }
        slot.end(over);
    }
}

// The loader's fallbacks (a prefab mesh without "material", a glTF primitive without one): no
// override can name them (scene_materials.cpp, gltf_instance.cpp).
bool is_default_material(const std::string& name) {
    const std::string tail = " (default material)";
    return name.empty() || name == "(default)" ||
           (name.size() > tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0);
}

void material_section(Editor& editor, const EntityRef& ref, const std::vector<std::string>& node_keys, Entity node) {
    const Scene& scene = editor.world().scene();
    const World& world = scene.world;
    const MeshRenderer* mesh = node_mesh(world, node);
    if (!mesh || mesh->material >= scene.materials.size()) {
        ImGui::TextDisabled("no mesh: no material to show");
        return;
    }
    const Material& material = scene.materials[mesh->material];
    const DocJson& root = editor.doc().value();
    // The choices: this file's materials, then those the placement's nodes use.
    std::vector<std::string> names;
    if (root.contains("materials") && root["materials"].is_object())
        for (const auto& [n, _] : root["materials"].items()) names.push_back(n);
    const Entity placement = editor.world().find(EntityRef{ref.file, ref.pointer, ""});
    for (Entity e : subtree(world, placement))
        if (const MeshRenderer* r = world.try_get<MeshRenderer>(e); r && r->material < scene.materials.size())
            if (std::find(names.begin(), names.end(), scene.materials[r->material].name) == names.end())
                names.push_back(scene.materials[r->material].name);
    const OverrideSlot slot{editor, ref.pointer, joined(node_keys, {"material"})};
    const DocJson* given = value_at(root, ref.pointer, slot.keys);
    const std::string current = given && given->is_string() ? given->get<std::string>() : material.name;
    const bool over = slot.begin();
    if (ImGui::BeginCombo("material", current.c_str())) {
        for (const std::string& n : names)
            if (ImGui::Selectable(n.c_str(), n == current) && n != current) slot.write(n, false);
        ImGui::EndCombo();
    }
    slot.end(over);
    // A material of this file is edited where it is defined; the placement's own through its
    // overrides (the loader looks a node's material up in this file first, then the placement).
    const bool scene_material = given && root.contains("materials") && root["materials"].contains(current);
    if (ImGui::CollapsingHeader(("Material " + current + (scene_material ? "" : " (placement override)")).c_str(),
                                ImGuiTreeNodeFlags_DefaultOpen)) {
        if (scene_material) material_fields(editor, current);
        else if (is_default_material(material.name))
            ImGui::TextWrapped("The default material has no name to override: choose a material above.");
        else placed_material_fields(editor, ref, material.name, material);
    }
}

}  // namespace

void node_fields(Editor& editor, const EntityRef& ref) {
    const World& world = editor.world().scene().world;
    const Entity node = editor.world().find(ref);
    const DocJson& root = editor.doc().value();
    const DocJson* placement = value_at(root, ref.pointer, {});
    if (!node || !placement) {
        ImGui::TextDisabled("node '%s' of %s is not in the world any more", ref.node.c_str(), ref.pointer.c_str());
        return;
    }
    const Name* name = world.try_get<Name>(node);
    ImGui::Text("%s", name ? name->value.c_str() : "(unnamed)");
    const std::string placed = placement->contains("gltf") ? "glTF" : "prefab";
    ImGui::TextDisabled("%s node '%s' of %s", placed.c_str(), ref.node.c_str(), placement->value("name", ref.pointer).c_str());
    const std::vector<std::string> node_keys = node_override_keys(ref.node);
    ImGui::TextDisabled("overrides: %s", pointer_of(ref.pointer, node_keys).c_str());
    ImGui::TextDisabled("amber fields are overrides (revert removes one)");
    if (ImGui::CollapsingHeader("Transform", ImGuiTreeNodeFlags_DefaultOpen))
        if (const Transform* t = world.try_get<Transform>(node)) transform_fields(editor, ref, node_keys, *t);
    const OverrideSlot visible{editor, ref.pointer, joined(node_keys, {"visible"})};
    const DocJson* given = value_at(root, ref.pointer, visible.keys);
    bool shown = !given || !given->is_boolean() || given->get<bool>();
    const bool over = visible.begin();
    if (ImGui::Checkbox("visible", &shown)) visible.write(shown, false);
    visible.end(over);
    material_section(editor, ref, node_keys, node);
}

}  // namespace eclat::editor
