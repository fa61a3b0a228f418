// The editor's world updated in place (scene/scene_patch.hpp, issue 13 item 1), without GL:
// random sequences of cheap edits with undos and redos, each applied to the scene in place as
// the editor does (the patch's pointers → scene_pieces() → patch_scene()), give the scene a
// full load of the final text gives, field by field; a bad value fails with the loader's own
// error and changes nothing; what is not a piece, or not patchable in this scene, is refused.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "cheap_edits.hpp"
#include "core/error.hpp"
#include "editor/core/edit_history.hpp"
#include "editor/core/patch_pointers.hpp"
#include "editor/core/scene_document.hpp"
#include "scene/scene_loader.hpp"
#include "scene/scene_patch.hpp"
#include "scene_compare.hpp"

namespace eclat::editor {
namespace {

namespace fs = std::filesystem;
using edit_test::CheapEdits;
using edit_test::expect_same_scene;

const fs::path kSource = ECLAT_SOURCE_DIR;

Scene load_text(const SceneDocument& doc) { return load_scene(JsonDocument::parse(doc.text(), doc.path().string())); }

// What the editor does with a patch it applied: the world in place, when every pointer is a
// piece this scene can take.
void patch_in_place(Scene& scene, const SceneDocument& doc, const DocJson& applied) {
    const std::optional<std::vector<ScenePiece>> pieces = scene_pieces(changed_pointers(applied));
    ASSERT_TRUE(pieces) << "not all pieces: " << applied.dump();
    ASSERT_TRUE(patch_scene(scene, JsonDocument::parse(doc.text(), doc.path().string()), *pieces))
        << "refused in place: " << applied.dump();
}

class RandomCheapEdits : public ::testing::TestWithParam<const char*> {};

TEST_P(RandomCheapEdits, InPlaceEqualsAFullLoadOfTheFinalText) {
    const fs::path file = kSource / GetParam();
    int undos = 0, redos = 0;
    for (std::uint32_t seed : {1u, 2u, 3u, 4u}) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        SceneDocument doc = SceneDocument::load(file);
        EditHistory history(doc);
        Scene scene = load_text(doc);
        CheapEdits edits(doc.value(), seed);
        ASSERT_GT(edits.target_count(), 10u);
        int applied_edits = 0;
        for (int step = 1; step <= 60; ++step) {
            const std::size_t choice = edits.below(10);
            DocJson applied;
            if (choice < 2 && history.can_undo()) {
                applied = history.undo();
                ++undos;
            } else if (choice < 5 && history.can_redo()) {
                applied = history.redo();
                ++redos;
            } else {
                applied = history.apply(DocJson::array({edits.edit(doc.value(), true)}));
                ++applied_edits;
            }
            patch_in_place(scene, doc, applied);
            if (HasFatalFailure()) return;
            if (step % 20 == 0) {
                SCOPED_TRACE("after step " + std::to_string(step));
                expect_same_scene(scene, load_text(doc));
            }
        }
        EXPECT_GT(applied_edits, 30);
        EXPECT_NE(doc.text(), SceneDocument::load(file).text()) << "the edits should have changed the file";
        // Undoing every step in place returns the scene as loaded from the file.
        while (history.can_undo()) {
            patch_in_place(scene, doc, history.undo());
            if (HasFatalFailure()) return;
        }
        ASSERT_EQ(doc.text(), SceneDocument::load(file).text());
        expect_same_scene(scene, load_text(doc));
    }
    EXPECT_GT(undos, 10);
    EXPECT_GT(redos, 5);
}

INSTANTIATE_TEST_SUITE_P(Scenes, RandomCheapEdits,
                         ::testing::Values("tests/data/editor/incremental.json", "scenes/showcase.json",
                                           "tests/data/editor/two_spheres.json", "scenes/lab/shadows.json"),
                         [](const auto& param_info) {
                             std::string name = fs::path(param_info.param).stem().string();
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });

// The patched scene moved: a changed transform is propagated to the children's world matrices,
// a material value and a light reach the scene (not only that both sides agree).
TEST(EditorWorldPatch, EditsReachTheSceneAndTheChildren) {
    SceneDocument doc = SceneDocument::load(kSource / "tests/data/editor/incremental.json");
    EditHistory history(doc);
    Scene scene = load_text(doc);
    auto entity = [&](const std::string& pointer) {
        Entity found;
        scene.world.view<SourceRef>().each([&](Entity e, const SourceRef& s) {
            if (s.pointer == pointer) found = e;
        });
        return found;
    };
    const Entity orb = entity("/entities/1/children/0");
    ASSERT_TRUE(orb);
    const glm::vec3 orb_before = glm::vec3(scene.world.get<WorldTransform>(orb).matrix[3]);
    patch_in_place(scene, doc, history.apply(DocJson::parse(R"([{"op": "replace", "path": "/entities/1/transform/translation",
                                                      "value": [0.8, 0.4, 0.4]}])")));
    const glm::vec3 orb_after = glm::vec3(scene.world.get<WorldTransform>(orb).matrix[3]);
    EXPECT_NEAR(orb_after.x - orb_before.x, 2.0f, 1e-5f) << "the child moves with its parent";

    patch_in_place(scene, doc,
                   history.apply(DocJson::parse(R"([{"op": "replace", "path": "/materials/jade/phong/kd", "value": 0.25},
                                                     {"op": "add", "path": "/entities/4/light/intensity", "value": 0.125}])")));
    EXPECT_EQ(scene.materials[scene.file_materials.at("jade")].phong.kd, 0.25f);
    EXPECT_EQ(scene.world.get<Light>(entity("/entities/4")).intensity, 0.125f);
}

// A bad value fails as a full load of the same text fails (message, file:line:col, pointer),
// and the scene stays the one loaded from the text before.
TEST(EditorWorldPatch, BadValueFailsAsTheLoaderDoesAndChangesNothing) {
    const char* bad[] = {
        R"({"op": "replace", "path": "/materials/jade/phong/kd", "value": "shiny"})",
        R"({"op": "add", "path": "/materials/jade/phong/glossy", "value": 1})",
        R"({"op": "replace", "path": "/entities/4/light/intensity", "value": -1})",
        R"({"op": "replace", "path": "/entities/1/transform/translation", "value": [1, 2]})",
        R"({"op": "replace", "path": "/camera/position", "value": [0, 0.5, 0]})",
        R"({"op": "replace", "path": "/ambient/color", "value": "blue"})",
        R"({"op": "replace", "path": "/entities/6/light/innerConeDegrees", "value": 40})",
        R"({"op": "replace", "path": "/entities/1/transform", "value": 3})",
    };
    for (const char* op : bad) {
        SCOPED_TRACE(op);
        SceneDocument doc = SceneDocument::load(kSource / "tests/data/editor/incremental.json");
        EditHistory history(doc);
        Scene scene = load_text(doc);
        const DocJson applied = history.apply(DocJson::array({DocJson::parse(op)}));
        std::string full_load_error;
        try {
            load_text(doc);
        } catch (const Error& e) {
            full_load_error = e.what();
        }
        ASSERT_FALSE(full_load_error.empty()) << "the value should be bad";
        const auto pieces = scene_pieces(changed_pointers(applied));
        ASSERT_TRUE(pieces);
        try {
            patch_scene(scene, JsonDocument::parse(doc.text(), doc.path().string()), *pieces);
            ADD_FAILURE() << "patch_scene took a bad value";
        } catch (const Error& e) {
            EXPECT_EQ(std::string(e.what()), full_load_error);
        }
        history.undo();
        expect_same_scene(scene, load_text(doc));
    }
}

TEST(EditorWorldPatch, WhatIsNotAPieceRebuilds) {
    for (const char* pointer : {"",
                                "/entities",
                                "/entities/-",
                                "/entities/3",
                                "/entities/3/name",
                                "/entities/3/mesh/radius",
                                "/entities/3/material",
                                "/entities/0/gltf",
                                "/entities/0/scene",
                                "/entities/0/overrides/materials/x/phong/kd",
                                "/entities/01/transform",
                                "/entities/x/transform",
                                "/entities/1/children",
                                "/entities/1/children/0",
                                "/entities/1/children/-/transform",
                                "/materials",
                                "/materials/jade",
                                "/materials/jade/baseColorTexture",
                                "/materials/rock/normalTexture/file",
                                "/materials/rock/emissiveTexture",
                                "/include/0",
                                "/include",
                                "/pipeline",
                                "/cameras/top/position",
                                "/view",
                                "/maps/normal",
                                "/displacement",
                                "/exposure",
                                "/tonemap",
                                "/shadows",
                                "/description"}) {
        EXPECT_FALSE(scene_pieces({pointer})) << pointer;
        EXPECT_FALSE(scene_pieces({"/entities/1/transform/translation", pointer})) << "with " << pointer;
    }
}

TEST(EditorWorldPatch, PointersNameTheirPiecesOnce) {
    const auto pieces = scene_pieces({"/entities/2/children/0/transform/translation/1", "/entities/2/children/0/transform",
                                      "/entities/4/light/color", "/materials/jade/phong/kd", "/materials/jade/emissive",
                                      "/materials/a~1b/phong", "/camera/fovY", "/camera", "/ambient/intensity"});
    ASSERT_TRUE(pieces);
    const std::vector<ScenePiece> expected{{ScenePieceKind::transform, "/entities/2/children/0"},
                                           {ScenePieceKind::light, "/entities/4"},
                                           {ScenePieceKind::material, "/materials/a~1b"},
                                           {ScenePieceKind::material, "/materials/jade"},
                                           {ScenePieceKind::camera, "/camera"},
                                           {ScenePieceKind::ambient, "/ambient"}};
    std::vector<ScenePiece> sorted = expected;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(*pieces, sorted);
    // A test changes nothing; a copy's source stays; a move's source is taken away.
    EXPECT_EQ(changed_pointers(DocJson::parse(R"([{"op": "test", "path": "/name", "value": 1},
        {"op": "copy", "from": "/entities/0", "path": "/materials/a/phong/kd"},
        {"op": "move", "from": "/materials/b/phong/kd", "path": "/materials/a/phong/ks"}])")),
              (std::vector<std::string>{"/materials/a/phong/kd", "/materials/a/phong/ks", "/materials/b/phong/kd"}));
}

// Pieces this scene cannot take in place: patch_scene says so and changes nothing.
TEST(EditorWorldPatch, PiecesTheSceneCannotTakeLeaveItUnchanged) {
    const char* refused[] = {
        R"({"op": "add", "path": "/entities/0/light", "value": {"type": "point"}})",  // a light appears
        R"({"op": "remove", "path": "/entities/4/light"})",                            // a light goes
        R"({"op": "remove", "path": "/camera"})",                                      // no camera: a default or glTF one
        R"({"op": "remove", "path": "/ambient"})",
    };
    for (const char* op : refused) {
        SCOPED_TRACE(op);
        SceneDocument doc = SceneDocument::load(kSource / "tests/data/editor/incremental.json");
        EditHistory history(doc);
        Scene scene = load_text(doc);
        const DocJson applied = history.apply(DocJson::array({DocJson::parse(op)}));
        const auto pieces = scene_pieces(changed_pointers(applied));
        ASSERT_TRUE(pieces);
        EXPECT_FALSE(patch_scene(scene, JsonDocument::parse(doc.text(), doc.path().string()), *pieces));
        history.undo();
        expect_same_scene(scene, load_text(doc));
    }
    {
        // A material whose texture keys changed keeps no slot to reuse (the texture op itself is no
        // piece; here a value edit comes with it in the text).
        SceneDocument doc = SceneDocument::load(kSource / "scenes/showcase.json");
        EditHistory history(doc);
        Scene scene = load_text(doc);
        history.apply(DocJson::parse(R"([{"op": "remove", "path": "/materials/rock/baseColorTexture"}])"));
        EXPECT_FALSE(patch_scene(scene, JsonDocument::parse(doc.text(), doc.path().string()),
                                 {{ScenePieceKind::material, "/materials/rock"}}));
        EXPECT_FALSE(patch_scene(scene, JsonDocument::parse(doc.text(), doc.path().string()),
                                 {{ScenePieceKind::material, "/materials/nope"}}));
    }
}

// With an include, the camera and ambient light of the file lie over the include's: read alone
// they would lose what the include sets, so they rebuild; transforms and materials of the file
// itself still patch in place.
TEST(EditorWorldPatch, IncludedSettingsRebuildTheFilesOwnPiecesDoNot) {
    const fs::path dir = fs::temp_directory_path() / ("eclat-scene-patch-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "part.json") << R"({"camera": {"position": [0, 0, 5], "fovY": 30}, "ambient": {"intensity": 0.3},
  "materials": {"shared": {"phong": {"kd": 0.5}}},
  "entities": [{"name": "lamp", "light": {"type": "point"}, "transform": {"translation": [0, 2, 0]}}]})";
    std::ofstream(dir / "main.json") << R"({"include": ["part.json"],
  "camera": {"target": [0, 1, 0]}, "ambient": {"color": [1, 0.5, 0.5]},
  "materials": {"own": {"phong": {"kd": 0.7}}},
  "entities": [{"name": "ball", "mesh": {"shape": "uvsphere"}, "material": "own", "transform": {"translation": [1, 0, 0]}},
               {"name": "box", "mesh": {"shape": "cube"}, "material": "shared"}]})";
    SceneDocument doc = SceneDocument::load(dir / "main.json");
    EditHistory history(doc);
    Scene scene = load_text(doc);
    for (const char* op : {R"({"op": "replace", "path": "/camera/target", "value": [0, 2, 0]})",
                           R"({"op": "replace", "path": "/ambient/color", "value": [0.5, 0.5, 1]})"}) {
        const DocJson applied = history.apply(DocJson::array({DocJson::parse(op)}));
        EXPECT_FALSE(
            patch_scene(scene, JsonDocument::parse(doc.text(), doc.path().string()), *scene_pieces(changed_pointers(applied))))
            << op;
        history.undo();
    }
    patch_in_place(scene, doc,
                   history.apply(DocJson::parse(R"([{"op": "replace", "path": "/materials/own/phong/kd", "value": 0.2},
        {"op": "replace", "path": "/entities/0/transform/translation", "value": [2, 0, 0]}])")));
    expect_same_scene(scene, load_text(doc));
    EXPECT_EQ(scene.file_materials.count("shared"), 0u) << "the include's material is not the file's";
    fs::remove_all(dir);
}

}  // namespace
}  // namespace eclat::editor
