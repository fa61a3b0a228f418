// Override edits reach the world (issue 13 item 2, no GL): a node the editor selects in the
// world (scene/placement_nodes.hpp) maps to the node path its placement's "overrides" use, the
// patch the inspector builds for it (editor/core/override_patch.hpp) is applied to the document,
// and a load of the edited text — what the editor's rebuild does — shows exactly that change on
// exactly that node; revert and undo give the glTF's or prefab's values back.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/path_policy.hpp"
#include "core/transform.hpp"
#include "editor/core/edit_history.hpp"
#include "editor/core/override_patch.hpp"
#include "editor/core/scene_document.hpp"
#include "scene/node_paths.hpp"
#include "scene/placement_nodes.hpp"
#include "scene/scene_loader.hpp"

namespace eclat::editor {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    fs::path dir = fs::path(::testing::TempDir()) / (std::string("eclat_override_world_") + info->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

Scene load_text(const SceneDocument& doc) { return load_scene(JsonDocument::parse(doc.text(), doc.path().string())); }

Entity at_path(const Scene& scene, Entity root, const std::string& path) {
    bool ambiguous = false;
    Entity e = find_by_path(scene.world, root, path, ambiguous);
    EXPECT_FALSE(ambiguous);
    return e;
}

Entity named(const Scene& scene, const std::string& name) {
    Entity found;
    scene.world.view<Name>().each([&](Entity e, const Name& n) {
        if (!found && n.value == name) found = e;
    });
    return found;
}

// A prefab whose slab carries an entity named "a/b": its node path is "slab/a~1b".
struct PrefabScene {
    fs::path dir = fresh_dir();
    std::string text = R"({
  "entities": [
    {"name": "rock", "scene": "rock.json", "transform": {"translation": [1, 0, 0]}}
  ]
}
)";
    PrefabScene() {
        write(dir / "rock.json", R"({"materials": {"stone": {"phong": {"ks": 0.3}}},
  "entities": [{"name": "slab", "mesh": {"shape": "cube", "size": 0.6}, "material": "stone",
    "children": [{"name": "a/b", "mesh": {"shape": "uvsphere", "radius": 0.25}, "material": "stone",
                  "transform": {"translation": [0, 0.5, 0]}}]}]})");
        write(dir / "main.json", text);
    }
};

TEST(EditorOverrideWorld, APrefabEntityMapsToItsNodePathAndItsOverrideMovesOnlyIt) {
    PrefabScene s;
    SceneDocument doc = SceneDocument::load(s.dir / "main.json");
    EditHistory history(doc);
    Scene scene = load_text(doc);
    const Entity ab = named(scene, "a/b");
    ASSERT_TRUE(ab);
    const std::optional<PlacedNode> placed = placed_node(scene.world, ab, doc.path().string());
    ASSERT_TRUE(placed);
    EXPECT_EQ(placed->path, "slab/a~1b") << "a '/' inside a name is written ~1";
    EXPECT_EQ(scene.world.get<SourceRef>(placed->placement).pointer, "/entities/0");
    EXPECT_EQ(override_root(scene.world, placed->placement), placed->placement) << "a prefab's paths start at the placement";
    // The placement itself, and an entity of no placement, map to no node.
    EXPECT_EQ(placed_node(scene.world, placed->placement, doc.path().string())->path, "");

    std::vector<std::string> keys = node_override_keys(placed->path);
    keys.insert(keys.end(), {"transform", "translation"});
    history.apply(set_value_patch(doc.value(), "/entities/0", keys, DocJson::array({0, 2, 0})));
    EXPECT_NE(doc.text().find("\"slab/a~1b\""), std::string::npos) << doc.text();
    Scene edited = load_text(doc);
    const Entity rock = named(edited, "rock");
    EXPECT_EQ(edited.world.get<Transform>(at_path(edited, rock, "slab/a~1b")).translation, glm::vec3(0, 2, 0));
    EXPECT_EQ(edited.world.get<Transform>(at_path(edited, rock, "slab")).translation, glm::vec3(0, 0, 0))
        << "only the node moved";

    // Revert: the override goes with the objects it created, and the prefab's value is back.
    history.apply(remove_value_patch(doc.value(), "/entities/0", keys));
    EXPECT_EQ(doc.text(), s.text);
    Scene reverted = load_text(doc);
    EXPECT_EQ(reverted.world.get<Transform>(at_path(reverted, named(reverted, "rock"), "slab/a~1b")).translation,
              glm::vec3(0, 0.5f, 0));
    history.undo();
    history.undo();
    EXPECT_EQ(doc.text(), s.text);
}

TEST(EditorOverrideWorld, AGltfNodeMapsBelowTheInstanceRootAndItsOverridesReachTheWorld) {
    const fs::path dir = fresh_dir();
    set_allowed_paths({(fs::path(ECLAT_SOURCE_DIR) / "assets").string()});  // the scene lies in a temp folder
    const std::string glb = fs::relative(fs::path(ECLAT_SOURCE_DIR) / "assets/blender/eclat_lab.glb", dir).generic_string();
    const std::string text = "{\"entities\": [{\"name\": \"lab\", \"gltf\": \"" + glb + "\"}]}\n";
    write(dir / "main.json", text);
    SceneDocument doc = SceneDocument::load(dir / "main.json");
    EditHistory history(doc);
    Scene scene = load_text(doc);
    const Entity lab = named(scene, "lab");
    const Entity root = override_root(scene.world, lab);
    ASSERT_NE(root, lab) << "a glTF placement's paths start at its instance root";
    EXPECT_EQ(scene.world.get<Name>(root).value, "eclat_lab.glb");
    const Entity pebble = at_path(scene, root, "Cube/Pebble");
    ASSERT_TRUE(pebble);
    const std::optional<PlacedNode> placed = placed_node(scene.world, pebble, doc.path().string());
    ASSERT_TRUE(placed);
    EXPECT_EQ(placed->placement, lab);
    EXPECT_EQ(placed->path, "Cube/Pebble");
    EXPECT_EQ(placed_node(scene.world, root, doc.path().string())->path, "") << "the instance root is the placement";

    // Hide the sphere, give the pebble's material a k_s: one patch each.
    std::vector<std::string> visible = node_override_keys("Sphere");
    visible.push_back("visible");
    history.apply(set_value_patch(doc.value(), "/entities/0", visible, false));
    const std::uint32_t rock = scene.world.get<MeshRenderer>(at_path(scene, root, "Sphere")).material;
    const std::string material = scene.materials[rock].name;
    std::vector<std::string> ks = material_override_keys(material);
    ks.insert(ks.end(), {"phong", "ks"});
    history.apply(set_value_patch(doc.value(), "/entities/0", ks, 0.75));
    EXPECT_EQ(doc.value()["entities"][0]["overrides"],
              DocJson::parse(R"({"nodes": {"Sphere": {"visible": false}}, "materials": {")" + material +
                             R"(": {"phong": {"ks": 0.75}}}})"));
    Scene edited = load_text(doc);
    const Entity edited_root = override_root(edited.world, named(edited, "lab"));
    EXPECT_FALSE(edited.world.has<MeshRenderer>(at_path(edited, edited_root, "Sphere")));
    EXPECT_TRUE(edited.world.has<MeshRenderer>(at_path(edited, edited_root, "Ground")));
    bool any = false;
    edited.world.view<MeshRenderer>().each([&](Entity, const MeshRenderer& r) {
        if (edited.materials[r.material].name != material) return;
        EXPECT_FLOAT_EQ(edited.materials[r.material].phong.ks, 0.75f);
        any = true;
    });
    EXPECT_TRUE(any) << "some node still draws with " << material;
    while (history.can_undo()) history.undo();
    EXPECT_EQ(doc.text(), text);
}

}  // namespace
}  // namespace eclat::editor
