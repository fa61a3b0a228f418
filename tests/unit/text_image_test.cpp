// The viewer's error line: text drawn by OIIO + FreeType into an opaque band.
#include <gtest/gtest.h>

#include <filesystem>

#include "assets/text_image.hpp"

using eclat::render_text_band;

namespace {
// Pixels brighter than the band's background (red 0.35 → 89): the glyphs.
int bright_pixels(const eclat::ImageData& image, int x0, int x1) {
    int n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = x0; x < x1; ++x) {
            const std::uint8_t* p = &image.pixels[(static_cast<std::size_t>(y) * image.width + x) * 4];
            if (p[1] > 128) ++n;  // green: 0.03 in the background, 0.92 in the text
        }
    return n;
}
}  // namespace

TEST(TextImage, AnEmptyLineIsAPlainOpaqueBand) {
    eclat::TextBand band = render_text_band("", 200, 14);
    EXPECT_FALSE(band.text_drawn);
    ASSERT_EQ(band.image.width, 200);
    ASSERT_EQ(band.image.height, 22);  // 1.6 × 14, rounded
    ASSERT_EQ(band.image.pixels.size(), 200u * 22u * 4u);
    EXPECT_EQ(bright_pixels(band.image, 0, 200), 0);
    for (std::size_t i = 0; i < band.image.pixels.size(); i += 4) {
        ASSERT_EQ(band.image.pixels[i + 0], 89);
        ASSERT_EQ(band.image.pixels[i + 3], 255);
    }
}

TEST(TextImage, TextLightsPixelsOnlyWhereItIs) {
    if (!std::filesystem::exists("/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf"))
        GTEST_SKIP() << "fonts-dejavu-core is not installed (scripts/install-deps.sh installs it)";
    eclat::TextBand band = render_text_band("scene.json:3:5: error", 600, 14);
    ASSERT_TRUE(band.text_drawn);
    // 21 monospace glyphs at 14 px are about 180 px wide, from x = 7.
    EXPECT_GT(bright_pixels(band.image, 0, 200), 100);
    EXPECT_EQ(bright_pixels(band.image, 260, 600), 0);
    // A longer line reaches further right.
    eclat::TextBand longer = render_text_band(std::string(60, 'M'), 600, 14);
    EXPECT_GT(bright_pixels(longer.image, 260, 600), 100);
}
