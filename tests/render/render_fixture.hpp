#pragma once
// Shared pieces of the render tests: one headless context for the whole binary (creating it
// costs ~0.4 s on llvmpipe), scenes built in code, CPU Phong and sRGB references.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "assets/image.hpp"
#include "assets/shapes.hpp"
#include "core/transform.hpp"
#include "render/offscreen_renderer.hpp"
#include "scene/scene_loader.hpp"

namespace eclat::test {

// The shipped scenes the whole-frame equality tests draw (forward == deferred, variants ==
// all-features): maps one by one and all together (lab/*), vertex and tessellated displacement,
// mirrored UVs, sun, point and spot lights with shadows, blended and masked materials in the
// showcase. One list, so a scene added here is checked by every such test.
inline const std::vector<std::string>& shipped_scene_names() {
    static const std::vector<std::string> names = {"showcase",           "lab/phong",    "lab/ao",          "lab/height",
                                                   "lab/normal-mapping", "lab/all-maps", "lab/tessellated", "lab/mirror-uv",
                                                   "lab/shadows",        "lab/spot"};
    return names;
}

// gtest parameter names allow only [A-Za-z0-9_]: "lab/normal-mapping" -> "lab_normal_mapping".
inline std::string scene_param_name(const ::testing::TestParamInfo<std::string>& info) {
    std::string name = info.param;
    for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return name;
}

inline OffscreenRenderer& shared_renderer() {
    static std::unique_ptr<OffscreenRenderer> renderer = std::make_unique<OffscreenRenderer>();
    return *renderer;
}

inline std::filesystem::path source_path(const std::string& relative) {
    return std::filesystem::path(ECLAT_SOURCE_DIR) / relative;
}

// A scene with the shipped forward pipeline and nothing in it yet.
inline Scene empty_scene() {
    Scene scene;
    scene.pipeline = default_pipeline_path();
    return scene;
}

inline Entity add_mesh(Scene& scene, MeshData mesh, const Material& material, glm::vec3 translation = glm::vec3(0)) {
    scene.meshes.push_back(std::move(mesh));
    scene.materials.push_back(material);
    Entity e = scene.world.create();
    Transform& t = scene.world.emplace<Transform>(e);
    t.translation = translation;
    scene.world.emplace<WorldTransform>(e);
    scene.world.emplace<MeshRenderer>(e, MeshRenderer{static_cast<std::uint32_t>(scene.meshes.size() - 1),
                                                      static_cast<std::uint32_t>(scene.materials.size() - 1)});
    return e;
}

// A plane lit by ambient alone, so its HDR value is `color` × `ambient` exactly (a power-of-two
// ambient keeps the product exact in float): the tone-map tests' known input.
inline Scene ambient_plane(glm::vec3 color, float ambient) {
    Scene scene = empty_scene();
    scene.camera.position = {0, 0, 1.5f};
    scene.ambient = {glm::vec3(1), ambient};
    Material m;
    m.base_color = glm::vec4(color, 1.0f);
    m.phong = {1.0f, 0.0f, 0.0f, 2.0f};  // ambient only
    add_mesh(scene, make_plane(4.0f, 4.0f), m);
    update_world_transforms(scene.world);
    return scene;
}

inline Entity add_light(Scene& scene, const Light& light, glm::vec3 position = glm::vec3(0)) {
    Entity e = scene.world.create();
    scene.world.emplace<Transform>(e).translation = position;
    scene.world.emplace<WorldTransform>(e);
    scene.world.emplace<Light>(e, light);
    return e;
}

inline RenderedImage render(Scene& scene, glm::ivec2 size, ViewMode view = ViewMode::lit) {
    update_world_transforms(scene.world);
    OffscreenRequest request;
    request.size = size;
    request.frame.view = view;
    request.want_linear = true;
    return shared_renderer().render(scene, request);
}

inline glm::vec3 pixel(const RenderedImage& image, int x, int y) {
    const std::uint8_t* p = &image.rgba8[(static_cast<std::size_t>(y) * image.size.x + x) * 4];
    return glm::vec3(p[0], p[1], p[2]);
}

inline glm::vec3 linear_pixel(const RenderedImage& image, int x, int y) {
    const float* p = &image.linear_rgba[(static_cast<std::size_t>(y) * image.size.x + x) * 4];
    return glm::vec3(p[0], p[1], p[2]);
}

// IEC 61966-2-1, the same function the output pass applies.
inline float srgb_encode(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

inline glm::vec3 to_display_bytes(glm::vec3 linear) {
    return glm::vec3(srgb_encode(linear.r), srgb_encode(linear.g), srgb_encode(linear.b)) * 255.0f;
}

struct PhongTerms {
    glm::vec3 ambient{0}, diffuse{0}, specular{0};
    glm::vec3 sum() const { return ambient + diffuse + specular; }
};

// The seed's Phong model on the CPU, the reference for the shader.
inline PhongTerms phong_reference(glm::vec3 N, glm::vec3 L, glm::vec3 V, glm::vec3 c_mat, glm::vec3 c_light, glm::vec3 c_ambient,
                                  const PhongParameters& k) {
    PhongTerms t;
    t.ambient = k.ka * c_mat * c_ambient;
    float n_dot_l = glm::dot(N, L);
    t.diffuse = k.kd * std::max(n_dot_l, 0.0f) * c_mat * c_light;
    if (n_dot_l > 0.0f) {
        glm::vec3 R = glm::reflect(-L, N);
        t.specular = k.ks * std::pow(std::max(glm::dot(R, V), 0.0f), k.shininess) * c_light;
    }
    return t;
}

}  // namespace eclat::test
