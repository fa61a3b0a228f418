#include "json_fields.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <imgui.h>

#include "core/json.hpp"

namespace eclat::editor {

namespace {

bool numeric_vector(const DocJson& v) {
    if (!v.is_array() || v.empty() || v.size() > 4) return false;
    return std::all_of(v.begin(), v.end(), [](const DocJson& x) { return x.is_number(); });
}

DocJson op(bool present, const std::string& pointer, DocJson value) {
    return DocJson{{"op", present ? "replace" : "add"}, {"path", pointer}, {"value", std::move(value)}};
}

DocJson number_json(double v) {
    // Whole numbers stay integers in the file ("segments": 64, not 64.0).
    if (std::abs(v) < 1e15 && std::floor(v) == v) return DocJson(static_cast<std::int64_t>(v));
    return DocJson(v);
}

void finish_item(Editor& editor) {
    if (ImGui::IsItemDeactivated()) editor.end_gesture();
}

void edit_leaf(Editor& editor, const std::string& key, const DocJson& v, const std::string& pointer) {
    ImGui::PushID(pointer.c_str());
    if (v.is_boolean()) {
        bool b = v.get<bool>();
        if (ImGui::Checkbox(key.c_str(), &b)) editor.edit(op(true, pointer, b));
        editor.note_widget("field:" + pointer);
    } else if (v.is_number()) {
        double d = v.get<double>();
        edit_number(editor, key.c_str(), pointer, d, true, 0.005 * std::max(1.0, std::abs(d)));
    } else if (numeric_vector(v)) {
        std::vector<double> values;
        for (const auto& x : v) values.push_back(x.get<double>());
        edit_vector(editor, key.c_str(), pointer, values, true, 0.01);
    } else if (v.is_string()) {
        char buffer[512];
        const std::string s = v.get<std::string>();
        std::snprintf(buffer, sizeof buffer, "%s", s.c_str());
        if (ImGui::InputText(key.c_str(), buffer, sizeof buffer, ImGuiInputTextFlags_EnterReturnsTrue) && s != buffer)
            editor.edit(op(true, pointer, std::string(buffer)));
    } else {
        ImGui::TextDisabled("%s: %s", key.c_str(), v.dump().substr(0, 60).c_str());
    }
    ImGui::PopID();
}

void edit_node(Editor& editor, const std::string& key, const DocJson& v, const std::string& pointer) {
    if ((v.is_object() || v.is_array()) && !numeric_vector(v)) {
        if (ImGui::TreeNodeEx(pointer.c_str(), ImGuiTreeNodeFlags_DefaultOpen, "%s", key.c_str())) {
            if (v.is_object())
                for (auto it = v.begin(); it != v.end(); ++it)
                    edit_node(editor, it.key(), it.value(), pointer + "/" + pointer_token(it.key()));
            else
                for (std::size_t i = 0; i < v.size(); ++i)
                    edit_node(editor, std::to_string(i), v[i], pointer + "/" + std::to_string(i));
            ImGui::TreePop();
        }
        return;
    }
    edit_leaf(editor, key, v, pointer);
}

}  // namespace

double tidy(double value) { return std::round(value * 10000.0) / 10000.0; }

bool edit_number(Editor& editor, const char* label, const std::string& pointer, double& value, bool present, double speed,
                 double min, double max) {
    const bool changed = ImGui::DragScalar(label, ImGuiDataType_Double, &value, static_cast<float>(speed),
                                           min < max ? &min : nullptr, min < max ? &max : nullptr, "%.3f");
    if (changed) editor.edit(op(present, pointer, number_json(value)), pointer);
    editor.note_widget("field:" + pointer);
    finish_item(editor);
    return changed;
}

bool edit_vector(Editor& editor, const char* label, const std::string& pointer, std::vector<double>& value, bool present,
                 double speed) {
    const bool changed = ImGui::DragScalarN(label, ImGuiDataType_Double, value.data(), static_cast<int>(value.size()),
                                            static_cast<float>(speed), nullptr, nullptr, "%.3f");
    if (changed) {
        DocJson array = DocJson::array();
        for (double d : value) array.push_back(number_json(d));
        editor.edit(op(present, pointer, std::move(array)), pointer);
    }
    finish_item(editor);
    return changed;
}

void edit_json_fields(Editor& editor, const DocJson& value, const std::string& pointer, const std::vector<std::string>& skip) {
    if (!value.is_object()) {
        edit_node(editor, pointer, value, pointer);
        return;
    }
    for (auto it = value.begin(); it != value.end(); ++it) {
        if (std::find(skip.begin(), skip.end(), it.key()) != skip.end()) continue;
        edit_node(editor, it.key(), it.value(), pointer + "/" + pointer_token(it.key()));
    }
}

}  // namespace eclat::editor
