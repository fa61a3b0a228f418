// `--tonemap filmic` against Blender 3.4's own Filmic render: assets/blender/make_filmic_reference.py
// rendered 48 emission patches of known linear radiance with Cycles (view Filmic, look None,
// exposure 0, no dither) to filmic.cycles.png. Each radiance goes through Éclat's output pass (the
// GLSL Filmic on its OCIO tables) as the HDR value of an ambient-lit plane; every channel must be
// within 2/255 of the patch's pixels in Blender's image, and within 1/255 of the CPU mirror. The
// same patches through two of Filmic's looks (filmic.<look>.cycles.png) check --look alike.
// Skipped without Blender's OCIO config (Debian's blender-data).
#include "render_fixture.hpp"

#include "assets/filmic_tables.hpp"
#include "core/json.hpp"
#include "render/frame/tone_curves.hpp"

namespace eclat::test {
namespace {

bool have_config() {
    try {
        find_filmic_config();
        return true;
    } catch (const Error&) {
        return false;
    }
}

// ambient 1024 (a power of two, so ambient × colour is exact) reaches Blender's brightest patch.
Scene radiance_plane(glm::vec3 linear) { return ambient_plane(linear / 1024.0f, 1024.0f); }

// Every patch of Blender's render `image` (look `look`) against Éclat's output pass; returns the
// largest difference from Blender in 1/255.
float compare_with_blender(const JsonDocument& doc, const std::string& image_name, FilmicLook look) {
    ImageData blender = load_image(source_path("assets/blender/") / image_name);
    EXPECT_EQ(blender.type, PixelType::u8);
    float max_vs_blender = 0.0f, max_vs_cpu = 0.0f;
    for (const Json& patch : doc.root().at("patches")) {
        glm::vec3 linear(patch["linear"][0].get<float>(), patch["linear"][1].get<float>(), patch["linear"][2].get<float>());
        const int x0 = patch["rect"][0], y0 = patch["rect"][1], w = patch["rect"][2], h = patch["rect"][3];
        // Blender's patch, its centre half (the edges see the neighbour through the pixel filter):
        // uniform, as Cycles gives an emitter seen directly.
        glm::vec3 want(-1.0f);
        for (int y = y0 + h / 4; y < y0 + 3 * h / 4; ++y)
            for (int x = x0 + w / 4; x < x0 + 3 * w / 4; ++x) {
                const std::uint8_t* p = &blender.pixels[(static_cast<std::size_t>(y) * blender.width + x) * 4];
                glm::vec3 v(p[0], p[1], p[2]);
                if (want.r < 0.0f) want = v;
                EXPECT_LE(glm::length(v - want), 1.0f)
                    << image_name << ": Blender's patch at " << x0 << "," << y0 << " is not uniform";
            }
        OffscreenRequest request;
        request.size = {8, 8};
        request.want_linear = true;
        request.frame.display = {0.0f, ToneMapper::filmic, look, SourceLocation("test")};
        RenderedImage image = shared_renderer().render(radiance_plane(linear), request);
        glm::vec3 hdr = linear_pixel(image, 4, 4);
        EXPECT_NEAR(hdr.g, linear.g, 1e-3f * std::max(1.0f, linear.g)) << "the HDR input is not the patch's radiance";
        glm::vec3 got = pixel(image, 4, 4);
        glm::vec3 cpu = linear_to_srgb(tone_map(ToneMapper::filmic, hdr, look)) * 255.0f;
        for (int k = 0; k < 3; ++k) {
            max_vs_blender = std::max(max_vs_blender, std::abs(got[k] - want[k]));
            max_vs_cpu = std::max(max_vs_cpu, std::abs(got[k] - cpu[k]));
            EXPECT_NEAR(got[k], want[k], 2.0f) << image_name << ": linear (" << linear.r << ", " << linear.g << ", " << linear.b
                                               << ") channel " << k << " vs Blender";
            EXPECT_NEAR(got[k], cpu[k], 1.0f) << image_name << ": linear (" << linear.r << ", " << linear.g << ", " << linear.b
                                              << ") channel " << k << " vs the CPU mirror";
        }
    }
    std::printf("filmic look '%s' vs Blender 3.4 (%s): max difference %.0f/255 (vs the CPU mirror %.2f/255)\n",
                filmic_look_name(look).c_str(), image_name.c_str(), max_vs_blender, max_vs_cpu);
    return max_vs_blender;
}

TEST(ToneMapping, FilmicMatchesBlendersFilmicRender) {
    if (!have_config()) GTEST_SKIP() << "no Blender OCIO config (blender-data)";
    JsonDocument doc = JsonDocument::load(source_path("assets/blender/filmic.patches.json"));
    compare_with_blender(doc, doc.root().at("image").get<std::string>(), FilmicLook::none);
}

// --look through the same 48 patches: Blender's renders with looks High Contrast and Very Low
// Contrast. A look ignored (look None's tables) is 16/255 off High Contrast's image, far past 2.
TEST(ToneMapping, FilmicLooksMatchBlendersFilmicRenders) {
    if (!have_config()) GTEST_SKIP() << "no Blender OCIO config (blender-data)";
    JsonDocument doc = JsonDocument::load(source_path("assets/blender/filmic.patches.json"));
    const Json& looks = doc.root().at("looks");
    ASSERT_EQ(looks.size(), 2u);
    for (const auto& [name, image] : looks.items()) {
        std::optional<FilmicLook> look = parse_filmic_look(name);
        ASSERT_TRUE(look) << name;
        compare_with_blender(doc, image.get<std::string>(), *look);
    }
}

TEST(ToneMapping, FilmicDiffersFromTheAnalyticCurves) {
    if (!have_config()) GTEST_SKIP() << "no Blender OCIO config (blender-data)";
    // Middle grey 0.18: Filmic puts it at display ~0.5 (sRGB byte ~128), where clamp gives 118.
    OffscreenRequest request;
    request.size = {8, 8};
    request.frame.display = {0.0f, ToneMapper::filmic};
    glm::vec3 grey = pixel(shared_renderer().render(radiance_plane(glm::vec3(0.18f)), request), 4, 4);
    EXPECT_NEAR(grey.g, 127.5f, 3.0f);
    request.frame.display = {0.0f, ToneMapper::none};
    EXPECT_NEAR(pixel(shared_renderer().render(radiance_plane(glm::vec3(0.18f)), request), 4, 4).g, 118.0f, 1.0f);
}

}  // namespace
}  // namespace eclat::test
