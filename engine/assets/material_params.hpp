#pragma once
// Every material parameter the engine reads, one row each: its key in each door (scene JSON, our
// glTF extension ECLAT_materials_height, Blender custom properties in glTF extras), its type,
// range and default, and where it lands (the Material field and the shader's ObjectBlock slot).
// The scene loader and the glTF reader both read through these rows, so a value is checked
// alike whichever door it comes through; docs/materials.md lists the rows.
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "assets/material.hpp"
#include "core/json.hpp"

namespace eclat {

// The order matches ParamValue's alternatives.
enum class ParamType { number, choice, boolean, rgb, rgba };

// A value of a row's type: number → float, choice → the enum's value as int, boolean → bool,
// rgb → vec3, rgba → vec4.
using ParamValue = std::variant<float, int, bool, glm::vec3, glm::vec4>;

// One spelling of an enum-typed parameter and the enum value it parses to.
struct ParamChoice {
    std::string_view name;
    int value;
};

struct MaterialParam {
    std::string_view name;  // for messages and docs ("height scale")
    ParamType type;
    // Scene files: the key inside a material ("" = scene files do not set it), inside the
    // sub-object `scene_group` when one is given ("phong").
    std::string_view scene_group;
    std::string_view scene_key;
    bool scene_override;  // also settable per placement in a glTF's "overrides"
    std::string_view height_extension_key;  // in extensions.ECLAT_materials_height ("" = none)
    std::string_view extras_key;            // in a glTF material's extras (Blender custom properties)
    std::string_view gltf_core;             // the core glTF property tinygltf reads it from (documentation)
    double min, max;                        // numbers only: the accepted closed range
    ParamValue fallback;                    // equals a default-constructed Material's field
    std::span<const ParamChoice> choices;   // choice only, each door's spelling
    std::string_view field;                 // the Material member it sets
    std::string_view slot;                  // where the shader reads it (shaders/include/interface.glsl)
    ParamValue (*get)(const Material&);
    void (*set)(Material&, const ParamValue&);
};

// Every row, in the order the scene loader reads them.
std::span<const MaterialParam> material_params();
// The row whose `field` is `field` ("height_scale"); throws std::out_of_range for an unknown one.
const MaterialParam& material_param(std::string_view field);

// The choice names of an enum-typed row, in row order (for JsonObject::choice_index).
std::vector<std::string> choice_names(const MaterialParam& row);

// Checks one door's raw value against the row. Returns "" and sets `out` when it passes, else
// the message a scene file gets for the same value (JsonObject's wording).
std::string check_param(const MaterialParam& row, const Json& value, ParamValue& out);

// The table as docs/materials.md shows it (a Markdown table), so a test keeps the two in step.
std::string material_params_markdown();

}  // namespace eclat
