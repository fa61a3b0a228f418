#pragma once
// Scratch files for unit tests that write images: a fresh folder per test, and an image written
// through OpenImageIO (libpng for .png) in any channel count and type, as other tools write them.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <string>

namespace eclat_test {

// An empty folder named after the running test, under gtest's temporary folder.
inline std::filesystem::path fresh_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                (std::string("eclat_") + info->test_suite_name() + "_" + info->name());
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

// Alpha, if any, stays unassociated: the file holds exactly `data`.
inline void write_oiio_image(const std::filesystem::path& path, int width, int height, int channels,
                             OIIO_NAMESPACE::TypeDesc type, const void* data) {
    auto out = OIIO_NAMESPACE::ImageOutput::create(path.string());
    ASSERT_TRUE(out) << OIIO_NAMESPACE::geterror();
    OIIO_NAMESPACE::ImageSpec spec(width, height, channels, type);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    ASSERT_TRUE(out->open(path.string(), spec)) << out->geterror();
    ASSERT_TRUE(out->write_image(type, data)) << out->geterror();
    ASSERT_TRUE(out->close()) << out->geterror();
}

}  // namespace eclat_test
