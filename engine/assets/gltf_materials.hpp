#pragma once
// glTF metallic/roughness → Éclat's Phong parameters (internal to engine/assets).
#include <glm/vec4.hpp>

#include "assets/image.hpp"
#include "assets/material.hpp"

namespace eclat::gltf_detail {

// The documented mapping (docs/gltf.md): a rough dielectric is mostly diffuse with a broad,
// faint highlight; a smooth metal has little diffuse and a tight, strong one.
//   alpha     = roughness²                    (GGX's alpha, as glTF defines roughness)
//   shininess = clamp(2 / alpha² − 2, 2, 1024) (the Blinn-Phong exponent with the same lobe width)
//   k_s       = mix(0.04, 1, metallic) · (1 − 0.7 · roughness)
//   k_d       = 1 − metallic
//   k_a       = 0.2 · (1 − metallic) + 0.05
PhongParameters phong_from_metallic_roughness(float metallic, float roughness);

// The mean RGBA of an image in [0, 1], from an even sample of ≤ 65536 texels: Phong has one
// k_s and shininess per material, so a metallicRoughness texture stands in through its mean.
glm::vec4 mean_texel(const ImageData& img);

}  // namespace eclat::gltf_detail
