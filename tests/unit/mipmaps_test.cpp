#include <gtest/gtest.h>

#include <cstring>

#include "assets/mipmaps.hpp"

namespace eclat {
namespace {

ImageData checker_u8(int w, int h, std::uint8_t a, std::uint8_t b) {
    ImageData img;
    img.width = w;
    img.height = h;
    img.source_channels = 4;
    img.pixels.resize(static_cast<std::size_t>(w) * h * 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = 0; k < 4; ++k)
                img.pixels[(static_cast<std::size_t>(y) * w + x) * 4 + k] = k == 3 ? 255 : ((x + y) % 2 ? a : b);
    return img;
}

TEST(Mipmaps, ChainHalvesDownToOneByOne) {
    auto chain = build_mip_chain(checker_u8(512, 128, 0, 255), false);
    ASSERT_EQ(chain.size(), 9u);  // 256x64 ... 1x1
    EXPECT_EQ(chain[0].width, 256);
    EXPECT_EQ(chain[0].height, 64);
    EXPECT_EQ(chain[6].width, 4);
    EXPECT_EQ(chain[6].height, 1);
    EXPECT_EQ(chain.back().width, 1);
    EXPECT_EQ(chain.back().height, 1);
    EXPECT_EQ(mip_level_count(512, 128), 10);
    EXPECT_EQ(mip_level_count(1, 1), 1);
}

TEST(Mipmaps, LinearDataAveragesItsValues) {
    auto chain = build_mip_chain(checker_u8(4, 4, 0, 200), false);
    EXPECT_EQ(chain[0].pixels[0], 100);
    EXPECT_EQ(chain[0].pixels[3], 255);
}

TEST(Mipmaps, SrgbAveragesInLinearLight) {
    // Black and white average to linear 0.5, which is sRGB 188 — not 128, which a naive byte
    // average (or a linear texture's filter) would give.
    auto chain = build_mip_chain(checker_u8(4, 4, 0, 255), true);
    EXPECT_EQ(chain[0].pixels[0], 188);
    EXPECT_EQ(chain[0].pixels[3], 255) << "alpha is never sRGB";
}

TEST(Mipmaps, OddSizesClampAtTheEdge) {
    auto chain = build_mip_chain(checker_u8(3, 3, 0, 100), false);
    ASSERT_EQ(chain.size(), 1u);
    EXPECT_EQ(chain[0].width, 1);
    EXPECT_EQ(chain[0].pixels[0], 50);
}

TEST(Mipmaps, SixteenBitStaysSixteenBit) {
    ImageData img;
    img.width = img.height = 2;
    img.type = PixelType::u16;
    img.pixels.resize(2 * 2 * 4 * 2);
    std::uint16_t values[16] = {0, 0, 0, 65535, 65535, 65535, 65535, 65535, 0, 0, 0, 65535, 65535, 65535, 65535, 65535};
    std::memcpy(img.pixels.data(), values, sizeof values);
    auto chain = build_mip_chain(img, false);
    ASSERT_EQ(chain.size(), 1u);
    std::uint16_t out[4];
    std::memcpy(out, chain[0].pixels.data(), sizeof out);
    EXPECT_EQ(chain[0].type, PixelType::u16);
    EXPECT_EQ(out[0], 32768);
}

}  // namespace
}  // namespace eclat
