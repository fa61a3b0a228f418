// Where the specular highlight sits on a sphere: ray-cast the same camera on the CPU, evaluate
// the Phong specular term at every pixel, and compare the highlight's centroid with the one in
// the rendered specular view.
#include "render_fixture.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace eclat::test {
namespace {

struct Centroid {
    glm::vec2 position{0};
    float weight = 0;
};

// Intensity-weighted centroid of the pixels brighter than half the peak.
template <class Value>
Centroid highlight_centroid(glm::ivec2 size, Value value) {
    float peak = 0;
    for (int y = 0; y < size.y; ++y)
        for (int x = 0; x < size.x; ++x) peak = std::max(peak, value(x, y));
    Centroid c;
    for (int y = 0; y < size.y; ++y)
        for (int x = 0; x < size.x; ++x) {
            float v = value(x, y);
            if (v < 0.5f * peak) continue;
            c.position += v * glm::vec2(x, y);
            c.weight += v;
        }
    if (c.weight > 0) c.position /= c.weight;
    return c;
}

TEST(SpecularHighlight, PositionMatchesRayCastReference) {
    constexpr glm::ivec2 size{161, 121};
    Scene scene = empty_scene();
    scene.camera.position = {0.3f, 0.4f, 4.0f};
    scene.camera.target = {0, 0, 0};
    scene.camera.fov_y_degrees = 40.0f;
    Material m;
    m.base_color = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    m.phong = {0.0f, 0.5f, 1.0f, 64.0f};
    add_mesh(scene, make_uv_sphere(256, 128), m);
    Light light;
    light.direction = -glm::normalize(glm::vec3(-1.0f, 1.2f, 0.8f));
    add_light(scene, light);
    RenderedImage image = render(scene, size, ViewMode::specular);

    // CPU reference: world-space ray casting against the analytic unit sphere.
    const CameraSettings& cam = scene.camera;
    glm::mat4 view = glm::lookAt(cam.position, cam.target, cam.up);
    glm::mat4 inv = glm::inverse(glm::perspective(glm::radians(cam.fov_y_degrees), float(size.x) / size.y, 0.05f, 100.0f) * view);
    glm::vec3 L = -light.direction;
    auto reference = [&](int x, int y) {
        glm::vec2 ndc{(x + 0.5f) / size.x * 2 - 1, 1 - (y + 0.5f) / size.y * 2};
        glm::vec4 far = inv * glm::vec4(ndc, 1, 1);
        glm::vec3 dir = glm::normalize(glm::vec3(far) / far.w - cam.position);
        float b = glm::dot(cam.position, dir);
        float disc = b * b - (glm::dot(cam.position, cam.position) - 1.0f);
        if (disc < 0) return 0.0f;
        glm::vec3 p = cam.position + dir * (-b - std::sqrt(disc));
        glm::vec3 N = glm::normalize(p);
        return phong_reference(N, L, -dir, glm::vec3(0.5f), glm::vec3(1), glm::vec3(0), m.phong).specular.r;
    };
    auto rendered = [&](int x, int y) { return linear_pixel(image, x, y).r; };

    Centroid want = highlight_centroid(size, reference);
    Centroid got = highlight_centroid(size, rendered);
    ASSERT_GT(want.weight, 0) << "reference has no highlight: test set-up is wrong";
    ASSERT_GT(got.weight, 0) << "no highlight rendered";
    EXPECT_NEAR(got.position.x, want.position.x, 1.0);
    EXPECT_NEAR(got.position.y, want.position.y, 1.0);
    // The highlight must be off-centre (up-left, towards the light), or the test proves little.
    EXPECT_LT(want.position.x, size.x / 2 - 5);
    EXPECT_LT(want.position.y, size.y / 2 - 5);
}

}  // namespace
}  // namespace eclat::test
