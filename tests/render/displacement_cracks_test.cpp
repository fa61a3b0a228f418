// Crack-free displacement: a flat-shaded cube (24 vertices, split normals along every edge) with
// a constant height map must grow into a closed, bigger cube. Each corner moves h along the
// normal averaged over its three faces, (±1, ±1, ±1)/√3, so the half-size becomes a = s/2 + h/√3.
// Seen down the diagonal through an orthographic camera its silhouette is a regular hexagon of
// circumradius a·√(8/3): every pixel inside the hexagon must be the cube (no background shows
// through a crack), and none outside it. Tessellated, the refined points between the corners move
// along the interpolated averaged normal, so the faces bulge (a face centre moves the whole h):
// still closed, and inside the hexagon of half-size s/2 + h.
#include "render_fixture.hpp"

#include <glm/gtc/constants.hpp>

namespace eclat::test {
namespace {

ImageData white_height() {
    ImageData img;
    img.width = img.height = 4;
    img.source_channels = 4;
    img.type = PixelType::u8;
    img.pixels.assign(4 * 4 * 4, 255);
    return img;
}

constexpr float kSize = 1.0f, kHeight = 0.15f;
constexpr int kPixels = 256;
constexpr float kHalfView = 1.2f;  // ortho half-height in world units

Scene displaced_cube(Displacement mode) {
    Scene scene = empty_scene();
    glm::vec3 diagonal = glm::normalize(glm::vec3(1, 1, 1));
    scene.camera.position = diagonal * 5.0f;
    scene.camera.target = glm::vec3(0);
    scene.camera.up = {0, 1, 0};
    scene.camera.orthographic = true;
    scene.camera.ortho_half_height = kHalfView;
    scene.ambient = {glm::vec3(1), 1.0f};
    Material m;
    m.base_color = {0.8f, 0.7f, 0.6f, 1.0f};
    m.phong = {1.0f, 0.0f, 0.0f, 2.0f};
    m.height_scale = kHeight;
    m.displacement = mode;
    scene.images.push_back(white_height());
    scene.image_files.push_back("(generated)");
    m.map(MapKind::height).image = 0;
    add_mesh(scene, make_cube(kSize), m);
    return scene;
}

// Whether the pixel centre (x, y) lies inside the regular hexagon of circumradius r centred in
// the image, with a vertex pointing up (the diagonal view of a cube with +Y up).
bool inside_hexagon(float x, float y, float r) {
    for (int k = 0; k < 6; ++k) {
        float angle = k * glm::pi<float>() / 3.0f;  // vertices at 90° + k·60°, so edge normals at k·60°
        if (x * std::cos(angle) + y * std::sin(angle) > r * std::sqrt(3.0f) / 2.0f) return false;
    }
    return true;
}

void expect_closed_cube(Displacement mode, float outer_half_size) {
    Scene scene = displaced_cube(mode);
    RenderedImage image = render(scene, {kPixels, kPixels});
    const float a = kSize / 2 + kHeight / std::sqrt(3.0f);
    const float r = a * std::sqrt(8.0f / 3.0f) / (2 * kHalfView) * kPixels;  // in pixels
    const float r_outer = outer_half_size * std::sqrt(8.0f / 3.0f) / (2 * kHalfView) * kPixels;
    const float margin = 1.5f;  // rasterisation at the silhouette
    int holes = 0, outside = 0, inside_count = 0;
    for (int y = 0; y < kPixels; ++y)
        for (int x = 0; x < kPixels; ++x) {
            float px = x + 0.5f - kPixels / 2.0f, py = kPixels / 2.0f - (y + 0.5f);
            bool covered = pixel(image, x, y) != glm::vec3(0);
            if (inside_hexagon(px, py, r - margin)) {
                ++inside_count;
                holes += !covered;
            } else if (!inside_hexagon(px, py, r_outer + margin)) {
                outside += covered;
            }
        }
    ::testing::Test::RecordProperty("holes", holes);
    EXPECT_GT(inside_count, 20000);
    EXPECT_EQ(holes, 0) << "background shows through inside the grown cube's silhouette";
    EXPECT_EQ(outside, 0) << "the cube grew past its analytic bound";
    // And it did grow: the undisplaced cube's hexagon is smaller by h/√3·√(8/3) ≈ 10 px here.
    scene.materials[0].displacement = Displacement::off;
    RenderedImage plain = render(scene, {kPixels, kPixels});
    const float r0 = kSize / 2 * std::sqrt(8.0f / 3.0f) / (2 * kHalfView) * kPixels;
    int plain_past = 0;
    for (int y = 0; y < kPixels; ++y)
        for (int x = 0; x < kPixels; ++x)
            if (!inside_hexagon(x + 0.5f - kPixels / 2.0f, kPixels / 2.0f - (y + 0.5f), r0 + margin))
                plain_past += pixel(plain, x, y) != glm::vec3(0);
    EXPECT_EQ(plain_past, 0);
}

TEST(DisplacementCracks, FlatCubeGrowsClosedWithVertexDisplacement) {
    expect_closed_cube(Displacement::vertex, kSize / 2 + kHeight / std::sqrt(3.0f));
}
TEST(DisplacementCracks, FlatCubeGrowsClosedWhenTessellated) {
    expect_closed_cube(Displacement::tessellated, kSize / 2 + kHeight);
}

}  // namespace
}  // namespace eclat::test
