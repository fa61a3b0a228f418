#pragma once
// Materials as the engine draws them: Phong parameters plus up to five maps on fixed texture
// units. Scene files and glTF files both produce these.
#include <string>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <glm/mat3x3.hpp>

namespace eclat {

enum class TextureWrap { repeat, clamp, mirror };
enum class TextureFilter { nearest, linear };

struct TextureSlot {
    int image = -1;  // index into the owner's images (Scene::images); -1 = none
    int uv_set = 0;  // which UV set samples it (0 or 1)
    bool enabled = true;  // false keeps the file but draws as if the map were absent
    TextureWrap wrap = TextureWrap::repeat;    // along u (S)
    TextureWrap wrap_t = TextureWrap::repeat;  // along v (T); scene files set both with "wrap"
    TextureFilter filter = TextureFilter::linear;
    bool mipmaps = true;
    // KHR_texture_transform as an affine map: uv' = (dot(rows[0], (u, v, 1)), dot(rows[1], (u, v, 1))).
    glm::vec3 uv_transform[2] = {{1, 0, 0}, {0, 1, 0}};
};

struct PhongParameters {
    float ka = 0.1f;
    float kd = 0.9f;
    float ks = 0.5f;
    float shininess = 32.0f;
};

// How a height map moves the surface: not at all, per vertex of the mesh, or per vertex of a
// GPU-tessellated mesh (detail beyond the stored vertices).
enum class Displacement { off, vertex, tessellated };

// The material maps on their fixed texture units (shaders/include/interface.glsl).
enum class MapKind { base_color = 0, occlusion = 1, normal = 2, height = 3, emissive = 4 };
inline constexpr int kMapCount = 5;
// Colour maps are sRGB-encoded (glTF 3.9.2); data maps are linear.
inline constexpr bool is_color_map(MapKind k) { return k == MapKind::base_color || k == MapKind::emissive; }

// glTF alpha modes: opaque ignores alpha, mask discards below the cutoff, blend is drawn after
// the opaque meshes, back to front.
enum class AlphaMode { opaque, mask, blend };

struct Material {
    std::string name;
    glm::vec4 base_color{1.0f};  // linear RGBA factor
    TextureSlot maps[kMapCount];  // base colour and emissive are sRGB; occlusion, normal and height are linear
    float occlusion_strength = 1.0f;  // ambient *= mix(1, ao, strength)
    float normal_scale = 1.0f;        // scales the normal map's xy
    float height_scale = 0.2f;        // displacement = (height - offset) * scale, along the normal
    float height_offset = 0.0f;
    Displacement displacement = Displacement::vertex;  // used only when a height map is present
    PhongParameters phong;
    AlphaMode alpha_mode = AlphaMode::opaque;
    float alpha_cutoff = 0.5f;
    bool double_sided = false;
    glm::vec3 emissive{0.0f};  // linear, added to the lit colour (times the emissive map when bound)
    // Specular colour = mix(white, C_mat, specular_tint). 0 keeps the seed's white highlight
    // (scene files); glTF sets it to metallic, as metals reflect in their own colour.
    float specular_tint = 0.0f;

    TextureSlot& map(MapKind k) { return maps[static_cast<int>(k)]; }
    const TextureSlot& map(MapKind k) const { return maps[static_cast<int>(k)]; }
    // Bound, enabled, and not switched off for the whole frame.
    bool uses(MapKind k) const { return map(k).image >= 0 && map(k).enabled; }
};

}  // namespace eclat
