// Inspector: the selected entity's values (transform, light, mesh, overrides of a glTF or prefab
// placement) as drag fields — or, for a selected node of a placement, its effective values with
// the overrides applied (node_inspector.cpp) — its material's parameters from the engine's parameter table
// (Phong k_a/k_d/k_s/shininess, map strengths, colours, displacement: absent keys show their
// defaults and are added on the first change), and the scene's camera and ambient light.
#include <string>

#include <imgui.h>

#include "assets/material_params.hpp"
#include "core/json.hpp"
#include "inspector_fields.hpp"
#include "json_fields.hpp"
#include "panels.hpp"

namespace eclat::editor {

namespace {

const DocJson* at(const DocJson& root, const std::string& pointer) {
    try {
        const DocJson::json_pointer p(pointer);
        return root.contains(p) ? &root.at(p) : nullptr;
    } catch (const std::exception&) {
        return nullptr;
    }
}

// The value `row` has in the material object `material` (nullptr when it does not say).
const DocJson* param_value(const DocJson& material, const MaterialParam& row) {
    const DocJson* group = row.scene_group.empty() ? &material : nullptr;
    if (!group && material.contains(std::string(row.scene_group))) group = &material[std::string(row.scene_group)];
    if (!group || !group->is_object() || !group->contains(std::string(row.scene_key))) return nullptr;
    return &(*group)[std::string(row.scene_key)];
}

// The pointer `row` writes in the material at `base` (also the name its field goes by in scripts).
std::string param_pointer(const std::string& base, const MaterialParam& row) {
    const std::string key(row.scene_key), group(row.scene_group);
    return (group.empty() ? base : base + "/" + pointer_token(group)) + "/" + pointer_token(key);
}

// Writes `value` for `row`: replace, add the key, or add its group object with the key in it —
// decided on the document as it is once a continuing drag's earlier step came off (the step that
// added the key is undone first, so the next value adds it again instead of replacing a key that
// is no longer there).
void write_param(Editor& editor, const std::string& base, const MaterialParam& row, DocJson value, bool drag) {
    const std::string key(row.scene_key), group(row.scene_group);
    const std::string group_pointer = group.empty() ? base : base + "/" + pointer_token(group);
    const std::string pointer = group_pointer + "/" + pointer_token(key);
    auto make = [=](const DocJson& root) {
        const DocJson* material = at(root, base);
        if (!material || !material->is_object()) throw Error(base + " is not in the document any more");
        DocJson op;
        if (param_value(*material, row)) op = {{"op", "replace"}, {"path", pointer}, {"value", value}};
        else if (group.empty() || material->contains(group)) op = {{"op", "add"}, {"path", pointer}, {"value", value}};
        else op = {{"op", "add"}, {"path", group_pointer}, {"value", DocJson{{key, value}}}};
        return DocJson::array({op});
    };
    editor.edit_built(make, drag ? pointer : std::string{});
}

DocJson colour_json(const float* c, int n) {
    DocJson a = DocJson::array();
    for (int i = 0; i < n; ++i) a.push_back(tidy(c[i]));
    return a;
}

}  // namespace

void material_fields(Editor& editor, const std::string& name) {
    const std::string base = "/materials/" + pointer_token(name);
    const DocJson* found = at(editor.doc().value(), base);
    if (!found || !found->is_object()) {
        ImGui::TextWrapped("Material '%s' is not defined in this file (an include, a prefab or a glTF file): edit it there.",
                           name.c_str());
        return;
    }
    const DocJson material = *found;  // a copy: an edit changes the document under the fields
    for (const MaterialParam& row : material_params()) {
        if (row.scene_key.empty()) continue;
        ImGui::PushID(row.scene_key.data(), row.scene_key.data() + row.scene_key.size());
        const DocJson* v = param_value(material, row);
        const std::string label(row.name);
        switch (row.type) {
            case ParamType::number: {
                double d = v && v->is_number() ? v->get<double>() : std::get<float>(row.fallback);
                if (ImGui::DragScalar(label.c_str(), ImGuiDataType_Double, &d, 0.005f, &row.min, &row.max, "%.3f"))
                    write_param(editor, base, row, d, true);
                editor.note_widget("field:" + param_pointer(base, row));
                if (ImGui::IsItemDeactivated()) editor.end_gesture();
                break;
            }
            case ParamType::boolean: {
                bool b = v && v->is_boolean() ? v->get<bool>() : std::get<bool>(row.fallback);
                if (ImGui::Checkbox(label.c_str(), &b)) write_param(editor, base, row, b, false);
                editor.note_widget("field:" + param_pointer(base, row));
                break;
            }
            case ParamType::rgb:
            case ParamType::rgba: {
                const int n = row.type == ParamType::rgb ? 3 : 4;
                float c[4] = {1, 1, 1, 1};
                if (n == 3) {
                    glm::vec3 f = std::get<glm::vec3>(row.fallback);
                    c[0] = f.x, c[1] = f.y, c[2] = f.z;
                } else {
                    glm::vec4 f = std::get<glm::vec4>(row.fallback);
                    c[0] = f.x, c[1] = f.y, c[2] = f.z, c[3] = f.w;
                }
                if (v && v->is_array() && static_cast<int>(v->size()) == n)
                    for (int i = 0; i < n; ++i) c[i] = (*v)[i].is_number() ? (*v)[i].get<float>() : c[i];
                const bool changed = n == 3 ? ImGui::ColorEdit3(label.c_str(), c) : ImGui::ColorEdit4(label.c_str(), c);
                if (changed) write_param(editor, base, row, colour_json(c, n), true);
                if (ImGui::IsItemDeactivated()) editor.end_gesture();
                break;
            }
            case ParamType::choice: {
                std::vector<std::string> names = choice_names(row);
                std::string current = v && v->is_string() ? v->get<std::string>() : std::string("(default)");
                if (ImGui::BeginCombo(label.c_str(), current.c_str())) {
                    for (const std::string& n : names)
                        if (ImGui::Selectable(n.c_str(), n == current)) write_param(editor, base, row, n, false);
                    ImGui::EndCombo();
                }
                break;
            }
        }
        ImGui::PopID();
    }
    // Texture paths and anything else the table does not list.
    if (ImGui::TreeNode("other keys")) {
        edit_json_fields(editor, material, base, {"phong"});
        ImGui::TreePop();
    }
}

namespace {

void entity_fields(Editor& editor, const EntityRef& ref) {
    const DocJson* found = at(editor.doc().value(), ref.pointer);
    if (!found || !found->is_object()) {
        ImGui::TextDisabled("%s is not in the document any more", ref.pointer.c_str());
        return;
    }
    const DocJson entity = *found;
    ImGui::Text("%s", entity.value("name", std::string("(unnamed)")).c_str());
    ImGui::TextDisabled("%s", ref.pointer.c_str());
    if (!entity.contains("transform") && ImGui::Button("Add transform"))
        editor.edit({{"op", "add"}, {"path", ref.pointer + "/transform"}, {"value", {{"translation", {0, 0, 0}}}}});
    if (entity.contains("gltf") && !entity.contains("overrides") && ImGui::Button("Add overrides"))
        editor.edit({{"op", "add"}, {"path", ref.pointer + "/overrides"}, {"value", DocJson::object()}});
    edit_json_fields(editor, entity, ref.pointer, {"children"});
    if (entity.contains("material") && entity["material"].is_string()) {
        ImGui::Separator();
        const std::string name = entity["material"].get<std::string>();
        if (ImGui::CollapsingHeader(("Material " + name).c_str(), ImGuiTreeNodeFlags_DefaultOpen)) material_fields(editor, name);
    }
}

}  // namespace

void draw_inspector_panel(Editor& editor) {
    if (begin_panel("Inspector", editor.layout().inspector)) {
        if (editor.selection()) {
            const EntityRef& ref = *editor.selection();
            if (!ref.node.empty()) {
                if (ImGui::CollapsingHeader("Node", ImGuiTreeNodeFlags_DefaultOpen)) node_fields(editor, ref);
            } else if (ImGui::CollapsingHeader("Entity", ImGuiTreeNodeFlags_DefaultOpen)) {
                entity_fields(editor, ref);
            }
        } else {
            ImGui::TextDisabled("Click an entity in the viewport or the hierarchy.");
        }
        const DocJson& root = editor.doc().value();
        for (const char* key : {"camera", "ambient"}) {
            if (!root.contains(key)) continue;
            const DocJson copy = root[key];
            std::string title(key);
            title[0] = static_cast<char>(title[0] - 'a' + 'A');
            if (ImGui::CollapsingHeader(title.c_str())) edit_json_fields(editor, copy, std::string("/") + key);
        }
    }
    ImGui::End();
}

}  // namespace eclat::editor
