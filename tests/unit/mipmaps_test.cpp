#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <random>
#include <string>
#include <utility>
#include <vector>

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

ImageData random_u8(int w, int h, std::mt19937& rng) {
    ImageData img;
    img.width = w;
    img.height = h;
    img.source_channels = 4;
    img.pixels.resize(static_cast<std::size_t>(w) * h * 4);
    std::uniform_int_distribution<int> byte(0, 255);
    for (std::uint8_t& b : img.pixels) b = static_cast<std::uint8_t>(byte(rng));
    return img;
}

// Every 8-bit path this CPU runs, by name, so a machine that picks AVX2 still tests SSE2.
std::vector<std::pair<MipPath, std::string>> eight_bit_paths() {
    std::vector<std::pair<MipPath, std::string>> paths{{MipPath::automatic, "automatic"}, {MipPath::tables, "tables"}};
    if (mip_path_available(MipPath::sse2)) paths.emplace_back(MipPath::sse2, "SSE2");
    if (mip_path_available(MipPath::avx2)) paths.emplace_back(MipPath::avx2, "AVX2");
    return paths;
}

void expect_same_chain(const ImageData& base, bool srgb, const std::string& what) {
    const std::vector<ImageData> reference = build_mip_chain_generic(base, srgb);
    for (const auto& [path, path_name] : eight_bit_paths()) {
        const std::vector<ImageData> fast = build_mip_chain(base, srgb, path);
        ASSERT_EQ(fast.size(), reference.size()) << what;
        for (std::size_t level = 0; level < fast.size(); ++level) {
            ASSERT_EQ(fast[level].width, reference[level].width) << what << " " << path_name << " level " << level + 1;
            ASSERT_EQ(fast[level].height, reference[level].height) << what << " " << path_name << " level " << level + 1;
            ASSERT_EQ(fast[level].pixels.size(), reference[level].pixels.size())
                << what << " " << path_name << " level " << level + 1;
            for (std::size_t i = 0; i < fast[level].pixels.size(); ++i)
                ASSERT_EQ(fast[level].pixels[i], reference[level].pixels[i])
                    << what << " " << path_name << " level " << level + 1 << " texel " << i / 4 << " component " << i % 4;
        }
    }
}

TEST(Mipmaps, ThePathsAvailableAreTheOnesTheCpuRuns) {
    EXPECT_TRUE(mip_path_available(MipPath::automatic));
    EXPECT_TRUE(mip_path_available(MipPath::tables));
    EXPECT_TRUE(mip_path_available(MipPath::generic));
#if defined(__x86_64__)
    EXPECT_TRUE(mip_path_available(MipPath::sse2));
    EXPECT_EQ(mip_path_available(MipPath::avx2), __builtin_cpu_supports("avx2") != 0);
#endif
}

// Each 8-bit path against the per-component reference: random bytes at odd, even, thin and
// chunk-straddling sizes (the SSE2 loop works in chunks of 128 output texels, the AVX2 one in
// steps of 8 output texels, then pairs, then one; both send 1-wide or 1-high levels to the
// table loop), sRGB and linear.
TEST(Mipmaps, EightBitPathMatchesTheGenericReferenceByteForByte) {
    std::mt19937 rng(20261224);
    const int sizes[][2] = {{1, 1},   {2, 2},   {3, 3},   {1, 9},   {9, 1},     {2, 7},     {7, 2},    {5, 4},
                            {64, 64}, {65, 63}, {257, 3}, {3, 257}, {300, 301}, {512, 128}, {1023, 17}};
    for (const auto& size : sizes) {
        const ImageData img = random_u8(size[0], size[1], rng);
        for (bool srgb : {false, true})
            expect_same_chain(img, srgb, std::to_string(size[0]) + "x" + std::to_string(size[1]) + (srgb ? " sRGB" : " linear"));
    }
}

// Every width 1..40 (output widths 1..20: each remainder of the AVX2 path's 8-texel step and
// pair, and the odd source column it leaves unread) at even and odd heights, and tall, thin
// images whose levels stay wide enough for the vector paths the longest.
TEST(Mipmaps, EightBitPathMatchesTheReferenceAtEveryNarrowWidth) {
    std::mt19937 rng(20261225);
    for (int w = 1; w <= 40; ++w)
        for (int h : {1, 2, 3, 6, 7}) {
            const ImageData img = random_u8(w, h, rng);
            for (bool srgb : {false, true})
                expect_same_chain(img, srgb, std::to_string(w) + "x" + std::to_string(h) + (srgb ? " sRGB" : " linear"));
        }
    for (const auto& size : {std::array<int, 2>{3, 1000}, std::array<int, 2>{17, 999}, std::array<int, 2>{1000, 5}}) {
        const ImageData img = random_u8(size[0], size[1], rng);
        for (bool srgb : {false, true})
            expect_same_chain(img, srgb, std::to_string(size[0]) + "x" + std::to_string(size[1]) + (srgb ? " sRGB" : " linear"));
    }
}

// Random bytes rarely land a mean next to an sRGB threshold or a rounding tie; every pair
// (a, b) in 2×2 blocks of a a / b b does, for each byte the means of two values can reach,
// and blocks of a b / a b with a single differing texel give the quarter steps between.
TEST(Mipmaps, EightBitPathMatchesTheReferenceOnEveryPairOfBytes) {
    ImageData img;
    img.width = 512;
    img.height = 512;
    img.source_channels = 4;
    img.pixels.resize(512u * 512u * 4u);
    for (int a = 0; a < 256; ++a)
        for (int b = 0; b < 256; ++b) {
            const int bx = b * 2, by = a * 2;
            const std::uint8_t block[4] = {static_cast<std::uint8_t>(a), static_cast<std::uint8_t>(a),
                                           static_cast<std::uint8_t>(b), static_cast<std::uint8_t>((a + b) % 256)};
            for (int t = 0; t < 4; ++t) {
                const std::size_t texel = static_cast<std::size_t>(by + t / 2) * 512 + static_cast<std::size_t>(bx + t % 2);
                for (int k = 0; k < 4; ++k) img.pixels[texel * 4 + static_cast<std::size_t>(k)] = block[(t + k) % 4];
            }
        }
    expect_same_chain(img, true, "pairs sRGB");
    expect_same_chain(img, false, "pairs linear");
}

}  // namespace
}  // namespace eclat
