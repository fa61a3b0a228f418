#pragma once
// glTF materials → Éclat's (internal to engine/assets): metallic/roughness mapped to Phong,
// texture slots with their samplers and KHR_texture_transform, our height parameters, and the
// Phong extras that override the mapping.
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec4.hpp>

#include "assets/gltf_context.hpp"
#include "assets/image.hpp"
#include "assets/material.hpp"

namespace eclat::gltf_detail {

// The documented mapping (docs/gltf.md): a rough dielectric is mostly diffuse with a broad,
// faint highlight; a smooth metal has little diffuse and a tight, strong one.
//   alpha     = roughness²                    (GGX's alpha, as glTF defines roughness)
//   shininess = clamp(2 / alpha² − 2, 2, 1024) (the Blinn-Phong exponent with the same lobe width)
//   k_s       = mix(F0, 1, metallic) · (1 − 0.7 · roughness), F0 the dielectric reflectance
//               (0.04 unless KHR_materials_ior / KHR_materials_specular say otherwise)
//   k_d       = 1 − metallic
//   k_a       = 0.2 · (1 − metallic) + 0.05
PhongParameters phong_from_metallic_roughness(float metallic, float roughness, float dielectric_f0 = 0.04f);

// A dielectric's reflectance at normal incidence from KHR_materials_ior and
// KHR_materials_specular (0.04 without them); `warn(pointer, message)` hears what is skipped.
float dielectric_f0(const tinygltf::Material& m, const std::function<void(const std::string&, const std::string&)>& warn,
                    const std::string& pointer);

// The mean RGBA of an image in [0, 1], from an even sample of ≤ 65536 texels: Phong has one
// k_s and shininess per material, so a metallicRoughness texture stands in through its mean.
glm::vec4 mean_texel(const ImageData& img);

// (material, image): materials whose metallic/roughness waits for that image's mean.
using PendingMeans = std::vector<std::pair<std::size_t, int>>;

// Every material of the model, appended to ctx.asset.materials in file order. A material with
// a metallicRoughnessTexture gets the factors' Phong parameters for now and is listed in the
// result: apply_texture_means() finishes it once its image is decoded. Height maps named in
// extras are decoded here, on this thread, and appended to ctx.asset.images.
PendingMeans convert_materials(GltfContext& ctx);

// The pending materials' Phong parameters from factor × texture mean (green = roughness,
// blue = metallic); `means` holds those taken while decoding, the rest are taken here. The
// material's Phong extras still win.
void apply_texture_means(GltfContext& ctx, const PendingMeans& pending, const std::map<int, glm::vec4>& means);

// Texture `texture` as a slot: image, sampler state, UV set and KHR_texture_transform (from
// `extensions`). `pointer` is the textureInfo's; a missing texture, image or sampler throws.
TextureSlot texture_slot(GltfContext& ctx, int texture, int tex_coord, const tinygltf::ExtensionMap& extensions,
                         const std::string& pointer);

// Height maps named by path in extras (Blender), by normalized path → index in asset.images:
// each file is decoded once however many materials name it.
using ExtraImages = std::map<std::string, int>;

// Our height parameters, read in one place: the ECLAT_materials_height extension (heightTexture
// {index, texCoord}, scale, offset), else the Blender extras keys height_texture (a path
// relative to the glTF file), height_scale, height_offset. `pointer` is the material's.
void read_height_parameters(GltfContext& ctx, const tinygltf::Material& material, Material& out, const std::string& pointer,
                            ExtraImages& extra_images);

}  // namespace eclat::gltf_detail
