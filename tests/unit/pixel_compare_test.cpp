// The in-process comparison of PNG goldens (assets/pixel_compare.hpp) against OpenImageIO's,
// which it replaces for the threshold metric: on a set of pairs (threshold edges, failing
// fractions at the limit, several 4096-pixel batches, a changed alpha, size mismatches) both
// give the same verdict, the same numbers to the last bit and the same diff image; goldens the
// in-process path must not take (yee metric, translucent, RGB-only or 16-bit files) go to
// OpenImageIO; and a run of PNG comparisons never maps the module.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "assets/image.hpp"
#include "assets/image_compare.hpp"
#include "assets/pixel_compare.hpp"

#include "test_files.hpp"

namespace fs = std::filesystem;
namespace OIIO = OIIO_NAMESPACE;
using eclat::CompareBackend;
using eclat::CompareMetric;
using eclat::CompareResult;
using eclat::CompareTolerance;

using eclat_test::fresh_dir;
using eclat_test::write_oiio_image;

namespace {
bool oiio_module_mapped() {
    std::ifstream maps("/proc/self/maps");
    std::string line;
    while (std::getline(maps, line))
        if (line.find("libeclat_oiio") != std::string::npos) return true;
    return false;
}

struct Lcg {
    std::uint32_t state;
    std::uint32_t next() { return state = state * 1664525u + 1013904223u; }
};

// 300×200 (60000 pixels: 15 of OpenImageIO's 4096-pixel batches), opaque, varied colours.
constexpr int kWidth = 300, kHeight = 200;
std::vector<std::uint8_t> golden_pixels() {
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(kWidth) * kHeight * 4);
    Lcg lcg{7};
    for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = i % 4 == 3 ? 255 : static_cast<std::uint8_t>(lcg.next() >> 24);
    return rgba;
}

// `base` with every `stride`-th pixel's channel `channel` moved by `delta` (clamped), from `first`.
std::vector<std::uint8_t> changed(std::vector<std::uint8_t> rgba, int delta, std::size_t stride, int channel,
                                  std::size_t first = 0) {
    for (std::size_t p = first; p < rgba.size() / 4; p += stride) {
        const int v = rgba[p * 4 + static_cast<std::size_t>(channel)] + delta;
        rgba[p * 4 + static_cast<std::size_t>(channel)] = static_cast<std::uint8_t>(v < 0 ? 0 : v > 255 ? 255 : v);
    }
    return rgba;
}

// Both comparisons of one render with one golden, diff images included.
void expect_same(const std::vector<std::uint8_t>& actual, int width, int height, const fs::path& golden,
                 const CompareTolerance& tolerance, const std::string& what) {
    SCOPED_TRACE(what);
    const fs::path dir = golden.parent_path();
    const fs::path ours_diff = dir / "ours.diff.png", oiio_diff = dir / "oiio.diff.png";
    fs::remove(ours_diff);
    fs::remove(oiio_diff);
    const CompareResult ours = eclat::compare_rgba8(actual, width, height, golden, tolerance, ours_diff);
    const CompareResult oiio = eclat::compare_rgba8(actual, width, height, golden, tolerance, oiio_diff, CompareBackend::oiio);
    // Without a diff to write, a failing comparison keeps the golden decoded row by row (with
    // one, it decodes the golden whole for the heat map): both must give OpenImageIO's numbers.
    const CompareResult rows = eclat::compare_rgba8(actual, width, height, golden, tolerance);
    EXPECT_EQ(rows.backend, CompareBackend::in_process);
    EXPECT_EQ(rows.size_mismatch, oiio.size_mismatch);
    EXPECT_EQ(rows.passed, oiio.passed);
    EXPECT_EQ(rows.failing_pixels, oiio.failing_pixels);
    EXPECT_EQ(rows.max_error, oiio.max_error);
    EXPECT_EQ(rows.mean_error, oiio.mean_error);
    EXPECT_EQ(rows.summary(), oiio.summary());
    EXPECT_EQ(ours.backend, CompareBackend::in_process);
    EXPECT_EQ(oiio.backend, CompareBackend::oiio);
    EXPECT_EQ(ours.size_mismatch, oiio.size_mismatch);
    EXPECT_EQ(ours.passed, oiio.passed);
    EXPECT_EQ(ours.failing_pixels, oiio.failing_pixels);
    EXPECT_EQ(ours.total_pixels, oiio.total_pixels);
    EXPECT_EQ(ours.max_error, oiio.max_error);    // exact: the same floats, summed in the same order
    EXPECT_EQ(ours.mean_error, oiio.mean_error);  // exact
    EXPECT_EQ(ours.summary(), oiio.summary());
    ASSERT_EQ(fs::exists(ours_diff), fs::exists(oiio_diff));
    if (fs::exists(oiio_diff)) {
        EXPECT_EQ(eclat::load_image(ours_diff).pixels, eclat::load_image(oiio_diff).pixels);
    }
}
}  // namespace

TEST(PixelCompare, SameVerdictsNumbersAndDiffsAsOpenImageIO) {
    const fs::path dir = fresh_dir();
    const std::vector<std::uint8_t> golden = golden_pixels();
    const fs::path file = dir / "golden.png";
    eclat::save_image_rgba8(file, kWidth, kHeight, golden);

    const CompareTolerance standard{};  // 2/255, nothing may fail
    expect_same(golden, kWidth, kHeight, file, standard, "identical");
    // Differences of exactly the threshold and one step either side: 2/255 as floats is where
    // float rounding decides, so both must round alike.
    for (int delta : {1, 2, 3, -1, -2, -3}) {
        for (double threshold : {0.0, 1.0 / 255.0, 2.0 / 255.0, 2.5 / 255.0, 3.0 / 255.0}) {
            const CompareTolerance t{threshold, 0.0, CompareMetric::threshold};
            expect_same(changed(golden, delta, 7, delta > 0 ? 0 : 2), kWidth, kHeight, file, t,
                        "delta " + std::to_string(delta) + " threshold " + std::to_string(threshold * 255) + "/255");
        }
    }
    // Every pixel differs a little, in every channel (every batch sums non-zero errors).
    std::vector<std::uint8_t> noisy = golden;
    Lcg lcg{99};
    for (std::size_t i = 0; i < noisy.size(); ++i)
        if (i % 4 != 3) noisy[i] = static_cast<std::uint8_t>(std::min(255, std::max(0, noisy[i] + int(lcg.next() >> 30) - 1)));
    expect_same(noisy, kWidth, kHeight, file, standard, "noise of ±1 everywhere");
    expect_same(noisy, kWidth, kHeight, file, {0.5 / 255.0, 0.0, CompareMetric::threshold}, "noise, half-step threshold");
    // A white block (large errors; the heat map's hot end) and a changed alpha channel (the
    // render's alpha is compared as it is; only the golden must be opaque).
    std::vector<std::uint8_t> block = golden;
    for (int y = 50; y < 90; ++y)
        for (int x = 100; x < 180; ++x)
            for (int c = 0; c < 3; ++c) block[(static_cast<std::size_t>(y) * kWidth + x) * 4 + c] = 255;
    expect_same(block, kWidth, kHeight, file, standard, "white block");
    expect_same(changed(golden, -40, 13, 3), kWidth, kHeight, file, standard, "alpha lowered");
    // The failing fraction at its limit: 3200 pixels fail (40×80 block) of 60000.
    for (double fraction : {3199.0 / 60000.0, 3200.0 / 60000.0, 3201.0 / 60000.0, 0.5})
        expect_same(block, kWidth, kHeight, file, {2.0 / 255.0, fraction, CompareMetric::threshold},
                    "fraction " + std::to_string(fraction * 60000.0) + "/60000");
    // The render another size: a size mismatch either way.
    expect_same(std::vector<std::uint8_t>(static_cast<std::size_t>(kWidth) * (kHeight - 1) * 4, 255), kWidth, kHeight - 1, file,
                standard, "size mismatch");
}

// OpenImageIO 2.4's loop as it is written: a double sum per 4096-pixel batch, added to the total
// when the batch ends. The reference the accumulator is held to, however its input is split.
eclat::PixelCompareStats reference_stats(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
                                         double threshold) {
    const std::size_t pixels = a.size() / 4;
    const float fail_above = static_cast<float>(threshold);
    eclat::PixelCompareStats stats;
    double total = 0;
    for (std::size_t begin = 0; begin < pixels; begin += 4096) {
        double batch = 0;
        for (std::size_t p = begin; p < std::min(pixels, begin + 4096); ++p) {
            bool failed = false;
            for (std::size_t c = p * 4; c < p * 4 + 4; ++c) {
                const double f = std::fabs(static_cast<float>(a[c]) * (1.0f / 255.0f) -
                                           static_cast<float>(b[c]) * (1.0f / 255.0f));
                batch += f;
                stats.max_error = std::max(stats.max_error, f);
                if (!failed && f > fail_above) {
                    ++stats.failing;
                    failed = true;
                }
            }
        }
        total += batch;
    }
    stats.mean_error = total / static_cast<double>(pixels * 4);
    return stats;
}

// A golden compared row by row feeds the accumulator one row at a time, and rows (1280 pixels
// at 720p) end anywhere inside a 4096-pixel batch: every split must give the sums of the whole
// loop to the last bit, or a mean error would change with the image's width. The sums only
// round (so that batching shows) once the total passes 2^22 while errors of 1/255 (float bits
// down to 2^-31) join it: 4 million pixels, most channels off by 254-255, some by 1-3.
TEST(PixelCompare, AccumulatorGivesTheWholeLoopsNumbersHoweverSplit) {
    constexpr std::size_t kPixels = 4096 * 1000 + 1000;  // 1000 batches and a part
    std::vector<std::uint8_t> a(kPixels * 4), b(kPixels * 4, 0);
    Lcg lcg{5};
    static constexpr std::uint8_t kValues[] = {255, 254, 255, 1, 2, 255, 3, 0};
    for (std::uint8_t& v : a) v = kValues[lcg.next() >> 29];
    for (std::size_t p = 8192; p < 12288; ++p) std::copy_n(&b[p * 4], 4, &a[p * 4]);  // one batch equal
    for (double threshold : {0.0, 2.0 / 255.0, 254.5 / 255.0}) {
        const eclat::PixelCompareStats expected = reference_stats(a, b, threshold);
        double one_sum = 0;  // the data must tell batches from one running sum, or this test proves nothing
        for (std::uint8_t v : a) one_sum += static_cast<float>(v) * (1.0f / 255.0f);
        ASSERT_NE(one_sum / static_cast<double>(a.size()), expected.mean_error);
        for (std::size_t split :
             {std::size_t{1}, std::size_t{1280}, std::size_t{4095}, std::size_t{4096}, std::size_t{4097}, kPixels}) {
            SCOPED_TRACE("threshold " + std::to_string(threshold * 255) + "/255, pieces of " + std::to_string(split));
            eclat::PixelCompareAccumulator accumulator(threshold);
            for (std::size_t p = 0; p < kPixels; p += split) accumulator.add(&a[p * 4], &b[p * 4], std::min(split, kPixels - p));
            const eclat::PixelCompareStats got = accumulator.stats();
            EXPECT_EQ(got.max_error, expected.max_error);
            EXPECT_EQ(got.mean_error, expected.mean_error);  // exact
            EXPECT_EQ(got.failing, expected.failing);
        }
    }
}

TEST(PixelCompare, FilesComparedInProcessAsOpenImageIODoes) {
    const fs::path dir = fresh_dir();
    std::vector<std::uint8_t> golden = golden_pixels();
    for (std::size_t i = 1; i < golden.size(); i += 4) golden[i] %= 200;  // so +5 never clips
    eclat::save_image_rgba8(dir / "golden.png", kWidth, kHeight, golden);
    eclat::save_image_rgba8(dir / "actual.png", kWidth, kHeight, changed(golden, 5, 3, 1));
    const CompareTolerance standard{};
    const CompareResult ours = eclat::compare_images(dir / "actual.png", dir / "golden.png", standard, dir / "ours.png");
    const CompareResult oiio = eclat::compare_images(dir / "actual.png", dir / "golden.png", standard, dir / "oiio.png",
                                                     CompareBackend::oiio);
    EXPECT_EQ(ours.backend, CompareBackend::in_process);
    EXPECT_FALSE(ours.passed);
    EXPECT_EQ(ours.failing_pixels, 20000);  // every third pixel, +5/255 in green
    EXPECT_EQ(ours.failing_pixels, oiio.failing_pixels);
    EXPECT_EQ(ours.max_error, oiio.max_error);
    EXPECT_EQ(ours.mean_error, oiio.mean_error);
    EXPECT_EQ(eclat::load_image(dir / "ours.png").pixels, eclat::load_image(dir / "oiio.png").pixels);
}

// Where OpenImageIO's reader gives other values than libspng's RGBA (it premultiplies alpha,
// reads grey/RGB with fewer channels, 16 bits as 16 bits) or the metric is Yee's, the module
// compares, as before.
TEST(PixelCompare, GoldensOnlyOpenImageIOReadsAlikeGoToIt) {
    const fs::path dir = fresh_dir();
    std::vector<std::uint8_t> golden = golden_pixels();
    const CompareTolerance standard{};

    eclat::save_image_rgba8(dir / "opaque.png", kWidth, kHeight, golden);
    EXPECT_EQ(eclat::compare_rgba8(golden, kWidth, kHeight, dir / "opaque.png", {2.0 / 255, 0.0, CompareMetric::yee}).backend,
              CompareBackend::oiio);

    std::vector<std::uint8_t> translucent = golden;
    translucent[3] = 128;  // one pixel half transparent
    eclat::save_image_rgba8(dir / "translucent.png", kWidth, kHeight, translucent);
    const CompareResult premultiplied = eclat::compare_rgba8(translucent, kWidth, kHeight, dir / "translucent.png", standard);
    EXPECT_EQ(premultiplied.backend, CompareBackend::oiio);
    EXPECT_EQ(premultiplied.failing_pixels, translucent[0] > 2 || translucent[1] > 2 || translucent[2] > 2 ? 1 : 0);

    std::vector<std::uint8_t> rgb;
    for (std::size_t i = 0; i < golden.size(); ++i)
        if (i % 4 != 3) rgb.push_back(golden[i]);
    write_oiio_image(dir / "rgb.png", kWidth, kHeight, 3, OIIO::TypeDesc::UINT8, rgb.data());
    const CompareResult three = eclat::compare_rgba8(golden, kWidth, kHeight, dir / "rgb.png", standard);
    EXPECT_EQ(three.backend, CompareBackend::oiio);
    EXPECT_TRUE(three.size_mismatch);  // 3 channels against 4, as before

    std::vector<std::uint16_t> wide(golden.begin(), golden.end());
    for (auto& v : wide) v = static_cast<std::uint16_t>(v * 257);
    write_oiio_image(dir / "sixteen.png", kWidth, kHeight, 4, OIIO::TypeDesc::UINT16, wide.data());
    const CompareResult sixteen = eclat::compare_rgba8(golden, kWidth, kHeight, dir / "sixteen.png", standard);
    EXPECT_EQ(sixteen.backend, CompareBackend::oiio);
    EXPECT_TRUE(sixteen.passed) << sixteen.summary();
}

// A process comparing only opaque RGBA8 PNGs with the threshold metric never loads the module
// (ctest runs each test in a process of its own; run alone otherwise).
TEST(PixelCompare, PngComparisonsDoNotLoadTheOpenImageIOModule) {
    if (oiio_module_mapped()) GTEST_SKIP() << "an earlier test in this process loaded the module; run this test alone";
    const fs::path dir = fresh_dir();
    const std::vector<std::uint8_t> golden = golden_pixels();
    eclat::save_image_rgba8(dir / "golden.png", kWidth, kHeight, golden);
    EXPECT_TRUE(eclat::compare_rgba8(golden, kWidth, kHeight, dir / "golden.png", {}).passed);
    EXPECT_FALSE(eclat::compare_rgba8(changed(golden, 9, 5, 0), kWidth, kHeight, dir / "golden.png", {}, dir / "d.png").passed);
    EXPECT_TRUE(fs::exists(dir / "d.png"));
    EXPECT_FALSE(oiio_module_mapped());
    // The check can fail: the Yee metric does load it.
    (void)eclat::compare_rgba8(golden, kWidth, kHeight, dir / "golden.png", {2.0 / 255, 0.0, CompareMetric::yee});
    EXPECT_TRUE(oiio_module_mapped());
}
