// Scene composition: includes (merge rules, duplicate names, cycles), prefabs (scoped names,
// placement under the entity's transform), overrides of prefab and glTF placements (materials
// with every scene key, nodes by path: transform, visible, material), named cameras (--camera),
// and check mode (every error collected, texture headers only).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/path_policy.hpp"
#include "core/transform.hpp"
#include "scene/gltf_scene.hpp"
#include "scene/node_paths.hpp"
#include "scene/scene_cameras.hpp"
#include "scene/scene_loader.hpp"

namespace fs = std::filesystem;
using eclat::Entity;
using eclat::Scene;

namespace {

class Compose : public ::testing::Test {
protected:
    Compose() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::path(::testing::TempDir()) / (std::string("eclat_compose_") + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        // The scenes live in a temporary folder and name the repository's glTF files by a
        // relative path: the repository is an --allow-path root for these tests (confinement,
        // core/path_policy.hpp, refuses absolute paths and paths outside every root).
        eclat::set_allowed_paths({ECLAT_SOURCE_DIR});
    }
    ~Compose() override { eclat::set_allowed_paths({}); }

    // The lab's glTF file as the test scenes name it: relative to their folder.
    std::string lab() const {
        return fs::relative(fs::path(ECLAT_SOURCE_DIR) / "assets/blender/eclat_lab.glb", dir_).generic_string();
    }

    fs::path write(const std::string& name, const std::string& text) {
        fs::path path = dir_ / name;
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }

    std::string error(const std::string& name) {
        try {
            eclat::load_scene(dir_ / name);
        } catch (const eclat::Error& e) {
            return e.what();
        }
        ADD_FAILURE() << name << " loaded";
        return {};
    }

    // The entity whose scoped path (names joined by '/') is `path`.
    static Entity by_path(const Scene& scene, const std::string& path) {
        Entity found;
        int count = 0;
        scene.world.view<eclat::Name>().each([&](Entity e, const eclat::Name&) {
            if (eclat::entity_path(scene.world, e) == path) {
                found = e;
                ++count;
            }
        });
        EXPECT_EQ(count, 1) << path;
        return found;
    }

    static glm::vec3 world_position(const Scene& scene, Entity e) {
        return glm::vec3(scene.world.get<eclat::WorldTransform>(e).matrix[3]);
    }

    static const eclat::Material& material_of(const Scene& scene, Entity e) {
        return scene.materials[scene.world.get<eclat::MeshRenderer>(e).material];
    }

    fs::path dir_;
};

TEST_F(Compose, IncludeMergesMaterialsByNameWithTheIncludingFileWinning) {
    write("lib.json", R"({"materials": {"stone": {"baseColor": [0.1, 0.1, 0.1, 1]}, "moss": {"baseColor": [0, 1, 0, 1]}},
      "cameras": {"wide": {"position": [0, 0, 9]}},
      "entities": [{"name": "lamp", "light": {"type": "point"}}, {"name": "rock", "mesh": {"shape": "cube"}, "material": "stone"}]})");
    write("main.json", R"({"include": ["lib.json"],
      "materials": {"stone": {"baseColor": [1, 0, 0, 1]}},
      "cameras": {"close": {"position": [0, 0, 2]}},
      "entities": [{"name": "ball", "mesh": {"shape": "uvsphere"}, "material": "moss"}]})");
    Scene scene = eclat::load_scene(dir_ / "main.json");
    // The lib's entity uses the including file's "stone"; the lib's own "moss" still serves.
    EXPECT_EQ(material_of(scene, by_path(scene, "rock")).base_color, glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(material_of(scene, by_path(scene, "ball")).base_color, glm::vec4(0, 1, 0, 1));
    // Entities in order: the include's, then the file's own.
    EXPECT_LT(by_path(scene, "lamp").index(), by_path(scene, "ball").index());
    EXPECT_EQ(scene.world.size<eclat::Light>(), 1u);
    ASSERT_EQ(scene.cameras.size(), 2u);
    EXPECT_EQ(scene.cameras[0].name, "wide");
    EXPECT_EQ(scene.cameras[1].name, "close");
    ASSERT_EQ(scene.dependencies.size(), 1u);
    EXPECT_EQ(scene.dependencies[0].filename(), "lib.json");
}

TEST_F(Compose, IncludedEntityNamedLikeOneOfTheFilesIsAnError) {
    write("lib.json", R"({"entities": [{"name": "rock", "mesh": {"shape": "cube"}}]})");
    write("main.json", "{\"include\": [\"lib.json\"],\n \"entities\": [{\"name\": \"rock\", \"mesh\": {\"shape\": \"cube\"}}]}");
    EXPECT_EQ(error("main.json"), (dir_ / "main.json").string() +
                                      ":2:24: /entities/0/name: two entities named 'rock' at one level (the other is " +
                                      (dir_ / "lib.json").string() + ": /entities/0)");
}

TEST_F(Compose, IncludeCycleIsRefusedNamingTheChain) {
    write("a.json", R"({"include": ["b.json"]})");
    write("b.json", "{\n  \"include\": [\"a.json\"]}");
    EXPECT_EQ(error("a.json"), (dir_ / "b.json").string() + ":2:15: /include/0: cycle: a.json → b.json → a.json");
}

TEST_F(Compose, PrefabIsPlacedUnderEachInstancesTransformWithScopedNames) {
    write("rock.json", R"({"materials": {"stone": {"baseColor": [0.5, 0.5, 0.5, 1]}},
      "entities": [{"name": "pebble", "mesh": {"shape": "cube"}, "material": "stone", "transform": {"translation": [1, 0, 0]}}]})");
    write("main.json", R"({"entities": [
      {"name": "rock-a", "scene": "rock.json", "transform": {"translation": [0, 5, 0]}},
      {"name": "rock-b", "scene": "rock.json", "transform": {"translation": [0, 0, 7], "scale": 2}}]})");
    Scene scene = eclat::load_scene(dir_ / "main.json");
    EXPECT_EQ(world_position(scene, by_path(scene, "rock-a/pebble")), glm::vec3(1, 5, 0));
    EXPECT_EQ(world_position(scene, by_path(scene, "rock-b/pebble")), glm::vec3(2, 0, 7));
    EXPECT_EQ(scene.world.size<eclat::MeshRenderer>(), 2u);
    EXPECT_EQ(scene.dependencies.size(), 1u);  // read once, placed twice
}

TEST_F(Compose, PrefabOverridesChangeOneInstanceOnly) {
    write("rock.json", R"({"materials": {"stone": {"baseColor": [0.5, 0.5, 0.5, 1], "phong": {"ks": 0.1}}},
      "entities": [{"name": "pebble", "mesh": {"shape": "cube"}, "material": "stone",
                    "children": [{"name": "a/b", "mesh": {"shape": "cube"}, "material": "stone"}]}]})");
    write("main.json", R"({"materials": {"gold": {"baseColor": [1, 0.8, 0, 1]}},
      "entities": [
      {"name": "rock-a", "scene": "rock.json", "overrides": {
         "materials": {"stone": {"baseColor": [1, 0, 0, 1], "phong": {"shininess": 77}}},
         "nodes": {"pebble": {"transform": {"translation": [0, 3, 0]}}, "pebble/a~1b": {"material": "gold"}}}},
      {"name": "rock-b", "scene": "rock.json", "overrides": {"nodes": {"pebble": {"visible": false}}}}]})");
    Scene scene = eclat::load_scene(dir_ / "main.json");
    const eclat::Material& a = material_of(scene, by_path(scene, "rock-a/pebble"));
    EXPECT_EQ(a.base_color, glm::vec4(1, 0, 0, 1));
    EXPECT_FLOAT_EQ(a.phong.shininess, 77.0f);
    EXPECT_FLOAT_EQ(a.phong.ks, 0.1f);  // keys the override leaves alone keep the prefab's value
    EXPECT_EQ(world_position(scene, by_path(scene, "rock-a/pebble")), glm::vec3(0, 3, 0));
    EXPECT_EQ(material_of(scene, by_path(scene, "rock-a/pebble/a~1b")).base_color, glm::vec4(1, 0.8, 0, 1));
    // rock-b: hidden, pebble and child; its material was never the overridden copy.
    EXPECT_FALSE(scene.world.has<eclat::MeshRenderer>(by_path(scene, "rock-b/pebble")));
    EXPECT_FALSE(scene.world.has<eclat::MeshRenderer>(by_path(scene, "rock-b/pebble/a~1b")));
    EXPECT_EQ(scene.world.size<eclat::MeshRenderer>(), 2u);
}

TEST_F(Compose, UnknownNodePathSuggestsTheNearestWithItsPointer) {
    write("rock.json", R"({"entities": [{"name": "pebble", "mesh": {"shape": "cube"}}]})");
    write("main.json",
          "{\"entities\": [{\"name\": \"r\", \"scene\": \"rock.json\",\n \"overrides\": {\"nodes\": {\"pebbel\": {\"visible\": "
          "false}}}}]}");
    EXPECT_EQ(error("main.json"),
              (dir_ / "main.json").string() +
                  ":2:36: /entities/0/overrides/nodes/pebbel: no node at path 'pebbel' (did you mean 'pebble'?) "
                  "(node names joined by '/', a '/' inside a name written ~1)");
}

TEST_F(Compose, UnknownPrefabMaterialSuggestsTheNearest) {
    write("rock.json",
          R"({"materials": {"stone": {}}, "entities": [{"name": "p", "mesh": {"shape": "cube"}, "material": "stone"}]})");
    write("main.json",
          R"({"entities": [{"scene": "rock.json", "overrides": {"materials": {"stnoe": {"baseColor": [1, 0, 0, 1]}}}}]})");
    EXPECT_NE(error("main.json")
                  .find(": /entities/0/overrides/materials/stnoe: the scene has no material 'stnoe' (did you mean 'stone'?)"),
              std::string::npos);
}

TEST_F(Compose, GltfOverridesTakeSceneMaterialKeysAndNodePaths) {
    write("main.json", R"({"materials": {"gold": {"baseColor": [1, 0.8, 0, 1]}},
      "entities": [{"name": "lab", "gltf": ")" +
                           lab() + R"(", "overrides": {
        "materials": {"Rock": {"baseColor": [0, 0, 1, 1], "phong": {"ks": 0.9}}},
        "nodes": {"Cube/Pebble": {"material": "gold", "transform": {"translation": [0, 4, 0]}}, "Ground": {"visible": false}}}}]})");
    Scene scene = eclat::load_scene(dir_ / "main.json");
    const Entity root = by_path(scene, "lab/eclat_lab.glb");
    bool ambiguous = false;
    Entity sphere = eclat::find_by_path(scene.world, root, "Sphere", ambiguous);
    ASSERT_TRUE(sphere);
    EXPECT_EQ(material_of(scene, sphere).base_color, glm::vec4(0, 0, 1, 1));
    EXPECT_FLOAT_EQ(material_of(scene, sphere).phong.ks, 0.9f);
    Entity pebble = eclat::find_by_path(scene.world, root, "Cube/Pebble", ambiguous);
    ASSERT_TRUE(pebble);
    EXPECT_EQ(material_of(scene, pebble).name, "gold");
    EXPECT_FLOAT_EQ(scene.world.get<eclat::Transform>(pebble).translation.y, 4.0f);
    EXPECT_FALSE(scene.world.has<eclat::MeshRenderer>(eclat::find_by_path(scene.world, root, "Ground", ambiguous)));
}

TEST_F(Compose, GltfUnknownNodeAndMaterialSuggest) {
    write("a.json", R"({"entities": [{"gltf": ")" + lab() + R"(", "overrides": {"nodes": {"Cube/Pebbel": {}}}}]})");
    EXPECT_NE(error("a.json").find(
                  "/entities/0/overrides/nodes/Cube~1Pebbel: no node at path 'Cube/Pebbel' (did you mean 'Cube/Pebble'?)"),
              std::string::npos);
    write("b.json", R"({"entities": [{"gltf": ")" + lab() + R"(", "overrides": {"materials": {"Rok": {}}}}]})");
    EXPECT_NE(error("b.json").find("/entities/0/overrides/materials/Rok: the glTF has no material 'Rok' (did you mean 'Rock'?)"),
              std::string::npos);
}

TEST_F(Compose, NamedCamerasAndGltfCamerasAreSelectable) {
    write("main.json", R"({"camera": {"position": [0, 0, 3]}, "cameras": {"top": {"position": [0, 9, 0.1]}},
      "entities": [{"name": "a", "gltf": ")" +
                           lab() + R"("}, {"name": "b", "gltf": ")" + lab() +
                           R"(", "transform": {"translation": [100, 0, 0]}}]})");
    Scene scene = eclat::load_scene(dir_ / "main.json");
    EXPECT_EQ(scene.camera.position, glm::vec3(0, 0, 3));  // the scene's own stays the default
    ASSERT_EQ(scene.cameras.size(), 3u);
    eclat::select_camera(scene, "top");
    EXPECT_EQ(scene.camera.position, glm::vec3(0, 9, 0.1f));
    eclat::select_camera(scene, "a/eclat_lab.glb/Camera");
    const glm::vec3 a = scene.camera.position;
    eclat::select_camera(scene, "b/eclat_lab.glb/Camera");
    EXPECT_NEAR(scene.camera.position.x - a.x, 100.0f, 1e-3f);
    eclat::select_camera(scene, "Camera");  // the node's name: the first placement's
    EXPECT_EQ(scene.camera.position, a);
    try {
        eclat::select_camera(scene, "tpo");
        ADD_FAILURE() << "an unknown camera was accepted";
    } catch (const eclat::Error& e) {
        EXPECT_EQ(e.message(),
                  "--camera tpo: no camera 'tpo' (did you mean 'top'?); the scene has 0: 'top', 1: 'Camera', 2: 'Camera'");
    }
}

TEST_F(Compose, GltfFileCamerasByNumberInFileOrder) {
    const fs::path file = fs::path(ECLAT_SOURCE_DIR) / "../shared/gltf-samples/Cameras/glTF/Cameras.gltf";
    if (!fs::exists(file)) GTEST_SKIP() << "no glTF sample at " << file.string() << " (../shared is outside the repo)";
    Scene scene = eclat::scene_from_gltf(file);
    ASSERT_EQ(scene.cameras.size(), 2u);  // a perspective and an orthographic camera node, unnamed
    EXPECT_EQ(scene.cameras[1].name, "node 2");  // the glTF loader names unnamed nodes "node N"
    EXPECT_FALSE(scene.camera.orthographic);  // the default is camera 0
    eclat::select_camera(scene, "1");
    EXPECT_TRUE(scene.camera.orthographic);
    EXPECT_FLOAT_EQ(scene.camera.ortho_half_height, 1.0f);
    eclat::select_camera(scene, "0");
    EXPECT_FALSE(scene.camera.orthographic);
    EXPECT_THROW(eclat::select_camera(scene, "2"), eclat::Error);
}

TEST_F(Compose, CheckModeCollectsEveryError) {
    write("lib.json", R"({"entities": [{"mesh": {"shape": "cone"}}]})");
    write("main.json", R"({"include": ["lib.json", "missing.json"],
      "materials": {"m": {"baseColorTexture": "nothere.png"}},
      "entities": [{"mesh": {"shape": "cube"}, "material": "mm"}, {"light": {"type": "spot", "innerConeDegrees": 50, "outerConeDegrees": 10}},
                   {"name": "ok", "mesh": {"shape": "cube"}}]})");
    std::vector<eclat::Error> errors;
    eclat::SceneLoadOptions options;
    options.errors = &errors;
    options.decode_images = false;
    Scene scene = eclat::load_scene(dir_ / "main.json", options);
    std::vector<std::string> pointers;
    for (const auto& e : errors) pointers.push_back(e.where().pointer);
    EXPECT_EQ(pointers, (std::vector<std::string>{"/include/1", "/entities/0/mesh/shape", "/entities/0/material",
                                                  "/entities/1/light/innerConeDegrees", "/materials/m/baseColorTexture"}));
    EXPECT_TRUE(scene.world.has<eclat::MeshRenderer>(by_path(scene, "ok")));  // went on past the failures
}

TEST_F(Compose, CheckModeReadsTextureHeadersWithoutDecoding) {
    eclat::SceneLoadOptions options;
    options.decode_images = false;
    Scene scene = eclat::load_scene(fs::path(ECLAT_SOURCE_DIR) / "scenes" / "showcase.json", options);
    ASSERT_FALSE(scene.images.empty());
    EXPECT_GT(scene.images[0].width, 0);
    EXPECT_TRUE(scene.images[0].pixels.empty());
}

}  // namespace
