// A plane facing the camera, lit by one light at a known angle: the centre pixel must equal the
// Phong formula computed on the CPU, sRGB-encoded, within 1/255 per channel — for the lit image
// and for each component viewed alone.
#include "render_fixture.hpp"

namespace eclat::test {
namespace {

constexpr glm::ivec2 kSize{65, 65};  // odd, so the centre pixel lies on the optical axis (V = +Z)
const glm::vec3 kMaterial{0.8f, 0.5f, 0.3f};
const glm::vec3 kLightColor{1.0f, 0.9f, 0.8f};
const glm::vec3 kAmbient{0.3f, 0.35f, 0.4f};
const PhongParameters kPhong{0.2f, 0.7f, 0.5f, 8.0f};

struct LightCase {
    std::string name;
    float degrees;  // angle between the light direction and the plane normal, in the XZ plane
    float intensity;
};

void PrintTo(const LightCase& c, std::ostream* os) { *os << c.name << " (" << c.degrees << " deg)"; }

// The lit plane facing the camera, without a light yet.
Scene plane_scene() {
    Scene scene = empty_scene();
    scene.camera.position = {0, 0, 2};
    scene.camera.target = {0, 0, 0};
    scene.ambient = {kAmbient, 1.0f};
    Material m;
    m.base_color = glm::vec4(kMaterial, 1.0f);
    m.phong = kPhong;
    add_mesh(scene, make_plane(4.0f, 4.0f), m);
    return scene;
}

class PhongPlane : public ::testing::TestWithParam<LightCase> {
protected:
    Scene make_scene(glm::vec3 towards_light) const {
        Scene scene = plane_scene();
        Light light;
        light.type = LightType::directional;
        light.direction = -towards_light;
        light.color = kLightColor;
        light.intensity = GetParam().intensity;
        add_light(scene, light);
        return scene;
    }
};

TEST_P(PhongPlane, CentrePixelEqualsFormula) {
    const LightCase& c = GetParam();
    float rad = glm::radians(c.degrees);
    glm::vec3 L{std::sin(rad), 0.0f, std::cos(rad)};
    Scene scene = make_scene(L);
    PhongTerms expected = phong_reference({0, 0, 1}, L, {0, 0, 1}, kMaterial, kLightColor * c.intensity, kAmbient, kPhong);

    struct ViewCase {
        ViewMode mode;
        glm::vec3 value;
    };
    for (const ViewCase& v : {ViewCase{ViewMode::lit, expected.sum()}, ViewCase{ViewMode::ambient, expected.ambient},
                              ViewCase{ViewMode::diffuse, expected.diffuse}, ViewCase{ViewMode::specular, expected.specular}}) {
        RenderedImage image = render(scene, kSize, v.mode);
        glm::vec3 got = pixel(image, kSize.x / 2, kSize.y / 2);
        glm::vec3 want = to_display_bytes(v.value);
        for (int ch = 0; ch < 3; ++ch)
            EXPECT_NEAR(got[ch], want[ch], 1.0) << c.name << " view " << view_mode_name(v.mode) << " channel " << ch
                                                << " (linear expected " << v.value[ch] << ")";
    }
}

INSTANTIATE_TEST_SUITE_P(Angles, PhongPlane,
                         ::testing::Values(LightCase{"head_on", 0.0f, 1.0f}, LightCase{"thirty", 30.0f, 1.0f},
                                           LightCase{"sixty_dim", 60.0f, 0.6f}, LightCase{"grazing", 85.0f, 1.0f},
                                           LightCase{"back_facing", 120.0f, 1.0f}, LightCase{"behind", 180.0f, 1.0f}),
                         [](const auto& test_info) { return test_info.param.name; });

// A back-facing light must leave exactly the ambient term: the specular lobe must not leak
// through the surface (R·V can be positive there).
TEST(PhongPlaneProperties, BackFacingLightLeavesOnlyAmbient) {
    Scene scene = plane_scene();
    Light light;
    light.direction = glm::normalize(glm::vec3(-0.2f, 0.0f, 1.0f));  // light behind the plane
    add_light(scene, light);
    RenderedImage lit = render(scene, kSize, ViewMode::lit);
    RenderedImage ambient = render(scene, kSize, ViewMode::ambient);
    EXPECT_EQ(lit.rgba8, ambient.rgba8);
}

// A point light straight in front of the centre: L = V = N there, so diffuse and specular peak.
TEST(PhongPlaneProperties, PointLightOnAxis) {
    Scene scene = plane_scene();
    Light light;
    light.type = LightType::point;
    light.color = kLightColor;
    light.intensity = 0.5f;
    add_light(scene, light, {0, 0, 1});
    RenderedImage image = render(scene, kSize, ViewMode::lit);
    PhongTerms t = phong_reference({0, 0, 1}, {0, 0, 1}, {0, 0, 1}, kMaterial, kLightColor * 0.5f, kAmbient, kPhong);
    glm::vec3 got = pixel(image, kSize.x / 2, kSize.y / 2);
    glm::vec3 want = to_display_bytes(t.sum());
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(got[ch], want[ch], 1.0) << "channel " << ch;
}

}  // namespace
}  // namespace eclat::test
