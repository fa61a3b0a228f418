// load_image (RGBA expansion, bit depths, refusals), save_image_* round trips, and
// compare_images (threshold, failing fraction, diff image, size mismatch).
#include "assets/image.hpp"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "assets/image_compare.hpp"
#include "core/error.hpp"

namespace fs = std::filesystem;
namespace OIIO = OIIO_NAMESPACE;

using eclat::ImageData;
using eclat::PixelType;

namespace {

fs::path fresh_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    fs::path dir = fs::path(::testing::TempDir()) / (std::string("eclat_") + info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// Writes an image with exactly the given channel count and type, straight from OIIO.
void write_raw(const fs::path& path, int width, int height, int channels, OIIO::TypeDesc type, const void* data) {
    auto out = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(out) << OIIO::geterror();
    OIIO::ImageSpec spec(width, height, channels, type);
    spec.attribute("oiio:UnassociatedAlpha", 1);  // store colour as given, not divided by alpha
    ASSERT_TRUE(out->open(path.string(), spec)) << out->geterror();
    ASSERT_TRUE(out->write_image(type, data)) << out->geterror();
    ASSERT_TRUE(out->close()) << out->geterror();
}

std::vector<std::uint16_t> as_u16(const ImageData& image) {
    std::vector<std::uint16_t> values(image.pixels.size() / 2);
    std::memcpy(values.data(), image.pixels.data(), image.pixels.size());
    return values;
}

std::vector<float> as_f32(const ImageData& image) {
    std::vector<float> values(image.pixels.size() / 4);
    std::memcpy(values.data(), image.pixels.data(), image.pixels.size());
    return values;
}

// A w×h RGBA8 image with varied channels, alpha included.
std::vector<std::uint8_t> pattern(int width, int height) {
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width) * height * 4);
    for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<std::uint8_t>((i * 37 + i / 4 * 11) % 256);
    return rgba;
}

std::string error_text(const std::function<void()>& f) {
    try {
        f();
    } catch (const eclat::Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "no eclat::Error was thrown";
    return {};
}

// ---- load_image ----------------------------------------------------------------------------

TEST(ImageLoad, GreyExpandsToRgbWithOpaqueAlpha) {
    fs::path file = fresh_dir() / "grey.png";
    const std::uint8_t grey[] = {10, 200, 0, 255};
    write_raw(file, 2, 2, 1, OIIO::TypeDesc::UINT8, grey);
    ImageData image = eclat::load_image(file);
    EXPECT_EQ(image.width, 2);
    EXPECT_EQ(image.height, 2);
    EXPECT_EQ(image.source_channels, 1);
    EXPECT_EQ(image.type, PixelType::u8);
    EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{10, 10, 10, 255, 200, 200, 200, 255, 0, 0, 0, 255, 255, 255, 255, 255}));
}

TEST(ImageLoad, GreyAlphaExpandsToRgbAndKeepsAlpha) {
    fs::path file = fresh_dir() / "grey-alpha.png";
    const std::uint8_t ga[] = {10, 50, 200, 128, 90, 255};
    write_raw(file, 3, 1, 2, OIIO::TypeDesc::UINT8, ga);
    ImageData image = eclat::load_image(file);
    EXPECT_EQ(image.source_channels, 2);
    EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{10, 10, 10, 50, 200, 200, 200, 128, 90, 90, 90, 255}));
}

TEST(ImageLoad, RgbGetsOpaqueAlpha) {
    fs::path file = fresh_dir() / "rgb.png";
    const std::uint8_t rgb[] = {1, 2, 3, 250, 251, 252};
    write_raw(file, 1, 2, 3, OIIO::TypeDesc::UINT8, rgb);
    ImageData image = eclat::load_image(file);
    EXPECT_EQ(image.source_channels, 3);
    EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{1, 2, 3, 255, 250, 251, 252, 255}));
}

TEST(ImageLoad, TopRowComesFirst) {
    fs::path file = fresh_dir() / "rows.png";
    const std::uint8_t rgb[] = {255, 0, 0, 0, 0, 255};  // 1x2: red on top, blue below
    write_raw(file, 1, 2, 3, OIIO::TypeDesc::UINT8, rgb);
    ImageData image = eclat::load_image(file);
    EXPECT_EQ(image.pixels[0], 255);
    EXPECT_EQ(image.pixels[2], 0);
    EXPECT_EQ(image.pixels[6], 255);
}

TEST(ImageLoad, SixteenBitStaysSixteenBit) {
    fs::path file = fresh_dir() / "rgb16.png";
    const std::uint16_t rgb[] = {0, 1000, 65535, 12345, 257, 1};
    write_raw(file, 2, 1, 3, OIIO::TypeDesc::UINT16, rgb);
    ImageData image = eclat::load_image(file);
    EXPECT_EQ(image.type, PixelType::u16);
    EXPECT_EQ(image.component_bytes(), 2u);
    EXPECT_EQ(image.source_channels, 3);
    ASSERT_EQ(image.pixels.size(), 2u * 4 * 2);
    EXPECT_EQ(as_u16(image), (std::vector<std::uint16_t>{0, 1000, 65535, 65535, 12345, 257, 1, 65535}));
}

TEST(ImageLoad, SixteenBitGreyExpandsWithFullScaleAlpha) {
    fs::path file = fresh_dir() / "height16.png";
    const std::uint16_t grey[] = {300, 60000};
    write_raw(file, 2, 1, 1, OIIO::TypeDesc::UINT16, grey);
    ImageData image = eclat::load_image(file);
    EXPECT_EQ(image.type, PixelType::u16);
    EXPECT_EQ(as_u16(image), (std::vector<std::uint16_t>{300, 300, 300, 65535, 60000, 60000, 60000, 65535}));
}

TEST(ImageLoad, FloatFilesBecomeF32WithAlphaOne) {
    fs::path file = fresh_dir() / "hdr.exr";
    const float rgb[] = {0.25f, 2.5f, -1.0f, 0.0f, 100.0f, 0.125f};
    write_raw(file, 2, 1, 3, OIIO::TypeDesc::FLOAT, rgb);
    ImageData image = eclat::load_image(file);
    EXPECT_EQ(image.type, PixelType::f32);
    EXPECT_EQ(as_f32(image), (std::vector<float>{0.25f, 2.5f, -1.0f, 1.0f, 0.0f, 100.0f, 0.125f, 1.0f}));
}

TEST(ImageLoad, NonImageFileIsRefusedByName) {
    fs::path file = fresh_dir() / "not-an-image.png";
    std::ofstream(file) << "this is text, not a PNG\n";
    std::string message = error_text([&] { eclat::load_image(file); });
    EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find("cannot read image"), std::string::npos) << message;
}

TEST(ImageLoad, MissingFileIsRefusedByName) {
    fs::path file = fresh_dir() / "nope.png";
    EXPECT_EQ(error_text([&] { eclat::load_image(file); }), file.string() + ": image file not found");
}

// ---- save ----------------------------------------------------------------------------------

TEST(ImageSave, Rgba8RoundTripIsExactIncludingPartialAlpha) {
    fs::path file = fresh_dir() / "round.png";
    const std::vector<std::uint8_t> rgba = pattern(7, 5);  // odd sizes: no row padding assumptions
    eclat::save_image_rgba8(file, 7, 5, rgba);
    ImageData image = eclat::load_image(file);
    EXPECT_EQ(image.width, 7);
    EXPECT_EQ(image.height, 5);
    EXPECT_EQ(image.source_channels, 4);
    EXPECT_EQ(image.type, PixelType::u8);
    EXPECT_EQ(image.pixels, rgba);
}

TEST(ImageSave, TransparentPixelsKeepTheirColour) {
    // Straight alpha: colour under alpha 0 or 128 is stored as given, not divided or multiplied.
    fs::path file = fresh_dir() / "alpha.png";
    const std::vector<std::uint8_t> rgba = {200, 100, 50, 128, 255, 255, 255, 0};
    eclat::save_image_rgba8(file, 2, 1, rgba);
    EXPECT_EQ(eclat::load_image(file).pixels, rgba);
}

TEST(ImageSave, F32RoundTripIsExact) {
    fs::path file = fresh_dir() / "round.exr";
    const std::vector<float> rgba = {0.5f, -2.0f, 1e4f, 0.25f, 0.0f, 1.0f, 3.75f, 1.0f};
    eclat::save_image_rgba_f32(file, 1, 2, rgba);
    ImageData image = eclat::load_image(file);
    EXPECT_EQ(image.type, PixelType::f32);
    EXPECT_EQ(as_f32(image), rgba);
}

TEST(ImageSave, LeavesNoTemporaryAndRefusesMissingDirectory) {
    fs::path dir = fresh_dir();
    eclat::save_image_rgba8(dir / "a.png", 2, 2, pattern(2, 2));
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
    EXPECT_EQ(names, std::vector<std::string>{"a.png"});
    std::string message = error_text([&] { eclat::save_image_rgba8(dir / "sub" / "b.png", 2, 2, pattern(2, 2)); });
    EXPECT_NE(message.find((dir / "sub").string()), std::string::npos) << message;
}

TEST(ImageSave, UnknownFormatIsRefusedAndWritesNothing) {
    fs::path dir = fresh_dir();
    std::string message = error_text([&] { eclat::save_image_rgba8(dir / "x.notaformat", 2, 2, pattern(2, 2)); });
    EXPECT_NE(message.find("x.notaformat"), std::string::npos) << message;
    EXPECT_TRUE(fs::is_empty(dir));
}

// ---- compare_images ------------------------------------------------------------------------

struct CompareFiles {
    fs::path dir = fresh_dir();
    fs::path expected = dir / "expected.png";
    fs::path actual = dir / "actual.png";
    fs::path diff = dir / "diff.png";
    std::vector<std::uint8_t> base = pattern(4, 4);

    CompareFiles() {
        for (std::size_t i = 3; i < base.size(); i += 4) base[i] = 255;
        // Keep colours away from 0 and 255 so a change never clips.
        for (std::size_t i = 0; i < base.size(); ++i)
            if (i % 4 != 3) base[i] = static_cast<std::uint8_t>(64 + base[i] / 2);
        eclat::save_image_rgba8(expected, 4, 4, base);
    }
    // Saves `actual` as `base` with `count` pixels changed by `delta` (of 255) in red.
    void change(int count, int delta) {
        std::vector<std::uint8_t> rgba = base;
        for (int p = 0; p < count; ++p) rgba[static_cast<std::size_t>(p) * 4] = static_cast<std::uint8_t>(rgba[p * 4] + delta);
        eclat::save_image_rgba8(actual, 4, 4, rgba);
    }
};

TEST(ImageCompare, IdenticalImagesPassAndWriteNoDiff) {
    CompareFiles f;
    f.change(0, 0);
    eclat::CompareResult r = eclat::compare_images(f.actual, f.expected, {}, f.diff);
    EXPECT_TRUE(r.passed);
    EXPECT_FALSE(r.size_mismatch);
    EXPECT_EQ(r.failing_pixels, 0);
    EXPECT_EQ(r.total_pixels, 16);
    EXPECT_EQ(r.max_error, 0.0);
    EXPECT_FALSE(fs::exists(f.diff));
}

TEST(ImageCompare, DifferencesWithinThresholdPass) {
    CompareFiles f;
    f.change(16, 1);
    eclat::CompareResult r = eclat::compare_images(f.actual, f.expected, {2.0 / 255.0, 0.0}, f.diff);
    EXPECT_TRUE(r.passed) << r.summary();
    EXPECT_EQ(r.failing_pixels, 0);
    EXPECT_NEAR(r.max_error, 1.0 / 255.0, 1e-6);
    EXPECT_FALSE(fs::exists(f.diff));
}

TEST(ImageCompare, CountsPixelsBeyondThresholdAndWritesADiff) {
    CompareFiles f;
    f.change(3, 10);
    eclat::CompareResult r = eclat::compare_images(f.actual, f.expected, {2.0 / 255.0, 0.0}, f.diff);
    EXPECT_FALSE(r.passed);
    EXPECT_EQ(r.failing_pixels, 3);
    EXPECT_EQ(r.total_pixels, 16);
    EXPECT_NEAR(r.max_error, 10.0 / 255.0, 1e-6);
    EXPECT_NE(r.summary().find("3 of 16 pixels"), std::string::npos) << r.summary();
    ASSERT_TRUE(fs::exists(f.diff));
    // A heat map, opaque: the changed pixel (10/255 over a 2/255 threshold) is hot red with
    // no blue; an unchanged one is the expected pixel's luminance dimmed to a quarter, grey.
    ImageData diff = eclat::load_image(f.diff);
    ASSERT_EQ(diff.width, 4);
    EXPECT_GT(diff.pixels[0], 200);
    EXPECT_LT(diff.pixels[1], diff.pixels[0] / 2);
    EXPECT_EQ(diff.pixels[2], 0);
    EXPECT_EQ(diff.pixels[3], 255);
    const std::uint8_t* e = &f.base[15 * 4];
    const double grey = 0.25 * (0.2126 * e[0] + 0.7152 * e[1] + 0.0722 * e[2]);
    EXPECT_NEAR(diff.pixels[15 * 4], grey, 1.5);
    EXPECT_EQ(diff.pixels[15 * 4], diff.pixels[15 * 4 + 1]);
    EXPECT_EQ(diff.pixels[15 * 4 + 3], 255);
}

TEST(ImageCompare, InMemoryRenderComparesLikeItsFile) {
    CompareFiles f;
    std::vector<std::uint8_t> rgba = f.base;
    for (int p = 0; p < 5; ++p) rgba[static_cast<std::size_t>(p) * 4 + 1] = static_cast<std::uint8_t>(rgba[p * 4 + 1] + 7);
    eclat::save_image_rgba8(f.actual, 4, 4, rgba);
    eclat::CompareResult file = eclat::compare_images(f.actual, f.expected, {2.0 / 255.0, 0.0});
    eclat::CompareResult memory = eclat::compare_rgba8(rgba, 4, 4, f.expected, {2.0 / 255.0, 0.0}, f.diff);
    EXPECT_EQ(memory.failing_pixels, 5);
    EXPECT_EQ(memory.failing_pixels, file.failing_pixels);
    EXPECT_DOUBLE_EQ(memory.max_error, file.max_error);
    EXPECT_FALSE(memory.passed);
    EXPECT_TRUE(fs::exists(f.diff));
    EXPECT_THROW(eclat::compare_rgba8(rgba, 4, 3, f.expected, {}), eclat::Error);
}

// Yee's metric: an invisible change passes where the strict threshold fails, a large one fails.
TEST(ImageCompare, YeeMetricIgnoresInvisibleChangesAndCatchesVisibleOnes) {
    const int w = 64, h = 64;
    fs::path dir = fresh_dir();
    std::vector<std::uint8_t> base(static_cast<std::size_t>(w) * h * 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = &base[(static_cast<std::size_t>(y) * w + x) * 4];
            p[0] = static_cast<std::uint8_t>(60 + 2 * x);
            p[1] = static_cast<std::uint8_t>(60 + 2 * y);
            p[2] = 128;
            p[3] = 255;
        }
    eclat::save_image_rgba8(dir / "golden.png", w, h, base);
    eclat::CompareTolerance strict{1.0 / 255.0, 0.0, eclat::CompareMetric::threshold};
    eclat::CompareTolerance yee{1.0 / 255.0, 0.0, eclat::CompareMetric::yee};

    std::vector<std::uint8_t> faint = base;  // +3/255 on every other pixel's green
    for (std::size_t p = 0; p < faint.size() / 4; p += 2) faint[p * 4 + 1] = static_cast<std::uint8_t>(faint[p * 4 + 1] + 3);
    EXPECT_FALSE(eclat::compare_rgba8(faint, w, h, dir / "golden.png", strict).passed);
    eclat::CompareResult r = eclat::compare_rgba8(faint, w, h, dir / "golden.png", yee);
    EXPECT_TRUE(r.passed) << r.summary();
    EXPECT_EQ(r.metric, eclat::CompareMetric::yee);

    std::vector<std::uint8_t> blotch = base;  // a 16×16 square turned white
    for (int y = 20; y < 36; ++y)
        for (int x = 20; x < 36; ++x)
            for (int c = 0; c < 3; ++c) blotch[(static_cast<std::size_t>(y) * w + x) * 4 + c] = 255;
    r = eclat::compare_rgba8(blotch, w, h, dir / "golden.png", yee);
    EXPECT_FALSE(r.passed);
    EXPECT_GE(r.failing_pixels, 100) << r.summary();
    EXPECT_NE(r.summary().find("yee"), std::string::npos) << r.summary();
}

TEST(ImageCompare, ChangeInSeveralChannelsOfOnePixelCountsOnce) {
    CompareFiles f;
    std::vector<std::uint8_t> rgba = f.base;
    rgba[20] += 9;
    rgba[21] += 9;
    rgba[22] -= 9;
    eclat::save_image_rgba8(f.actual, 4, 4, rgba);
    EXPECT_EQ(eclat::compare_images(f.actual, f.expected, {}).failing_pixels, 1);
}

TEST(ImageCompare, MaxFailingFractionIsAnInclusiveLimit) {
    CompareFiles f;
    f.change(3, 10);  // 3 of 16 pixels = 0.1875
    EXPECT_TRUE(eclat::compare_images(f.actual, f.expected, {2.0 / 255.0, 0.25}, f.diff).passed);
    EXPECT_TRUE(eclat::compare_images(f.actual, f.expected, {2.0 / 255.0, 3.0 / 16.0}, f.diff).passed);
    EXPECT_FALSE(fs::exists(f.diff));  // passing comparisons write no diff
    EXPECT_FALSE(eclat::compare_images(f.actual, f.expected, {2.0 / 255.0, 2.0 / 16.0}, f.diff).passed);
    EXPECT_TRUE(fs::exists(f.diff));
}

TEST(ImageCompare, HigherThresholdAcceptsLargerDifferences) {
    CompareFiles f;
    f.change(16, 10);
    EXPECT_FALSE(eclat::compare_images(f.actual, f.expected, {9.0 / 255.0, 0.0}).passed);
    EXPECT_TRUE(eclat::compare_images(f.actual, f.expected, {11.0 / 255.0, 0.0}).passed);
}

TEST(ImageCompare, SizeMismatchIsReportedAndWritesNoDiff) {
    CompareFiles f;
    eclat::save_image_rgba8(f.actual, 4, 3, pattern(4, 3));
    eclat::CompareResult r = eclat::compare_images(f.actual, f.expected, {}, f.diff);
    EXPECT_TRUE(r.size_mismatch);
    EXPECT_FALSE(r.passed);
    EXPECT_EQ(r.summary(), "image sizes differ");
    EXPECT_FALSE(fs::exists(f.diff));
}

TEST(ImageCompare, MissingFileIsAnErrorNamingIt) {
    CompareFiles f;
    EXPECT_EQ(error_text([&] { eclat::compare_images(f.actual, f.expected, {}); }), f.actual.string() + ": image file not found");
}

}  // namespace
