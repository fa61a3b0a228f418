// The viewer's error band: blitted upright over the bottom of the output, the rest untouched.
#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include "render/gl_object.hpp"
#include "render/readback.hpp"
#include "render/text_overlay.hpp"
#include "render_fixture.hpp"

namespace {
struct Target {
    eclat::GlTexture texture;
    eclat::GlFramebuffer framebuffer;
    eclat::OutputTarget output;
};

Target blue_target(glm::ivec2 size) {
    Target t;
    GLuint name = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &name);
    t.texture = eclat::GlTexture(name);
    glTextureStorage2D(name, 1, GL_RGBA8, size.x, size.y);
    glCreateFramebuffers(1, &name);
    t.framebuffer = eclat::GlFramebuffer(name);
    glNamedFramebufferTexture(name, GL_COLOR_ATTACHMENT0, t.texture.get(), 0);
    const float blue[4] = {0, 0, 1, 1};
    glClearNamedFramebufferfv(name, GL_COLOR, 0, blue);
    t.output = {name, size};
    return t;
}

// Rows of distinct colours, so a band drawn upside down or shifted is caught.
eclat::ImageData striped_band(int width, int height) {
    eclat::ImageData band;
    band.width = width, band.height = height, band.source_channels = 4;
    band.pixels.resize(static_cast<std::size_t>(width) * height * 4);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            std::uint8_t* p = &band.pixels[(static_cast<std::size_t>(y) * width + x) * 4];
            p[0] = static_cast<std::uint8_t>(20 * y), p[1] = static_cast<std::uint8_t>(3 * x), p[2] = 7, p[3] = 255;
        }
    return band;
}
}  // namespace

TEST(TextOverlay, CoversTheBottomRowsUprightAndNothingElse) {
    eclat::test::shared_renderer();  // makes the shared context current
    Target t = blue_target({64, 32});
    eclat::ImageData band = striped_band(80, 10);  // wider than the output: cut at its right edge
    eclat::TextOverlay overlay;
    overlay.set(band);
    ASSERT_TRUE(overlay.visible());
    overlay.draw(t.output);
    std::vector<std::uint8_t> image = eclat::read_output_rgba8(t.output);  // top row first
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 64; ++x) {
            const std::uint8_t* p = &image[(static_cast<std::size_t>(y) * 64 + x) * 4];
            if (y < 22) {
                ASSERT_EQ(p[2], 255) << "above the band, at " << x << "," << y;
                ASSERT_EQ(p[0], 0);
            } else {
                const std::uint8_t* b = &band.pixels[(static_cast<std::size_t>(y - 22) * 80 + x) * 4];
                ASSERT_EQ(p[0], b[0]) << "band row " << y - 22 << " at x " << x;
                ASSERT_EQ(p[1], b[1]);
                ASSERT_EQ(p[2], b[2]);
            }
        }
    overlay.clear();
    EXPECT_FALSE(overlay.visible());
}
