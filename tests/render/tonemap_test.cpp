// The output pass's exposure and tone mappers against their CPU mirror (render/frame/
// tone_curves.cpp, whose formulas tests/unit/tone_curves_test.cpp checks): a plane lit by
// ambient alone has a known HDR value; every pixel of the 8-bit output must equal
// sRGB(curve(HDR · 2^exposure)) within 1/255, for each curve and a few exposures.
#include "render_fixture.hpp"

#include "render/frame/tone_curves.hpp"

namespace eclat::test {
namespace {

struct Case {
    ToneMapper mapper;
    float exposure;
};

TEST(ToneMapping, OutputPixelEqualsTheCpuCurve) {
    constexpr glm::ivec2 size{32, 32};
    for (glm::vec3 color : {glm::vec3(0.9f, 0.5f, 0.2f), glm::vec3(0.1f, 0.8f, 0.95f)})
        for (float ambient : {0.3f, 2.5f})
            for (Case c : {Case{ToneMapper::none, 0.0f}, Case{ToneMapper::none, -1.0f}, Case{ToneMapper::neutral, 0.0f},
                           Case{ToneMapper::neutral, 1.5f}, Case{ToneMapper::aces, 0.0f}, Case{ToneMapper::aces, -0.5f},
                           Case{ToneMapper::agx, 0.0f}, Case{ToneMapper::agx, 2.0f}}) {
                Scene scene = ambient_plane(color, ambient);
                OffscreenRequest request;
                request.size = size;
                request.want_linear = true;
                request.frame.display = {c.exposure, c.mapper};
                RenderedImage image = shared_renderer().render(scene, request);
                glm::vec3 hdr = linear_pixel(image, 16, 16);  // the rgba16f value the curve saw
                ASSERT_NEAR(hdr.r, color.r * ambient, 0.01f);
                glm::vec3 expected = display_encode(hdr, c.exposure, c.mapper) * 255.0f;
                glm::vec3 got = pixel(image, 16, 16);
                for (int k = 0; k < 3; ++k)
                    EXPECT_NEAR(got[k], expected[k], 1.0f)
                        << tone_mapper_name(c.mapper) << " exposure " << c.exposure << " ambient " << ambient << " channel " << k;
            }
}

TEST(ToneMapping, TheCurvesDifferWhereTheyShould) {
    // A bright input: clamp saturates, the others do not, and each differs from the others.
    Scene scene = ambient_plane({0.9f, 0.5f, 0.2f}, 2.5f);
    std::vector<glm::vec3> seen;
    for (ToneMapper m : {ToneMapper::none, ToneMapper::neutral, ToneMapper::aces, ToneMapper::agx}) {
        OffscreenRequest request;
        request.size = {16, 16};
        request.frame.display.tonemap = m;
        seen.push_back(pixel(shared_renderer().render(scene, request), 8, 8));
    }
    EXPECT_EQ(seen[0].r, 255.0f);
    for (std::size_t i = 1; i < seen.size(); ++i) {
        EXPECT_LT(seen[i].r, 255.0f) << tone_mapper_name(ToneMapper(i));
        for (std::size_t j = 0; j < i; ++j) EXPECT_NE(seen[i], seen[j]) << i << " vs " << j;
    }
}

}  // namespace
}  // namespace eclat::test
