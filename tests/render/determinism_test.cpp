// Snapshot testing only works if the same scene always gives the same bytes.
#include "render_fixture.hpp"

#include <fstream>
#include <iterator>

#include "assets/image.hpp"

namespace eclat::test {
namespace {

std::string file_bytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Determinism, SameSceneTwiceGivesIdenticalPngBytes) {
    Scene scene = load_scene(source_path("scenes/lab/phong.json"));
    OffscreenRequest request;
    request.size = {200, 120};
    RenderedImage a = shared_renderer().render(scene, request);
    RenderedImage b = shared_renderer().render(scene, request);
    ASSERT_EQ(a.rgba8, b.rgba8);
    auto dir = std::filesystem::temp_directory_path();
    auto pa = dir / "eclat-determinism-a.png", pb = dir / "eclat-determinism-b.png";
    save_image_rgba8(pa, 200, 120, a.rgba8);
    save_image_rgba8(pb, 200, 120, b.rgba8);
    EXPECT_EQ(file_bytes(pa), file_bytes(pb));
    // Not an all-black image: the check above would pass trivially.
    std::size_t lit = 0;
    for (std::size_t i = 0; i < a.rgba8.size(); i += 4) lit += a.rgba8[i] > 20;
    EXPECT_GT(lit, 1000u);
}

}  // namespace
}  // namespace eclat::test
