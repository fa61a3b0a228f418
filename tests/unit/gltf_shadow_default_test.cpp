// Issue 10 item 4's defaults, on real exports: a glTF file's own lights cast shadows (Blender's
// default; glTF has no shadow flag), the key light Éclat adds to a file without lights does not.
#include <gtest/gtest.h>

#include <filesystem>

#include "scene/components.hpp"
#include "scene/gltf_scene.hpp"

namespace eclat {
namespace {

const std::filesystem::path kRoot = ECLAT_SOURCE_DIR;

TEST(GltfShadowDefaults, AFilesLightsCastShadows) {
    for (const char* file : {"point.glb", "sun.glb", "spot.glb"}) {
        Scene scene = scene_from_gltf(kRoot / "assets/blender" / file);
        int lights = 0;
        scene.world.view<Light>().each([&](Entity, const Light& light) {
            ++lights;
            EXPECT_TRUE(light.cast_shadows) << file;
        });
        EXPECT_EQ(lights, 1) << file;
        EXPECT_TRUE(scene.shadows) << file;
    }
}

TEST(GltfShadowDefaults, TheKeyLightOfAFileWithoutLightsCastsNone) {
    Scene scene = scene_from_gltf(kRoot / "tests/data/gltf-corpus/ok-all-texture-slots.gltf");
    int lights = 0;
    scene.world.view<Light, Name>().each([&](Entity, const Light& light, const Name& name) {
        ++lights;
        EXPECT_EQ(name.value, "default key light");
        EXPECT_FALSE(light.cast_shadows);
    });
    EXPECT_EQ(lights, 1);
}

}  // namespace
}  // namespace eclat
