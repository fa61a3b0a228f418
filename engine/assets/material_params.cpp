#include "assets/material_params.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace eclat {

namespace {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

constexpr ParamChoice kDisplacementChoices[] = {
    {"vertex", static_cast<int>(Displacement::vertex)},
    {"tessellated", static_cast<int>(Displacement::tessellated)},
    {"off", static_cast<int>(Displacement::off)},
};
// glTF's own spelling (the only door that sets the alpha mode).
constexpr ParamChoice kAlphaModeChoices[] = {
    {"OPAQUE", static_cast<int>(AlphaMode::opaque)},
    {"MASK", static_cast<int>(AlphaMode::mask)},
    {"BLEND", static_cast<int>(AlphaMode::blend)},
};

// Reads and writes one Material member as a ParamValue. Captureless lambdas, so they decay to
// the row's plain function pointers.
#define ECLAT_PARAM_FIELD(type, member)                                                             \
    [](const Material& m) -> ParamValue { return ParamValue(std::in_place_type<type>, m.member); }, \
        [](Material& m, const ParamValue& v) { m.member = std::get<type>(v); }
#define ECLAT_PARAM_ENUM(enum_type, member)                                                                          \
    [](const Material& m) -> ParamValue { return ParamValue(std::in_place_type<int>, static_cast<int>(m.member)); }, \
        [](Material& m, const ParamValue& v) { m.member = static_cast<enum_type>(std::get<int>(v)); }

// One row per parameter, one line per row: clang-format would spread each over 15 lines.
// clang-format off
const MaterialParam kRows[] = {
    {"base colour", ParamType::rgba, "", "baseColor", false, "", "", "pbrMetallicRoughness.baseColorFactor",
     -kUnbounded, kUnbounded, glm::vec4(1.0f), {}, "base_color", "u_base_color_factor",
     ECLAT_PARAM_FIELD(glm::vec4, base_color)},
    // A scene material with only an emissiveTexture defaults to white instead (it glows as painted).
    {"emission", ParamType::rgb, "", "emissive", false, "", "", "emissiveFactor × KHR_materials_emissive_strength",
     -kUnbounded, kUnbounded, glm::vec3(0.0f), {}, "emissive", "u_emissive.rgb", ECLAT_PARAM_FIELD(glm::vec3, emissive)},
    {"ambient coefficient", ParamType::number, "phong", "ka", true, "", "ka", "(metallic/roughness mapping)", 0.0, 1e3,
     0.1f, {}, "phong.ka", "u_phong.x", ECLAT_PARAM_FIELD(float, phong.ka)},
    {"diffuse coefficient", ParamType::number, "phong", "kd", true, "", "kd", "(metallic/roughness mapping)", 0.0, 1e3,
     0.9f, {}, "phong.kd", "u_phong.y", ECLAT_PARAM_FIELD(float, phong.kd)},
    {"specular coefficient", ParamType::number, "phong", "ks", true, "", "ks", "(metallic/roughness mapping)", 0.0, 1e3,
     0.5f, {}, "phong.ks", "u_phong.z", ECLAT_PARAM_FIELD(float, phong.ks)},
    {"shininess", ParamType::number, "phong", "shininess", true, "", "shininess", "(metallic/roughness mapping)", 0.0,
     1e4, 32.0f, {}, "phong.shininess", "u_phong.w", ECLAT_PARAM_FIELD(float, phong.shininess)},
    {"occlusion strength", ParamType::number, "", "occlusionStrength", true, "", "", "occlusionTexture.strength", 0.0,
     1.0, 1.0f, {}, "occlusion_strength", "u_map_params.x", ECLAT_PARAM_FIELD(float, occlusion_strength)},
    {"normal scale", ParamType::number, "", "normalScale", true, "", "", "normalTexture.scale", -100.0, 100.0, 1.0f, {},
     "normal_scale", "u_map_params.y", ECLAT_PARAM_FIELD(float, normal_scale)},
    {"height scale", ParamType::number, "", "heightScale", true, "scale", "height_scale", "", -1e3, 1e3, 0.2f, {},
     "height_scale", "u_map_params.z", ECLAT_PARAM_FIELD(float, height_scale)},
    {"height offset", ParamType::number, "", "heightOffset", true, "offset", "height_offset", "", -1e3, 1e3, 0.0f, {},
     "height_offset", "u_map_params.w", ECLAT_PARAM_FIELD(float, height_offset)},
    // The scene-wide "displacement" and --displacement override it; no height map turns it off.
    {"displacement", ParamType::choice, "", "displacement", true, "", "", "", 0.0, 0.0,
     ParamValue(std::in_place_type<int>, static_cast<int>(Displacement::vertex)), kDisplacementChoices, "displacement",
     "u_mode.x", ECLAT_PARAM_ENUM(Displacement, displacement)},
    {"alpha mode", ParamType::choice, "", "", false, "", "", "alphaMode", 0.0, 0.0,
     ParamValue(std::in_place_type<int>, static_cast<int>(AlphaMode::opaque)), kAlphaModeChoices, "alpha_mode",
     "u_mode.y", ECLAT_PARAM_ENUM(AlphaMode, alpha_mode)},
    {"alpha cutoff", ParamType::number, "", "", false, "", "", "alphaCutoff", 0.0, kUnbounded, 0.5f, {}, "alpha_cutoff",
     "u_emissive.a", ECLAT_PARAM_FIELD(float, alpha_cutoff)},
    {"double-sided", ParamType::boolean, "", "", false, "", "", "doubleSided", 0.0, 0.0, false, {}, "double_sided",
     "(no uniform: face culling off)", ECLAT_PARAM_FIELD(bool, double_sided)},
    {"specular tint", ParamType::number, "", "", false, "", "", "pbrMetallicRoughness.metallicFactor", 0.0, 1.0, 0.0f,
     {}, "specular_tint", "u_specular.x", ECLAT_PARAM_FIELD(float, specular_tint)},
};
// clang-format on

#undef ECLAT_PARAM_FIELD
#undef ECLAT_PARAM_ENUM

std::string format_number(double d) {
    if (d == kUnbounded) return "∞";
    if (d == -kUnbounded) return "−∞";
    char text[32];
    std::snprintf(text, sizeof text, "%g", d);
    return text;
}

std::string format_value(const MaterialParam& row, const ParamValue& v) {
    switch (row.type) {
        case ParamType::number: return format_number(std::get<float>(v));
        case ParamType::choice:
            for (const ParamChoice& c : row.choices)
                if (c.value == std::get<int>(v)) return "`" + std::string(c.name) + "`";
            return "?";
        case ParamType::boolean: return std::get<bool>(v) ? "true" : "false";
        case ParamType::rgb: {
            glm::vec3 c = std::get<glm::vec3>(v);
            return "[" + format_number(c.x) + ", " + format_number(c.y) + ", " + format_number(c.z) + "]";
        }
        case ParamType::rgba: {
            glm::vec4 c = std::get<glm::vec4>(v);
            return "[" + format_number(c.x) + ", " + format_number(c.y) + ", " + format_number(c.z) + ", " + format_number(c.w) +
                   "]";
        }
    }
    return "?";
}

// Keys and names as code; a parenthesised remark as prose; nothing as a dash.
std::string code_or_dash(std::string_view key) {
    if (key.empty()) return "—";
    if (key.front() == '(') return std::string(key);
    return "`" + std::string(key) + "`";
}

}  // namespace

std::span<const MaterialParam> material_params() { return kRows; }

const MaterialParam& material_param(std::string_view field) {
    for (const MaterialParam& row : kRows)
        if (row.field == field) return row;
    throw std::out_of_range("no material parameter sets Material::" + std::string(field));
}

std::vector<std::string> choice_names(const MaterialParam& row) {
    std::vector<std::string> names;
    for (const ParamChoice& c : row.choices) names.emplace_back(c.name);
    return names;
}

std::string check_param(const MaterialParam& row, const Json& value, ParamValue& out) {
    std::string problem;
    switch (row.type) {
        case ParamType::number:
            problem = number_problem(value, row.min, row.max);
            if (problem.empty()) out = value.get<float>();
            break;
        case ParamType::choice: {
            int index = -1;
            problem = choice_problem(value, choice_names(row), index);
            if (problem.empty()) out = ParamValue(std::in_place_type<int>, row.choices[static_cast<std::size_t>(index)].value);
            break;
        }
        case ParamType::boolean:
            problem = boolean_problem(value);
            if (problem.empty()) out = value.get<bool>();
            break;
        case ParamType::rgb:
        case ParamType::rgba: {
            const std::size_t n = row.type == ParamType::rgb ? 3 : 4;
            if (!value.is_array() || value.size() != n)
                return "expected an array of " + std::to_string(n) + " numbers, found " +
                       (value.is_array() ? "an array of " + std::to_string(value.size()) : json_type_name(value));
            glm::vec4 c(0.0f);
            for (std::size_t k = 0; k < n; ++k) {
                if (!value[k].is_number() || !std::isfinite(value[k].get<double>()))
                    return "expected a number, found " + json_type_name(value[k]);
                c[static_cast<int>(k)] = value[k].get<float>();
            }
            if (n == 3) out = glm::vec3(c);
            else out = c;
            break;
        }
    }
    return problem;
}

std::string material_params_markdown() {
    std::string md =
        "| Parameter | Scene key | `ECLAT_materials_height` | Blender `extras` | glTF core | Type | Range | Default | "
        "`Material` field | Shader slot |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const MaterialParam& row : kRows) {
        std::string scene = row.scene_key.empty() ? "—"
                            : row.scene_group.empty()
                                ? "`" + std::string(row.scene_key) + "`"
                                : "`" + std::string(row.scene_group) + "." + std::string(row.scene_key) + "`";
        if (!row.scene_key.empty() && row.scene_override) scene += " (+ overrides)";
        std::string type, range = "—";
        switch (row.type) {
            case ParamType::number:
                type = "number";
                range = "[" + format_number(row.min) + ", " + format_number(row.max) + "]";
                break;
            case ParamType::choice:
                type = "enum";
                range.clear();
                for (const ParamChoice& c : row.choices) range += (range.empty() ? "" : ", ") + ("`" + std::string(c.name) + "`");
                break;
            case ParamType::boolean: type = "bool"; break;
            case ParamType::rgb: type = "colour (rgb)"; break;
            case ParamType::rgba: type = "colour (rgba)"; break;
        }
        md += "| " + std::string(row.name) + " | " + scene + " | " + code_or_dash(row.height_extension_key) + " | " +
              code_or_dash(row.extras_key) + " | " + code_or_dash(row.gltf_core) + " | " + type + " | " + range + " | " +
              format_value(row, row.fallback) + " | `" + std::string(row.field) + "` | " + code_or_dash(row.slot) + " |\n";
    }
    return md;
}

}  // namespace eclat
