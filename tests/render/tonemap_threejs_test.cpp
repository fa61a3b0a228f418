// Éclat's AgX and Neutral against three.js r187's AgXToneMapping / NeutralToneMapping on the
// same linear input. tests/data/tonemap-refs/threejs-*.json hold three.js's 8-bit sRGB output
// for each linear colour (written by bench/peers/tonemap_refs.mjs in headless Chromium); here the
// same colours go through Éclat's output pass (tonemap.frag, the GLSL curves) as the HDR value of
// a plane lit by ambient alone, and each channel must agree within 1/255.
#include "render_fixture.hpp"

#include "core/json.hpp"

namespace eclat::test {
namespace {

// A plane whose HDR value is exactly `linear`: ambient 64 (a power of two) × base colour
// linear/64, so the product is exact in float and the inputs (float16 values) survive rgba16f.
Scene patch_scene(glm::vec3 linear) { return ambient_plane(linear / 64.0f, 64.0f); }

void expect_agreement(const std::string& file, ToneMapper mapper) {
    JsonDocument doc = JsonDocument::load(source_path("tests/data/tonemap-refs/" + file));
    const Json& patches = doc.root().at("patches");
    ASSERT_GE(patches.size(), 80u) << file;
    float max_difference = 0.0f;
    int exact = 0;
    for (const Json& patch : patches) {
        glm::vec3 linear(patch["linear"][0].get<float>(), patch["linear"][1].get<float>(), patch["linear"][2].get<float>());
        glm::vec3 three(patch["srgb8"][0].get<float>(), patch["srgb8"][1].get<float>(), patch["srgb8"][2].get<float>());
        ASSERT_LE(std::max(linear.r, std::max(linear.g, linear.b)), 64.0f) << "patch_scene's base colour would exceed 1";
        OffscreenRequest request;
        request.size = {8, 8};
        request.want_linear = true;
        request.frame.display = {0.0f, mapper};  // exposure 0 stops = toneMappingExposure 1
        RenderedImage image = shared_renderer().render(patch_scene(linear), request);
        ASSERT_EQ(linear_pixel(image, 4, 4), linear) << "the HDR input is not the reference's";
        glm::vec3 got = pixel(image, 4, 4);
        glm::vec3 d = glm::abs(got - three);
        max_difference = std::max(max_difference, std::max(d.r, std::max(d.g, d.b)));
        exact += got == three ? 1 : 0;
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(got[k], three[k], 1.0f)
                << file << " linear (" << linear.r << ", " << linear.g << ", " << linear.b << ") channel " << k;
    }
    // The measured agreement, for docs/gltf.md.
    std::printf("%s: %zu patches, %d identical, max difference %.0f/255\n", file.c_str(), patches.size(), exact, max_difference);
}

TEST(ToneMapping, AgxAgreesWithThreeJs) { expect_agreement("threejs-agx.json", ToneMapper::agx); }

TEST(ToneMapping, NeutralAgreesWithThreeJs) { expect_agreement("threejs-neutral.json", ToneMapper::neutral); }

}  // namespace
}  // namespace eclat::test
