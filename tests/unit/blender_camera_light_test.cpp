// What a Blender export needs to look as it does in Blender, checked without GL: the camera's
// sensor fit (Blender's "Auto": the field of view spans the larger output dimension), glTF light
// units with Lambert's 1/π, and displacement normals averaged over coincident positions.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>

#include "assets/mesh.hpp"
#include "assets/shapes.hpp"
#include "render/frame/frame_builder.hpp"
#include "scene/gltf_instance.hpp"

namespace eclat {
namespace {

// tan(half horizontal FOV) and tan(half vertical FOV) of a perspective projection matrix.
glm::vec2 half_tangents(const glm::mat4& p) { return {1.0f / p[0][0], 1.0f / p[1][1]}; }

CameraSettings blender_camera(float aspect) {
    // A 50 mm lens on a 36 mm sensor (sensor fit Auto), exported as the exporter does: the
    // sensor spans the wider dimension, yfov = 2 atan(tan(xfov/2) / aspect) when wider than tall.
    const float xfov = 2.0f * std::atan(18.0f / 50.0f);
    CameraSettings c;
    c.aspect_ratio = aspect;
    c.fov_y_degrees = glm::degrees(aspect >= 1.0f ? 2.0f * std::atan(std::tan(xfov / 2) / aspect) : xfov);
    return c;
}

TEST(CameraFit, SixteenByNineCameraAtFourByThreeKeepsTheHorizontalField) {
    CameraSettings c = blender_camera(16.0f / 9.0f);
    glm::vec2 t = half_tangents(camera_projection(c, {640, 480}));
    EXPECT_NEAR(t.x, 18.0f / 50.0f, 1e-5f);            // Blender's horizontal field at any landscape size
    EXPECT_NEAR(t.y, 18.0f / 50.0f * 0.75f, 1e-5f);
    glm::vec2 same = half_tangents(camera_projection(c, {1920, 1080}));
    EXPECT_NEAR(same.x, 18.0f / 50.0f, 1e-5f);
    EXPECT_NEAR(same.y, std::tan(glm::radians(c.fov_y_degrees) / 2), 1e-5f);  // its own aspect: yfov as exported
}

TEST(CameraFit, PortraitOutputPutsTheSensorOnTheHeight) {
    // Blender, Auto fit, 1080×1920 output: the 36 mm sensor spans the height.
    glm::vec2 t = half_tangents(camera_projection(blender_camera(16.0f / 9.0f), {360, 640}));
    EXPECT_NEAR(t.y, 18.0f / 50.0f, 1e-5f);
    EXPECT_NEAR(t.x, 18.0f / 50.0f * 360.0f / 640.0f, 1e-5f);
    // A portrait camera (exported yfov = the sensor's field) rendered landscape: on the width.
    glm::vec2 l = half_tangents(camera_projection(blender_camera(0.75f), {800, 600}));
    EXPECT_NEAR(l.x, 18.0f / 50.0f, 1e-5f);
}

TEST(CameraFit, WithoutAnAspectTheVerticalFieldIsKept) {
    CameraSettings c;  // a scene-file camera: fovY 45
    for (glm::ivec2 size : {glm::ivec2(640, 480), glm::ivec2(1280, 720), glm::ivec2(300, 900)})
        EXPECT_NEAR(half_tangents(camera_projection(c, size)).y, std::tan(glm::radians(22.5f)), 1e-6f);
}

TEST(CameraFit, OrthographicMagnificationsFollowTheSameRule) {
    CameraSettings c;
    c.orthographic = true;
    c.ortho_half_height = 1.125f;  // xmag 2, ymag 1.125: a 16:9 ortho camera
    c.aspect_ratio = 2.0f / 1.125f;
    glm::mat4 p = camera_projection(c, {640, 480});
    EXPECT_NEAR(1.0f / p[0][0], 2.0f, 1e-5f);  // xmag kept across the wider dimension
    EXPECT_NEAR(1.0f / p[1][1], 1.5f, 1e-5f);
    glm::mat4 own = camera_projection(c, {1600, 900});
    EXPECT_NEAR(1.0f / own[1][1], 1.125f, 1e-5f);
}

TEST(CameraFit, WidthAloneKeepsTheCamerasAspect) {
    EXPECT_FLOAT_EQ(camera_aspect(blender_camera(4.0f / 3.0f)), 4.0f / 3.0f);
    EXPECT_FLOAT_EQ(camera_aspect(CameraSettings{}), 16.0f / 9.0f);
}

TEST(GltfLightUnits, BlenderSunAndPointGiveCyclesRadianceOnWhiteDiffuse) {
    // Blender's exporter (io_scene_gltf2, lighting mode "Standard"): sun lux = S W/m² × 683,
    // point/spot candela = P W / 4π × 683. Cycles: a white Lambert surface facing a sun of S W/m²
    // has radiance S/π; at d from a P W point, P/(4π d²)/π.
    GltfLight sun;
    sun.type = GltfLight::Type::directional;
    sun.intensity = 2.0f * 683.0f;
    EXPECT_NEAR(phong_intensity_from_gltf(sun), 2.0f / glm::pi<float>(), 1e-6f);
    GltfLight point;
    point.type = GltfLight::Type::point;
    point.intensity = 800.0f / (4.0f * glm::pi<float>()) * 683.0f;
    EXPECT_NEAR(phong_intensity_from_gltf(point), 800.0f / (4.0f * glm::pi<float>() * glm::pi<float>()), 1e-4f);
}

TEST(DisplacementNormals, HardEdgedCubeCornersMoveAlongTheDiagonal) {
    MeshData cube = make_cube(1.0f);  // 24 vertices, split normals along every edge
    std::vector<glm::vec3> n = displacement_normals(cube);
    ASSERT_EQ(n.size(), cube.positions.size());
    for (std::size_t i = 0; i < n.size(); ++i) {
        glm::vec3 expected = glm::sign(cube.positions[i]) / std::sqrt(3.0f);
        EXPECT_NEAR(glm::distance(n[i], expected), 0.0f, 1e-6f) << "vertex " << i;
    }
}

TEST(DisplacementNormals, SmoothMeshesKeepTheirNormalsBitForBit) {
    MeshData sphere = make_uv_sphere(32, 16, 1.0f);  // seams and poles repeat positions, same normals
    std::vector<glm::vec3> n = displacement_normals(sphere);
    ASSERT_EQ(n.size(), sphere.normals.size());
    std::size_t different = 0;
    for (std::size_t i = 0; i < n.size(); ++i) different += n[i] != sphere.normals[i];
    EXPECT_EQ(different, 0u);
}

TEST(DisplacementNormals, OppositeNormalsAtOnePositionKeepTheirOwn) {
    // A two-sided sheet: the averages would cancel, so each vertex keeps its normal.
    MeshData m;
    m.positions = {{0, 0, 0}, {0, 0, 0}};
    m.normals = {{0, 0, 1}, {0, 0, -1}};
    std::vector<glm::vec3> n = displacement_normals(m);
    EXPECT_EQ(n[0], glm::vec3(0, 0, 1));
    EXPECT_EQ(n[1], glm::vec3(0, 0, -1));
    m.normals.clear();
    EXPECT_TRUE(displacement_normals(m).empty());
}

}  // namespace
}  // namespace eclat

#include "assets/gltf_materials.hpp"

namespace eclat {
namespace {

tinygltf::Value object(std::initializer_list<std::pair<const std::string, tinygltf::Value>> members) {
    return tinygltf::Value(tinygltf::Value::Object(members));
}

TEST(GltfMaterialExtensions, IorAndSpecularSetTheDielectricReflectance) {
    auto quiet = [](const std::string&, const std::string&) {};
    tinygltf::Material m;
    EXPECT_FLOAT_EQ(gltf_detail::dielectric_f0(m, quiet, ""), 0.04f);  // ior 1.5
    m.extensions["KHR_materials_ior"] = object({{"ior", tinygltf::Value(2.0)}});
    EXPECT_NEAR(gltf_detail::dielectric_f0(m, quiet, ""), 1.0f / 9.0f, 1e-6f);  // ((2 − 1)/(2 + 1))²
    m.extensions["KHR_materials_ior"] = object({{"ior", tinygltf::Value(1.0)}});
    EXPECT_FLOAT_EQ(gltf_detail::dielectric_f0(m, quiet, ""), 0.0f);  // no reflection at all
    m.extensions["KHR_materials_ior"] = object({{"ior", tinygltf::Value(1.5)}});
    tinygltf::Value::Array colour{tinygltf::Value(1.0), tinygltf::Value(0.5), tinygltf::Value(0.2)};
    m.extensions["KHR_materials_specular"] = object(
        {{"specularFactor", tinygltf::Value(0.5)}, {"specularColorFactor", tinygltf::Value(colour)}});
    EXPECT_NEAR(gltf_detail::dielectric_f0(m, quiet, ""), 0.04f * 1.0f * 0.5f, 1e-7f);
    // k_s of a dielectric follows F0; a metal's does not depend on it.
    EXPECT_NEAR(gltf_detail::phong_from_metallic_roughness(0.0f, 0.0f, 0.1f).ks, 0.1f, 1e-6f);
    EXPECT_NEAR(gltf_detail::phong_from_metallic_roughness(1.0f, 0.0f, 0.1f).ks, 1.0f, 1e-6f);
    EXPECT_FLOAT_EQ(gltf_detail::phong_from_metallic_roughness(0.3f, 0.5f).ks,
                    gltf_detail::phong_from_metallic_roughness(0.3f, 0.5f, 0.04f).ks);
}

TEST(GltfMaterialExtensions, SpecularTexturesAreWarnedAboutByPointer) {
    tinygltf::Material m;
    m.extensions["KHR_materials_specular"] = object({{"specularTexture", object({{"index", tinygltf::Value(0)}})}});
    std::vector<std::string> heard;
    gltf_detail::dielectric_f0(
        m, [&](const std::string& at, const std::string&) { heard.push_back(at); }, "/materials/3");
    ASSERT_EQ(heard.size(), 1u);
    EXPECT_EQ(heard[0], "/materials/3/extensions/KHR_materials_specular/specularTexture");
}

}  // namespace
}  // namespace eclat
