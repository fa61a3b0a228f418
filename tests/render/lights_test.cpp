// Spot cones, shadow maps, emission and instanced draws, each checked against numbers worked out
// on the CPU (or against the same scene drawn another way), in the forward and deferred pipelines.
#include "render_fixture.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace eclat::test {
namespace {

constexpr glm::ivec2 kSize{257, 257};  // odd: the centre pixel lies on the optical axis
const glm::vec3 kMaterial{0.8f, 0.5f, 0.3f};
const glm::vec3 kAmbient{0.3f, 0.35f, 0.4f};
// No specular term: the expected values then do not depend on the view direction per pixel.
const PhongParameters kDiffuseOnly{0.2f, 0.7f, 0.0f, 8.0f};

std::filesystem::path pipeline(const std::string& name) { return source_path("scenes/pipelines/" + name + ".json"); }

RenderedImage render_with(Scene& scene, const std::string& pipeline_name, ViewMode view = ViewMode::lit) {
    update_world_transforms(scene.world);
    OffscreenRequest request;
    request.size = kSize;
    request.frame.view = view;
    request.want_linear = true;
    request.pipeline = pipeline(pipeline_name);
    return shared_renderer().render(scene, request);
}

Material diffuse_material() {
    Material m;
    m.base_color = glm::vec4(kMaterial, 1.0f);
    m.phong = kDiffuseOnly;
    return m;
}

// The camera's default view (0, 0, 3) → origin, 45° vertical field of view: world x on the
// z = 0 plane at pixel column `px` (row = centre).
float world_x_of_column(int px) {
    float half = 3.0f * std::tan(glm::radians(22.5f));
    return (static_cast<float>(px) + 0.5f - kSize.x * 0.5f) / (kSize.x * 0.5f) * half;
}

glm::vec3 ambient_only() { return kDiffuseOnly.ka * kMaterial * kAmbient; }

void expect_linear_near(const RenderedImage& image, int x, int y, glm::vec3 want, const std::string& what) {
    glm::vec3 got = linear_pixel(image, x, y);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1.0 / 255.0) << what << " channel " << c;
}

class PipelineParam : public ::testing::TestWithParam<std::string> {};

// --- spot cone -------------------------------------------------------------------------------

// A spot 2 units above the plane, pointing straight down, cone 10°/20°: full light inside the
// inner cone, the glTF falloff ((cosθ − cos 20°)/(cos 10° − cos 20°))² between, nothing outside.
TEST_P(PipelineParam, SpotConeMatchesTheGltfFalloff) {
    Scene scene = empty_scene();
    scene.ambient = {kAmbient, 1.0f};
    add_mesh(scene, make_plane(6.0f, 6.0f), diffuse_material());
    Light spot;
    spot.type = LightType::spot;
    spot.direction = {0, 0, -1};
    spot.inner_cone = glm::radians(10.0f);
    spot.outer_cone = glm::radians(20.0f);
    add_light(scene, spot, {0, 0, 2});
    RenderedImage image = render_with(scene, GetParam());

    const int row = kSize.y / 2;
    auto expected_at = [&](int column) {
        glm::vec3 p(world_x_of_column(column), 0.0f, 0.0f);
        glm::vec3 L = glm::normalize(glm::vec3(0, 0, 2) - p);
        float cos_theta = glm::dot(-L, glm::vec3(0, 0, -1));
        float a = std::clamp((cos_theta - std::cos(spot.outer_cone)) / (std::cos(spot.inner_cone) - std::cos(spot.outer_cone)),
                             0.0f, 1.0f);
        return ambient_only() + kDiffuseOnly.kd * L.z * kMaterial * (a * a);
    };
    int checked_partial = 0;
    for (int column = kSize.x / 2; column < kSize.x; column += 4) {
        float x = world_x_of_column(column);
        float degrees = glm::degrees(std::atan(x / 2.0f));
        if (degrees > 9.0f && degrees < 11.0f) continue;  // the kink at the inner cone: not a single-valued pixel
        if (degrees > 19.0f && degrees < 21.0f) continue;
        if (degrees > 10.0f && degrees < 20.0f) ++checked_partial;
        expect_linear_near(image, column, row, expected_at(column),
                           "column " + std::to_string(column) + " at " + std::to_string(degrees) + "°");
    }
    EXPECT_GE(checked_partial, 4) << "too few pixels between the cones to test the falloff";
    expect_linear_near(image, kSize.x - 1, row, ambient_only(), "outside the outer cone");
}

// --- shadows ---------------------------------------------------------------------------------

Scene shadow_scene(bool cast_shadows) {
    Scene scene = empty_scene();
    scene.ambient = {kAmbient, 1.0f};
    add_mesh(scene, make_plane(6.0f, 6.0f), diffuse_material());
    add_mesh(scene, make_cube(0.4f), diffuse_material(), {0.0f, 0.0f, 0.5f});
    Light sun;
    sun.type = LightType::directional;
    sun.direction = glm::normalize(glm::vec3(-1, 0, -1));  // from +x+z down to the plane at 45°
    sun.cast_shadows = cast_shadows;
    add_light(scene, sun);
    return scene;
}

// The cube's shadow falls on the plane 0.3–0.7 units towards −x (its faces at z = 0.3 and 0.7
// along a 45° light): inside it only ambient is left; beyond it, the full diffuse term.
TEST_P(PipelineParam, ShadowedPlaneKeepsOnlyAmbient) {
    Scene scene = shadow_scene(true);
    RenderedImage image = render_with(scene, GetParam());
    const int row = kSize.y / 2;
    const glm::vec3 lit = ambient_only() + kDiffuseOnly.kd * (1.0f / std::sqrt(2.0f)) * kMaterial;
    int shadowed = 0, lit_count = 0;
    for (int column = 0; column < kSize.x; ++column) {
        float x = world_x_of_column(column);
        // Well inside the shadow (x ∈ [−0.9, −0.1]) and clear of the cube itself, which covers
        // |x| < 0.26 of the plane as the camera sees it.
        if (x > -0.8f && x < -0.3f) {
            expect_linear_near(image, column, row, ambient_only(), "in shadow, column " + std::to_string(column));
            ++shadowed;
        } else if (x > 0.35f || x < -1.1f) {  // clear of the cube and of the shadow's soft edge
            expect_linear_near(image, column, row, lit, "lit, column " + std::to_string(column));
            ++lit_count;
        }
    }
    EXPECT_GT(shadowed, 20);
    EXPECT_GT(lit_count, 100);
}

// A light that does not cast shadows lights the same spot fully: the shadow comes from the map.
TEST_P(PipelineParam, NoShadowWhenTheLightCastsNone) {
    Scene scene = shadow_scene(false);
    RenderedImage image = render_with(scene, GetParam());
    int column = 0;
    while (world_x_of_column(column) < -0.5f) ++column;
    expect_linear_near(image, column, kSize.y / 2, ambient_only() + kDiffuseOnly.kd * (1.0f / std::sqrt(2.0f)) * kMaterial,
                       "where the shadow would be");
}

// --- emission --------------------------------------------------------------------------------

// No lights, no ambient: what is left is the emissive factor times the (sRGB-decoded) map.
TEST_P(PipelineParam, EmissionIsFactorTimesMap) {
    Scene scene = empty_scene();
    scene.ambient = {glm::vec3(0.0f), 0.0f};
    ImageData grey;
    grey.width = grey.height = 4;
    grey.source_channels = 4;
    grey.pixels.assign(4 * 4 * 4, 128);
    scene.images.push_back(grey);
    scene.image_files.push_back("(grey 128)");
    Material m = diffuse_material();
    m.emissive = {0.5f, 1.0f, 2.0f};
    m.map(MapKind::emissive).image = 0;
    add_mesh(scene, make_plane(6.0f, 6.0f), m);
    RenderedImage image = render_with(scene, GetParam());
    float decoded = std::pow((128.0f / 255.0f + 0.055f) / 1.055f, 2.4f);  // sRGB 128 → 0.2158
    expect_linear_near(image, kSize.x / 2, kSize.y / 2, m.emissive * decoded, "emission");
}

// --- instancing ------------------------------------------------------------------------------

// One entity with three instance matrices draws the same image as three entities.
TEST_P(PipelineParam, InstancedDrawEqualsSeparateEntities) {
    const std::vector<glm::vec3> offsets{{-1.0f, 0.0f, 0.0f}, {0.2f, 0.6f, 0.0f}, {1.1f, -0.5f, 0.3f}};
    auto base = [] {
        Scene scene = empty_scene();
        scene.ambient = {kAmbient, 1.0f};
        Light sun;
        sun.direction = glm::normalize(glm::vec3(-0.3f, -0.5f, -1.0f));
        add_light(scene, sun);
        return scene;
    };
    Material m = diffuse_material();
    m.phong.ks = 0.5f;  // the specular term exercises the instance's normal matrix
    Scene instanced = base();
    Entity e = add_mesh(instanced, make_uv_sphere(32, 16, 0.4f), m);
    Instances inst;
    for (glm::vec3 o : offsets)
        inst.matrices.push_back(glm::scale(glm::translate(glm::mat4(1.0f), o), glm::vec3(1.0f, 0.6f, 1.0f)));
    instanced.world.emplace<Instances>(e, inst);
    Scene separate = base();
    for (glm::vec3 o : offsets) {
        Entity s = add_mesh(separate, make_uv_sphere(32, 16, 0.4f), m, o);
        separate.world.get<Transform>(s).scale = {1.0f, 0.6f, 1.0f};
    }
    RenderedImage a = render_with(instanced, GetParam());
    RenderedImage b = render_with(separate, GetParam());
    ASSERT_EQ(a.rgba8.size(), b.rgba8.size());
    std::size_t differing = 0, lit = 0;
    for (std::size_t i = 0; i < a.rgba8.size(); ++i) {
        if (std::abs(int(a.rgba8[i]) - int(b.rgba8[i])) > 1) ++differing;
        if (a.rgba8[i] > 0 && i % 4 != 3) ++lit;
    }
    EXPECT_EQ(differing, 0u);
    EXPECT_GT(lit, 3000u) << "the instances were not drawn";
}

INSTANTIATE_TEST_SUITE_P(Pipelines, PipelineParam, ::testing::Values("forward", "deferred"),
                         [](const auto& test_info) { return test_info.param; });

}  // namespace
}  // namespace eclat::test
