// The material maps, each checked against what it must do — not against a golden:
// AO touches ambient only, height moves the surface by exactly height × scale, tessellation
// gives a coarse mesh a dense silhouette, a flat normal map changes nothing, and mirrored UVs
// (tangent w = −1) keep normal-mapped bumps lit from the light's side.
#include "render_fixture.hpp"

#include <functional>

namespace eclat::test {
namespace {

ImageData image_from(int w, int h, const std::function<glm::vec4(float u, float v)>& texel) {
    ImageData img;
    img.width = w;
    img.height = h;
    img.source_channels = 4;
    img.type = PixelType::u8;
    img.pixels.resize(static_cast<std::size_t>(w) * h * 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            glm::vec4 c = glm::clamp(texel((x + 0.5f) / w, (y + 0.5f) / h), 0.0f, 1.0f);
            for (int k = 0; k < 4; ++k)
                img.pixels[(static_cast<std::size_t>(y) * w + x) * 4 + k] = static_cast<std::uint8_t>(std::lround(c[k] * 255));
        }
    return img;
}

ImageData solid(glm::vec4 c) {
    return image_from(4, 4, [c](float, float) { return c; });
}

int add_image(Scene& scene, ImageData image) {
    scene.images.push_back(std::move(image));
    scene.image_files.push_back("(generated)");
    return static_cast<int>(scene.images.size() - 1);
}

Scene sphere_scene(Material m, int segments = 128, int rings = 64, float radius = 1.0f) {
    Scene scene = empty_scene();
    scene.camera.position = {0, 0, 4};
    scene.ambient = {glm::vec3(1), 1.0f};
    add_mesh(scene, make_uv_sphere(segments, rings, radius), m);
    Light light;
    light.direction = -glm::normalize(glm::vec3(0.4f, 0.5f, 1.0f));
    add_light(scene, light);
    return scene;
}

Material plain_material() {
    Material m;
    m.base_color = {0.7f, 0.6f, 0.5f, 1.0f};
    m.phong = {0.3f, 0.7f, 0.4f, 16.0f};
    return m;
}

std::size_t covered_pixels(const RenderedImage& image) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < image.rgba8.size(); i += 4) n += (image.rgba8[i] | image.rgba8[i + 1] | image.rgba8[i + 2]) != 0;
    return n;
}

int max_channel_difference(const RenderedImage& a, const RenderedImage& b) {
    int worst = 0;
    for (std::size_t i = 0; i < a.rgba8.size(); ++i) worst = std::max(worst, std::abs(int(a.rgba8[i]) - int(b.rgba8[i])));
    return worst;
}

// --- ambient occlusion ---------------------------------------------------------------------

TEST(MaterialAo, ZeroOcclusionBlackensAmbientOnly) {
    Material m = plain_material();
    Scene scene = sphere_scene(m);
    scene.materials[0].map(MapKind::occlusion).image = add_image(scene, solid({0, 0, 0, 1}));
    scene.materials[0].occlusion_strength = 1.0f;
    constexpr glm::ivec2 size{96, 96};

    RenderedImage ambient = render(scene, size, ViewMode::ambient);
    EXPECT_EQ(covered_pixels(ambient), 0u) << "AO = 0 with strength 1 must leave no ambient light";

    Scene no_ao = sphere_scene(m);
    for (ViewMode v : {ViewMode::diffuse, ViewMode::specular}) {
        RenderedImage with = render(scene, size, v);
        RenderedImage without = render(no_ao, size, v);
        EXPECT_EQ(with.rgba8, without.rgba8) << "AO changed the " << view_mode_name(v) << " term";
        EXPECT_GT(covered_pixels(with), 100u) << "the " << view_mode_name(v) << " view is empty: nothing was compared";
    }
}

TEST(MaterialAo, SwitchedOffAmbientEqualsKaTimesMaterial) {
    Material m = plain_material();
    Scene scene = sphere_scene(m);
    scene.materials[0].map(MapKind::occlusion).image = add_image(scene, solid({0, 0, 0, 1}));
    scene.maps.occlusion = false;
    constexpr glm::ivec2 size{97, 97};
    RenderedImage ambient = render(scene, size, ViewMode::ambient);
    glm::vec3 want = to_display_bytes(m.phong.ka * glm::vec3(m.base_color));
    glm::vec3 got = pixel(ambient, size.x / 2, size.y / 2);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1.0);
}

TEST(MaterialAo, HalfStrengthHalvesTheOcclusion) {
    Material m = plain_material();
    Scene scene = sphere_scene(m);
    scene.materials[0].map(MapKind::occlusion).image = add_image(scene, solid({0, 0, 0, 1}));
    scene.materials[0].occlusion_strength = 0.5f;
    constexpr glm::ivec2 size{97, 97};
    RenderedImage ambient = render(scene, size, ViewMode::ambient);
    glm::vec3 want = to_display_bytes(0.5f * m.phong.ka * glm::vec3(m.base_color));
    glm::vec3 got = pixel(ambient, size.x / 2, size.y / 2);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1.0);
}

// --- height displacement -------------------------------------------------------------------

TEST(MaterialHeight, ConstantHeightGrowsTheSilhouetteLikeALargerSphere) {
    constexpr glm::ivec2 size{256, 256};
    Material displaced = plain_material();
    Scene scene = sphere_scene(displaced);
    scene.materials[0].map(MapKind::height).image = add_image(scene, solid({1, 1, 1, 1}));
    scene.materials[0].height_scale = 0.2f;
    scene.materials[0].displacement = Displacement::vertex;
    std::size_t displaced_area = covered_pixels(render(scene, size));

    Scene big = sphere_scene(plain_material(), 128, 64, 1.2f);
    std::size_t big_area = covered_pixels(render(big, size));
    RecordProperty("displaced_area", std::to_string(displaced_area));
    RecordProperty("radius_1_2_area", std::to_string(big_area));
    EXPECT_NEAR(double(displaced_area), double(big_area), 0.01 * big_area);

    scene.materials[0].displacement = Displacement::off;
    std::size_t off_area = covered_pixels(render(scene, size));
    Scene unit = sphere_scene(plain_material());
    std::size_t unit_area = covered_pixels(render(unit, size));
    EXPECT_NEAR(double(off_area), double(unit_area), 0.01 * unit_area);
    EXPECT_GT(big_area, unit_area * 13 / 10) << "the radii must be distinguishable at this size";
}

TEST(MaterialHeight, TessellatedCoarseSphereMatchesDenseVertexSphere) {
    constexpr glm::ivec2 size{256, 256};
    ImageData rock = load_image(source_path("assets/textures/rock/height.png"));
    auto make = [&](int segments, int rings, Displacement mode) {
        Material m = plain_material();
        Scene scene = sphere_scene(m, segments, rings);
        scene.materials[0].map(MapKind::height).image = add_image(scene, rock);
        scene.materials[0].height_scale = 0.2f;
        scene.materials[0].displacement = mode;
        return render(scene, size);
    };
    RenderedImage dense = make(256, 128, Displacement::vertex);
    RenderedImage coarse_tess = make(16, 8, Displacement::tessellated);
    RenderedImage coarse_vertex = make(16, 8, Displacement::vertex);

    auto silhouette_mismatch = [&](const RenderedImage& a, const RenderedImage& b) {
        std::size_t n = 0;
        for (std::size_t i = 0; i < a.rgba8.size(); i += 4) {
            bool ca = (a.rgba8[i] | a.rgba8[i + 1] | a.rgba8[i + 2]) != 0;
            bool cb = (b.rgba8[i] | b.rgba8[i + 1] | b.rgba8[i + 2]) != 0;
            n += ca != cb;
        }
        return double(n) / double(covered_pixels(a));
    };
    double tess_error = silhouette_mismatch(dense, coarse_tess);
    double vertex_error = silhouette_mismatch(dense, coarse_vertex);
    RecordProperty("tessellated_silhouette_mismatch", std::to_string(tess_error));
    RecordProperty("coarse_vertex_silhouette_mismatch", std::to_string(vertex_error));
    EXPECT_LT(tess_error, 0.02) << "tessellated 16x8 silhouette differs from the dense one";
    EXPECT_GT(vertex_error, 2.0 * tess_error) << "without tessellation the coarse sphere should be clearly worse";
}

// --- normal mapping ------------------------------------------------------------------------

// (0.5, 0.5, 1) exactly needs more than 8 bits: 8-bit 128/255 is 0.502, a 0.2° tilt that moves
// grazing pixels by 2/255. A 16-bit map holds 0.500008.
ImageData flat_normal_map_16bit() {
    ImageData img;
    img.width = img.height = 4;
    img.source_channels = 3;
    img.type = PixelType::u16;
    img.pixels.resize(4 * 4 * 4 * 2);
    auto* p = reinterpret_cast<std::uint16_t*>(img.pixels.data());
    for (int i = 0; i < 16; ++i) {
        p[i * 4 + 0] = 32768;
        p[i * 4 + 1] = 32768;
        p[i * 4 + 2] = 65535;
        p[i * 4 + 3] = 65535;
    }
    return img;
}

TEST(MaterialNormal, FlatNormalMapChangesNothing) {
    constexpr glm::ivec2 size{128, 128};
    Scene plain = sphere_scene(plain_material());
    Scene mapped = sphere_scene(plain_material());
    mapped.materials[0].map(MapKind::normal).image = add_image(mapped, flat_normal_map_16bit());
    EXPECT_LE(max_channel_difference(render(plain, size), render(mapped, size)), 1);
}

TEST(MaterialNormal, NormalViewOfUnmappedSphereFacesTheCamera) {
    constexpr glm::ivec2 size{65, 65};
    Scene scene = sphere_scene(plain_material());
    RenderedImage image = render(scene, size, ViewMode::normal);
    glm::vec3 got = pixel(image, size.x / 2, size.y / 2);
    EXPECT_NEAR(got.r, 127.5, 1.0);
    EXPECT_NEAR(got.g, 127.5, 1.0);
    EXPECT_NEAR(got.b, 255.0, 1.0);
}

// A round bump as a tangent-space normal map (OpenGL: +x along +u, +y towards the image top).
ImageData bump_normal_map() {
    return image_from(128, 128, [](float u, float v) {
        float dx = u - 0.5f, dy = 0.5f - v;  // dy > 0 towards the image top
        float r = std::sqrt(dx * dx + dy * dy);
        glm::vec3 n(0, 0, 1);
        if (r < 0.35f && r > 1e-4f) {
            // A cosine bump: h falls with r, so the normal (−∂h/∂x, −∂h/∂y, 1) leans outwards.
            float falloff = 1.5f * std::sin(r / 0.35f * 3.14159265f);  // −dh/dr
            n = glm::normalize(glm::vec3(falloff * dx / r, falloff * dy / r, 1.0f));
        }
        return glm::vec4(n * 0.5f + 0.5f, 1.0f);
    });
}

struct BumpLighting {
    float left_top = 0, left_bottom = 0, right_top = 0, right_bottom = 0;
};

// Renders the mirrored-UV plane (left half's UVs flipped, tangent w = −1 there) with a bump in
// each half, lit from above, and returns the mean brightness above and below each bump centre.
BumpLighting light_mirrored_bumps(bool ignore_handedness) {
    constexpr glm::ivec2 size{200, 100};
    Scene scene = empty_scene();
    scene.camera.position = {0, 0, 2.414f};  // fovY 45: the 4 × 2 plane fills the image
    scene.ambient = {glm::vec3(0), 0.0f};
    Material m = plain_material();
    m.phong = {0.0f, 1.0f, 0.0f, 1.0f};
    MeshData mesh = make_mirrored_uv_plane(4.0f, 2.0f, 2);
    if (ignore_handedness)  // what an engine that reads TANGENT as vec3 does
        for (auto& t : mesh.tangents) t.w = 1.0f;
    add_mesh(scene, std::move(mesh), m);
    scene.materials[0].map(MapKind::normal).image = add_image(scene, bump_normal_map());
    Light light;
    light.direction = -glm::normalize(glm::vec3(0.0f, 1.0f, 0.6f));
    add_light(scene, light);
    RenderedImage image = render(scene, size, ViewMode::diffuse);

    BumpLighting out;
    auto mean = [&](int x0, int x1, int y0, int y1) {
        float sum = 0;
        int n = 0;
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x, ++n) sum += linear_pixel(image, x, y).r;
        return sum / n;
    };
    // Bump centres at x = ±1 on the plane: pixel columns 50 and 150; centre row 50.
    out.left_top = mean(35, 65, 25, 45);
    out.left_bottom = mean(35, 65, 55, 75);
    out.right_top = mean(135, 165, 25, 45);
    out.right_bottom = mean(135, 165, 55, 75);
    return out;
}

TEST(MaterialNormal, MirroredUvBumpsAreLitFromTheSameSide) {
    BumpLighting b = light_mirrored_bumps(false);
    RecordProperty("left_top", std::to_string(b.left_top));
    RecordProperty("right_top", std::to_string(b.right_top));
    RecordProperty("left_bottom", std::to_string(b.left_bottom));
    RecordProperty("right_bottom", std::to_string(b.right_bottom));
    EXPECT_GT(b.right_top, 1.3f * b.right_bottom) << "the light is above: the bump's upper slope must be brighter";
    EXPECT_GT(b.left_top, 1.3f * b.left_bottom) << "mirrored half lit from the wrong side";
    EXPECT_NEAR(b.left_top, b.right_top, 0.03f * b.right_top);
    EXPECT_NEAR(b.left_bottom, b.right_bottom, 0.03f * b.right_bottom);
}

TEST(MaterialNormal, IgnoringTangentHandednessIsDetected) {
    // The check above must fail when w is ignored: the mirrored half's bump is then lit from below.
    BumpLighting b = light_mirrored_bumps(true);
    EXPECT_LT(b.left_top, b.left_bottom);
    EXPECT_GT(b.right_top, b.right_bottom);
}

}  // namespace
}  // namespace eclat::test
