#include "assets/gltf_material_params.hpp"

#include "assets/material_params.hpp"
#include "core/json.hpp"

namespace eclat::gltf_detail {

namespace {

// Reads `row` from `object[key]` when present; a value the row refuses fails at its pointer.
void read_row(const MaterialParam& row, std::string_view key, const tinygltf::Value& object, const std::string& pointer,
              Material& out, const Fail& fail) {
    const std::string name(key);
    if (!object.Has(name)) return;
    ParamValue value;
    std::string problem = check_param(row, value_to_json(object.Get(name)), value);
    if (!problem.empty()) {
        fail(pointer + "/" + pointer_token(name), problem);
        return;  // a Fail that returns leaves the material as it was
    }
    row.set(out, value);
}

}  // namespace

Json value_to_json(const tinygltf::Value& value) {
    switch (value.Type()) {
        case tinygltf::REAL_TYPE: return value.Get<double>();
        case tinygltf::INT_TYPE: return value.Get<int>();
        case tinygltf::BOOL_TYPE: return value.Get<bool>();
        case tinygltf::STRING_TYPE: return value.Get<std::string>();
        case tinygltf::ARRAY_TYPE: {
            Json array = Json::array();
            for (std::size_t i = 0; i < value.ArrayLen(); ++i) array.push_back(value_to_json(value.Get(static_cast<int>(i))));
            return array;
        }
        case tinygltf::OBJECT_TYPE: {
            Json object = Json::object();
            for (const std::string& key : value.Keys()) object[key] = value_to_json(value.Get(key));
            return object;
        }
        case tinygltf::BINARY_TYPE: return Json::binary(value.Get<std::vector<unsigned char>>());
        default: return nullptr;
    }
}

void read_height_extension_params(const tinygltf::Value& extension, const std::string& pointer, Material& out, const Fail& fail) {
    if (!extension.IsObject()) return;
    for (const MaterialParam& row : material_params())
        if (!row.height_extension_key.empty()) read_row(row, row.height_extension_key, extension, pointer, out, fail);
}

void read_extras_params(const tinygltf::Value& extras, const std::string& pointer, ExtrasParams group, Material& out,
                        const Fail& fail) {
    if (!extras.IsObject()) return;
    for (const MaterialParam& row : material_params()) {
        if (row.extras_key.empty()) continue;
        const bool height = !row.height_extension_key.empty();
        if (height != (group == ExtrasParams::height)) continue;
        read_row(row, row.extras_key, extras, pointer, out, fail);
    }
}

}  // namespace eclat::gltf_detail
