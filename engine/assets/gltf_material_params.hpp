#pragma once
// The glTF door into the material parameter table (internal to engine/assets): our extension
// ECLAT_materials_height and Blender custom properties in a material's extras are read through
// assets/material_params.hpp and checked as a scene file's keys are (type, range, choices), with
// the same messages; an error names the value's JSON pointer.
#include <string>

#include "assets/gltf_accessors.hpp"
#include "assets/gltf_tinygltf.hpp"
#include "assets/material.hpp"
#include "core/json.hpp"

namespace eclat::gltf_detail {

// Sets every parameter whose ECLAT_materials_height key is present in `extension` (the
// extension's object; its heightTexture stays the loader's). `pointer` is the extension's, e.g.
// "/materials/3/extensions/ECLAT_materials_height". Unknown keys are left alone, as before.
void read_height_extension_params(const tinygltf::Value& extension, const std::string& pointer, Material& out, const Fail& fail);

// The extras parameters come in two groups because the loader applies them at different times:
// the height map's (height_scale, height_offset: rows that also have an ECLAT_materials_height
// key) go with extras.height_texture, the Phong ones (ka, kd, ks, shininess) override the
// metallic/roughness mapping whenever given.
enum class ExtrasParams { height, phong };

// Sets every parameter of `group` whose extras key is present in `extras` (anything but an
// object holds none). Other keys are the user's own custom properties and are left alone.
// `pointer` is the extras' own, e.g. "/materials/3/extras".
void read_extras_params(const tinygltf::Value& extras, const std::string& pointer, ExtrasParams group, Material& out,
                        const Fail& fail);

// A tinygltf value as JSON (ints stay ints, so messages print them as a scene file's would).
Json value_to_json(const tinygltf::Value& value);

}  // namespace eclat::gltf_detail
