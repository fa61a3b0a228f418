// Scene::dependencies after a load: the files live reload watches. A scene in a temporary
// directory places a .gltf with an external buffer and image and uses a texture of its own.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "assets/image.hpp"
#include "scene/gltf_scene.hpp"
#include "scene/scene_dependencies.hpp"

namespace fs = std::filesystem;

namespace {
class SceneDependencies : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() / ("eclat-deps-" + std::to_string(::getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir / "model");
        const std::vector<std::uint8_t> white(4 * 4 * 4, 255);
        eclat::save_image_rgba8(dir / "tex.png", 4, 4, white);
        eclat::save_image_rgba8(dir / "model" / "base colour.png", 4, 4, white);
        // One triangle in model.bin: 3 float3 positions (36 bytes), then 3 float2 UVs (24 bytes).
        const float data[15] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1};
        std::ofstream(dir / "model" / "model.bin", std::ios::binary).write(reinterpret_cast<const char*>(data), sizeof data);
        std::ofstream(dir / "model" / "model.gltf") << R"({
  "asset": {"version": "2.0"},
  "buffers": [{"uri": "model.bin", "byteLength": 60}],
  "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 24}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                 "min": [0, 0, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"}],
  "images": [{"uri": "base%20colour.png"}],
  "textures": [{"source": 0}],
  "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "material": 0}]}],
  "nodes": [{"mesh": 0}],
  "scenes": [{"nodes": [0]}],
  "scene": 0
})";
        std::ofstream(dir / "scene.json") << R"({
  "materials": {"m": {"baseColorTexture": "tex.png"}},
  "entities": [
    {"name": "ball", "mesh": {"shape": "uvsphere"}, "material": "m"},
    {"name": "model", "gltf": "model/model.gltf"},
    {"name": "model again", "gltf": "model/../model/model.gltf"}
  ]
})";
    }
    void TearDown() override { fs::remove_all(dir); }
    fs::path dir;
};

bool has(const std::vector<fs::path>& files, const fs::path& f) {
    return std::find(files.begin(), files.end(), f.lexically_normal()) != files.end();
}
}  // namespace

TEST_F(SceneDependencies, ListEveryFileTheLoadReadOnce) {
    eclat::Scene scene = eclat::load_any_scene(dir / "scene.json");
    const auto& deps = scene.dependencies;
    EXPECT_TRUE(has(deps, dir / "scene.json"));
    EXPECT_TRUE(has(deps, scene.pipeline));
    EXPECT_TRUE(has(deps, dir / "tex.png"));
    EXPECT_TRUE(has(deps, dir / "model" / "model.gltf"));
    EXPECT_TRUE(has(deps, dir / "model" / "model.bin"));
    EXPECT_TRUE(has(deps, dir / "model" / "base colour.png")) << "the URI's %20 decoded";
    EXPECT_EQ(deps.size(), 6u) << "each file once, however it was named";
    for (const auto& f : deps) EXPECT_TRUE(f.is_absolute()) << f;
}

TEST_F(SceneDependencies, AGltfFileRenderedDirectlyListsItsExternalFiles) {
    eclat::Scene scene = eclat::load_any_scene(dir / "model" / "model.gltf");
    EXPECT_TRUE(has(scene.dependencies, dir / "model" / "model.gltf"));
    EXPECT_TRUE(has(scene.dependencies, dir / "model" / "model.bin"));
    EXPECT_TRUE(has(scene.dependencies, dir / "model" / "base colour.png"));
}

TEST_F(SceneDependencies, AGlbWithEverythingEmbeddedNamesNoExternalFile) {
    EXPECT_TRUE(eclat::gltf_external_files(fs::path(ECLAT_SOURCE_DIR) / "assets/blender/eclat_lab.glb").empty());
    EXPECT_EQ(eclat::gltf_external_files(dir / "model" / "model.gltf").size(), 2u);
    EXPECT_TRUE(eclat::gltf_external_files(dir / "missing.gltf").empty());
}
