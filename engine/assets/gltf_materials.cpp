#include "assets/gltf_materials.hpp"

#include <algorithm>

namespace eclat::gltf_detail {

PhongParameters phong_from_metallic_roughness(float metallic, float roughness) {
    metallic = std::clamp(metallic, 0.0f, 1.0f);
    roughness = std::clamp(roughness, 0.0f, 1.0f);
    float alpha = std::max(roughness * roughness, 1e-3f);
    PhongParameters p;
    p.shininess = std::clamp(2.0f / (alpha * alpha) - 2.0f, 2.0f, 1024.0f);
    p.ks = (0.04f + 0.96f * metallic) * (1.0f - 0.7f * roughness);
    p.kd = 1.0f - metallic;
    p.ka = 0.2f * (1.0f - metallic) + 0.05f;
    return p;
}

}  // namespace eclat::gltf_detail
