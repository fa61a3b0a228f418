#include "assets/gltf_materials.hpp"

#include <algorithm>
#include <cstring>

#include <glm/vec4.hpp>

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

glm::vec4 mean_texel(const ImageData& img) {
    glm::dvec4 sum(0.0);
    const std::size_t n = static_cast<std::size_t>(img.width) * img.height;
    const std::size_t step = std::max<std::size_t>(1, n / 65536);  // a sample is plenty for a mean
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; i += step, ++count) {
        for (int k = 0; k < 4; ++k) {
            std::size_t at = i * 4 + static_cast<std::size_t>(k);
            double v = 0;
            if (img.type == PixelType::u8) v = img.pixels[at] / 255.0;
            else if (img.type == PixelType::u16) {
                std::uint16_t u;
                std::memcpy(&u, img.pixels.data() + at * 2, 2);
                v = u / 65535.0;
            } else {
                float f;
                std::memcpy(&f, img.pixels.data() + at * 4, 4);
                v = f;
            }
            sum[k] += v;
        }
    }
    return glm::vec4(sum / double(std::max<std::size_t>(count, 1)));
}

}  // namespace eclat::gltf_detail
