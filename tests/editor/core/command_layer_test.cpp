// The command layer: edits go through the history (undoable, saved), select/view/frames reach the
// app's UiHandler and never the history, and errors name the script step (file:line:col, index
// and pointer) and, for an edit to something another file defines, that file.
#include <gtest/gtest.h>

#include <set>

#include "editor/core/command_layer.hpp"
#include "test_support.hpp"

namespace eclat::editor {
namespace {

using test::fresh_dir;
using test::read_file;
using test::write_file;
namespace fs = std::filesystem;

struct RecordingUi : UiHandler {
    std::set<std::string> entities{"orb", "floor"};
    std::vector<std::string> calls;
    std::vector<DocJson> patches;
    void select(const std::string& entity) override {
        if (!entities.count(entity)) throw Error("no entity '" + entity + "'");
        calls.push_back("select " + entity);
    }
    void view(const std::string& mode) override { calls.push_back("view " + mode); }
    void frames(int count) override { calls.push_back("frames " + std::to_string(count)); }
    void document_changed(const DocJson& applied_patch) override { patches.push_back(applied_patch); }
};

const char* const kScene = R"({
  "materials": {
    "jade": {"phong": {"ks": 0.6}}
  },
  "entities": [
    {"name": "orb", "material": "jade"}
  ]
}
)";

struct Fixture {
    fs::path dir = fresh_dir();
    fs::path file = dir / "x.json";
    SceneDocument doc;
    EditHistory history;
    RecordingUi ui;
    CommandLayer layer;
    explicit Fixture(const std::string& text = kScene)
        : doc((write_file(file, text), SceneDocument::load(file))), history(doc), layer(doc, history, ui) {}

    std::string run_error(const std::string& script) {
        try {
            layer.run_script(parse_script(script, "actions.json"));
        } catch (const Error& e) {
            return e.what();
        }
        return "no error";
    }
};

TEST(EditorCommands, UiCommandsReachTheHandlerAndNotTheHistory) {
    Fixture f;
    f.layer.run_script(parse_script(R"([
      {"op": "replace", "path": "/materials/jade/phong/ks", "value": 0.05},
      {"op": "select", "entity": "orb"},
      {"op": "view", "mode": "normal"},
      {"op": "frames", "count": 4},
      {"op": "add", "path": "/entities/0/visible", "value": false},
      {"op": "undo"},
      {"op": "undo"},
      {"op": "redo"}
    ])",
                                    "actions.json"));
    EXPECT_EQ(f.ui.calls, (std::vector<std::string>{"select orb", "view normal", "frames 4"}));
    EXPECT_EQ(f.history.size(), 1u);  // two edits, two undos, one redo
    EXPECT_TRUE(f.history.can_redo());
    // The world hears every change: two edits, two inverses, one redo.
    ASSERT_EQ(f.ui.patches.size(), 5u);
    EXPECT_EQ(f.ui.patches[0], DocJson::parse(R"([{"op": "replace", "path": "/materials/jade/phong/ks", "value": 0.05}])"));
    EXPECT_EQ(f.ui.patches[2], DocJson::parse(R"([{"op": "remove", "path": "/entities/0/visible"}])"));
    EXPECT_EQ(f.ui.patches[3], DocJson::parse(R"([{"op": "replace", "path": "/materials/jade/phong/ks", "value": 0.6}])"));
    EXPECT_EQ(f.doc.value()["materials"]["jade"]["phong"]["ks"], 0.05);
    EXPECT_FALSE(f.doc.value()["entities"][0].contains("visible"));
    EXPECT_TRUE(f.history.dirty());
}

TEST(EditorCommands, SaveWritesTheSceneAndMarksItSavedACopyDoesNot) {
    Fixture f;
    const fs::path copy = f.dir / "copy.json";
    f.layer.run_script(parse_script(R"([
      {"op": "replace", "path": "/materials/jade/phong/ks", "value": 0.05},
      {"op": "save", "file": ")" + copy.string() +
                                        R"("}
    ])",
                                    "actions.json"));
    EXPECT_TRUE(f.history.dirty());
    EXPECT_EQ(read_file(copy), f.doc.text());
    EXPECT_EQ(read_file(f.file), kScene);
    f.layer.run(SaveCommand{});
    EXPECT_FALSE(f.history.dirty());
    EXPECT_EQ(read_file(f.file), f.doc.text());
    f.layer.run(UndoCommand{});
    EXPECT_TRUE(f.history.dirty());
    f.layer.run(RedoCommand{});
    EXPECT_FALSE(f.history.dirty());  // back at the saved state
}

TEST(EditorCommands, APathThatDoesNotExistNamesTheStepAndTheScene) {
    Fixture f;
    EXPECT_EQ(f.run_error(R"([
  {"op": "select", "entity": "orb"},
  {"op": "view", "mode": "normal"},
  {"op": "frames", "count": 1},
  {"op": "undo"},
  {"op": "replace", "path": "/materials/nope/ks", "value": 1}
])"),
              "actions.json:5:3: /3: nothing to undo");
    EXPECT_EQ(f.run_error(R"([
  {"op": "select", "entity": "orb"},
  {"op": "view", "mode": "normal"},
  {"op": "frames", "count": 1},
  {"op": "replace", "path": "/materials/jade/phong/ks", "value": 1},
  {"op": "replace", "path": "/materials/nope", "value": 1}
])"),
              "actions.json:6:3: /4/path: /materials/nope does not exist in " + f.file.string());
    // The edits before the failing step stay applied (and undoable).
    EXPECT_EQ(f.doc.value()["materials"]["jade"]["phong"]["ks"], 1);
    EXPECT_EQ(f.history.size(), 1u);
}

TEST(EditorCommands, UiErrorsGetTheStepsPlace) {
    Fixture f;
    EXPECT_EQ(f.run_error("[\n  {\"op\": \"select\", \"entity\": \"orb\"},\n  {\"op\": \"select\", \"entity\": \"nope\"}\n]"),
              "actions.json:3:3: /1/entity: no entity 'nope'");
    // From the UI (no script), the error is the handler's own.
    EXPECT_THROW(f.layer.run(SelectCommand{"nope"}), Error);
}

TEST(EditorCommands, AnEditToAnIncludedMaterialIsRefusedNamingTheInclude) {
    fs::path dir = fresh_dir();
    fs::create_directories(dir / "parts");
    write_file(dir / "parts/stone.json", R"({"materials": {"stone": {"phong": {"ks": 0.3}}}})");
    write_file(dir / "parts/all.json", R"({"include": ["stone.json"], "cameras": {"top": {"position": [0, 5, 0]}}})");
    write_file(dir / "main.json", R"({"include": ["parts/all.json"], "materials": {"own": {}}, "entities": []})");
    SceneDocument doc = SceneDocument::load(dir / "main.json");
    EditHistory history(doc);
    RecordingUi ui;
    CommandLayer layer(doc, history, ui);
    auto error = [&](const std::string& op) {
        try {
            layer.run_script(parse_script("[" + op + "]", "actions.json"));
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string main = (dir / "main.json").string();
    EXPECT_EQ(
        error(R"({"op": "replace", "path": "/materials/stone/phong/ks", "value": 0.05})"),
        "actions.json:1:2: /0/path: the material 'stone' is defined in parts/stone.json, included by " + main +
            "; the editor writes only the file it edits: edit /materials/stone/phong/ks in parts/stone.json, or add 'stone' to "
            "this file's materials to "
            "replace it");
    EXPECT_EQ(error(R"({"op": "remove", "path": "/cameras/top"})"),
              "actions.json:1:2: /0/path: the camera 'top' is defined in parts/all.json, included by " + main +
                  "; the editor writes only the file it edits: edit /cameras/top in parts/all.json, or add 'top' to this file's "
                  "cameras to "
                  "replace it");
    // A name no file defines is an ordinary missing path.
    EXPECT_EQ(error(R"({"op": "replace", "path": "/materials/nope/ks", "value": 1})"),
              "actions.json:1:2: /0/path: /materials/nope does not exist in " + main);
    // Defining the material here (the documented way to replace an included one) is an edit of this file.
    EXPECT_EQ(error(R"({"op": "add", "path": "/materials/stone", "value": {"phong": {"ks": 0.05}}})"), "no error");
    EXPECT_EQ(history.size(), 1u);
}

TEST(EditorCommands, AnEditInsideAPrefabOrGltfPlacementIsRefusedNamingTheFile) {
    Fixture f(R"({"entities": [
  {"name": "rock-a", "scene": "rock.json"},
  {"name": "lab", "gltf": "lab.glb", "children": [{"name": "tag", "scene": "tag.json"}]}
]}
)");
    EXPECT_EQ(f.run_error(R"([{"op": "replace", "path": "/entities/0/children/0/material", "value": "gold"}])"),
              "actions.json:1:2: /0/path: entity 'rock-a' places the prefab rock.json; its entities are defined there: edit that "
              "file, or change this placement with /entities/0/overrides");
    EXPECT_EQ(
        f.run_error(R"([{"op": "remove", "path": "/entities/1/children/0/children/2"}])"),
        "actions.json:1:2: /0/path: entity 'tag' places the prefab tag.json; its entities are defined there: edit that file, "
        "or change this placement with /entities/1/children/0/overrides");
    // Other missing members of a placement are ordinary missing paths.
    EXPECT_EQ(f.run_error(R"([{"op": "replace", "path": "/entities/0/transform/scale", "value": 2}])"),
              "actions.json:1:2: /0/path: /entities/0/transform does not exist in " + f.file.string());
}

}  // namespace
}  // namespace eclat::editor
