// Shared shape meshes (issue 15): scene-file entities whose "mesh" names one shape with equal
// parameters share one mesh, so automatic instancing merges their draws into one; the image is
// the one each entity's own mesh gives, byte for byte.
#include "render_fixture.hpp"

#include <fstream>

#include "render/passes/mesh_draw.hpp"

namespace eclat::test {
namespace {

constexpr glm::ivec2 kSize{160, 120};

// A 12 × 12 grid of 0.5 m cubes, three spheres of default parameters (two given, one left to the
// defaults: the same mesh), one larger cube and a plane, all in view; `red` and `grey` materials.
std::filesystem::path write_grid_scene() {
    const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "eclat_shape_sharing";
    std::filesystem::create_directories(dir);
    std::string entities;
    for (int i = 0; i < 144; ++i) {
        const float x = 0.7f * static_cast<float>(i % 12 - 6), z = -0.7f * static_cast<float>(i / 12);
        entities += R"({"mesh": {"shape": "cube", "size": 0.5}, "material": ")" + std::string(i % 3 ? "red" : "grey") +
                    R"(", "transform": {"translation": [)" + std::to_string(x) + ", 0, " + std::to_string(z) +
                    R"(], "rotationEuler": [0, )" + std::to_string(7 * i) + ", 0]}},\n";
    }
    entities += R"({"mesh": {"shape": "uvsphere", "segments": 64, "rings": 32, "radius": 1}, "material": "grey",
                    "transform": {"translation": [-3, 1.5, -4], "scale": 0.4}},
                   {"mesh": {"shape": "uvsphere"}, "material": "grey", "transform": {"translation": [0, 1.5, -4], "scale": 0.4}},
                   {"mesh": {"shape": "uvsphere", "radius": 1.0}, "material": "grey", "transform": {"translation": [3, 1.5, -4], "scale": 0.4}},
                   {"mesh": {"shape": "cube", "size": 0.9}, "material": "red", "transform": {"translation": [0, 1.2, -2]}},
                   {"mesh": {"shape": "plane", "size": [12, 12]}, "material": "grey",
                    "transform": {"translation": [0, -0.3, -4], "rotationEuler": [-90, 0, 0]}},
                   {"light": {"type": "directional", "direction": [-0.3, -1, -0.5]}})";
    const std::string text = R"({
      "camera": {"position": [0, 5, 6], "target": [0, 0, -4], "fovY": 60},
      "ambient": {"color": [1, 1, 1], "intensity": 0.3},
      "materials": {"red": {"baseColor": [0.8, 0.2, 0.1, 1]}, "grey": {"baseColor": [0.5, 0.5, 0.5, 1]}},
      "entities": [)" + entities +
                             "]}";
    const std::filesystem::path path = dir / "grid.json";
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

struct Drawn {
    RenderedImage image;
    std::uint64_t draw_calls = 0;
};

Drawn draw(Scene& scene) {
    OffscreenRequest request;
    request.size = kSize;
    request.frame.shadows = false;  // the camera's draws alone
    const std::uint64_t before = mesh_draw_calls();
    Drawn d;
    d.image = shared_renderer().render(scene, request);
    d.draw_calls = mesh_draw_calls() - before;
    return d;
}

TEST(ShapeSharing, RepeatedShapesShareOneMeshAndDrawAlike) {
    const std::filesystem::path path = write_grid_scene();
    SceneLoadOptions own;
    own.share_shapes = false;
    Scene shared = load_scene(path), unshared = load_scene(path, own);
    // Shared: the 0.5 m cube, the sphere (three spellings of one), the 0.9 m cube, the plane.
    EXPECT_EQ(shared.meshes.size(), 4u);
    EXPECT_EQ(unshared.meshes.size(), 149u);
    const Drawn a = draw(shared), b = draw(unshared);
    ASSERT_EQ(a.image.rgba8.size(), b.image.rgba8.size());
    std::size_t differing = 0, lit = 0;
    for (std::size_t i = 0; i < a.image.rgba8.size(); ++i) differing += a.image.rgba8[i] != b.image.rgba8[i] ? 1 : 0;
    for (std::size_t i = 0; i < a.image.rgba8.size(); i += 4) lit += a.image.rgba8[i] > 40 ? 1 : 0;
    EXPECT_GT(lit, static_cast<std::size_t>(kSize.x * kSize.y / 8));  // the grid is in the picture
    EXPECT_EQ(differing, 0u);
    // Pairs: cube+red, cube+grey, sphere+grey (instanced), big cube, plane (single draws).
    EXPECT_EQ(a.draw_calls, 5u);
    EXPECT_GT(b.draw_calls, 140u);  // one per entity in view, nothing to merge
}

}  // namespace
}  // namespace eclat::test
