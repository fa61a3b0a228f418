// compare_images / compare_rgba8 read the golden without OpenImageIO's process-wide ImageCache:
// ImageBuf(path) registers each file there and keeps it (with up to 100 open readers), so a
// snapshot worker comparing N goldens grew with N (issue 16, bench/README.md "Memory over long
// runs"). The cache's file count must not change across comparisons.
#include <gtest/gtest.h>

#include <OpenImageIO/imagecache.h>

#include <filesystem>

#include "assets/image.hpp"
#include "assets/image_compare.hpp"

namespace fs = std::filesystem;
namespace OIIO = OIIO_NAMESPACE;

namespace {
int cached_files() {
    int files = -1;
    OIIO::ImageCache::create(true)->getattribute("total_files", OIIO::TypeDesc::INT, &files);
    return files;
}
}  // namespace

TEST(ImageCompare, ReadsGoldensOutsideOiioSharedCache) {
    const fs::path dir = fs::path(::testing::TempDir()) / "eclat_image_compare_cache";
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::vector<std::uint8_t> rgba(8 * 8 * 4, 200);  // opaque: OIIO premultiplies a PNG's alpha on read
    for (std::size_t i = 3; i < rgba.size(); i += 4) rgba[i] = 255;
    const int before = cached_files();
    ASSERT_GE(before, 0);
    for (int i = 0; i < 5; ++i) {
        const fs::path golden = dir / ("golden-" + std::to_string(i) + ".png");
        eclat::save_image_rgba8(golden, 8, 8, rgba);
        EXPECT_TRUE(eclat::compare_rgba8(rgba, 8, 8, golden, {}, {}).passed);
        EXPECT_TRUE(eclat::compare_images(golden, golden, {}, {}).passed);
    }
    EXPECT_EQ(cached_files(), before);
}
