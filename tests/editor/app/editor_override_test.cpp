// Overrides of glTF nodes edited in eclat-editor under Xvfb (issue 13 item 2): a script selects
// one node of a glTF placement ("lab/Sphere"), the inspector's fields for that node write the
// placement's overrides, the viewport follows (the hidden sphere's pixels change, and they are
// what `eclat render` draws of the saved file), "revert" and undo give the file back byte for
// byte, the outline follows the node, and a bad node path is refused with its step's pointer.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

#include "app_test_support.hpp"

using namespace eclat::editor_test;
using nlohmann::json;

namespace {

// The Blender lab placed as a glTF (in place: it names textures beside it), seen from a fixed
// camera (so the saved file, rendered by `eclat render`, sees what the editor's viewport sees).
std::string lab_text(const fs::path& dir) {
    const std::string glb = fs::relative(kSource / "assets/blender/eclat_lab.glb", dir).generic_string();
    return R"({
  "camera": {"position": [3.6, 3.4, 6.2], "target": [0, 0.5, 0], "fovY": 40},
  "ambient": {"color": [0.8, 0.85, 1.0], "intensity": 1.0},
  "entities": [
    {"name": "lab", "gltf": ")" +
           glb + R"("}
  ]
}
)";
}

std::string kLab;  // the scene text of the test's folder (lab_dir)

fs::path lab_dir(const std::string& name) {
    const fs::path dir = work_dir(name);
    kLab = lab_text(dir);
    write_text(dir / "scene.json", kLab);
    return dir;
}

struct ScriptedRun {
    EditorRun run;
    Crop viewport;
    json report;
};

ScriptedRun scripted(const fs::path& dir, const std::string& actions) {
    ScriptedRun r;
    r.run = editor(dir, "scene.json " + script(dir, actions) + " --size " + std::to_string(kWidth) + "x" +
                            std::to_string(kHeight) + " --screenshot shot.png --report report.json --quit");
    EXPECT_EQ(r.run.code, 0) << r.run.err;
    if (r.run.code != 0) return r;
    r.viewport = crop(eclat::load_image(dir / "shot.png"), kLayout.viewport);
    r.report = json::parse(read_text(dir / "report.json"));
    return r;
}

int differing_pixels(const Crop& a, const Crop& b) {
    int n = 0;
    for (int y = 0; y < a.size.y; ++y)
        for (int x = 0; x < a.size.x; ++x) n += !same_pixel(a, b, x, y);
    return n;
}

Crop rendered(const fs::path& dir, const fs::path& scene) {
    const PanelRect& v = kLayout.viewport;
    const fs::path out = dir / "render.png";
    const std::string command = "cd '" + dir.string() + "' && '" ECLAT_CLI "' render --no-direct " + quoted(scene) + " --size " +
                                std::to_string(v.size.x) + "x" + std::to_string(v.size.y) + " -o " + quoted(out) + " >/dev/null";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    return crop(eclat::load_image(out), {{0, 0}, v.size});
}

const char* const kVisible = "field:/entities/0/overrides/nodes/Sphere/visible";

}  // namespace

// Select the node, untick "visible": the document gets exactly that override, the sphere's
// pixels change, and the saved file rendered by `eclat render` is the viewport, pixel for pixel.
TEST(EditorOverride, HidingAGltfNodeWritesItsOverrideAndTheViewportFollows) {
    const fs::path dir = lab_dir("override-hide");
    const ScriptedRun before = scripted(dir, R"([{"op": "frames", "count": 1}])");
    const ScriptedRun r = scripted(dir, std::string(R"([{"op": "select", "entity": "lab/Sphere"},
        {"op": "mouse", "widget": ")") + kVisible +
                                            R"("},
        {"op": "save", "file": "saved.json"}])");
    ASSERT_EQ(r.run.code, 0);
    EXPECT_EQ(r.report["selection"]["pointer"], "/entities/0");
    EXPECT_EQ(r.report["selection"]["node"], "Sphere");
    EXPECT_EQ(r.report["selection"]["name"], "Sphere");
    EXPECT_EQ(r.report["undo_steps"], 1);
    EXPECT_GT(r.report["rebuilds"]["count"], 0) << "an override edit rebuilds the world";
    EXPECT_EQ(r.report["world_error"], "");
    json expected = json::parse(kLab);
    expected["entities"][0]["overrides"] = json::parse(R"({"nodes": {"Sphere": {"visible": false}}})");
    EXPECT_EQ(json::parse(read_text(dir / "saved.json")), expected) << read_text(dir / "saved.json");
    EXPECT_EQ(read_text(dir / "scene.json"), kLab) << "a copy was saved; the scene file is untouched";
    // The sphere is gone: its pixels change (the outline went with it: nothing left to outline).
    EXPECT_GT(differing_pixels(before.viewport, r.viewport), 2000);
    EXPECT_EQ(differing_pixels(r.viewport, rendered(dir, dir / "saved.json")), 0)
        << "the viewport is not eclat render of the saved file";
}

// "revert" takes the override away again (and the objects it created): the file is the
// original byte for byte, as it is after undo.
TEST(EditorOverride, RevertAndUndoGiveTheFileBackByteForByte) {
    const fs::path dir = lab_dir("override-revert");
    const std::string select = R"({"op": "select", "entity": "lab/Sphere"})";
    const std::string hide = std::string(R"({"op": "mouse", "widget": ")") + kVisible + R"("})";
    ScriptedRun r = scripted(dir, "[" + select + ", " + hide + R"(, {"op": "frames", "count": 2},
        {"op": "mouse", "widget": "revert:/entities/0/overrides/nodes/Sphere/visible"}, {"op": "save", "file": "reverted.json"},
        {"op": "undo"}, {"op": "undo"}, {"op": "save", "file": "undone.json"}])");
    ASSERT_EQ(r.run.code, 0);
    EXPECT_EQ(read_text(dir / "reverted.json"), kLab);
    EXPECT_EQ(read_text(dir / "undone.json"), kLab);
    EXPECT_EQ(r.report["undo_steps"], 0);
}

// Dragging the node's translation writes …/transform/translation with the glTF's values
// (the components the drag left alone) and a changed one, in one undo step, under the node
// path "Cube/Pebble" (pointer token Cube~1Pebble).
TEST(EditorOverride, DraggingANodesTranslationWritesTheOverride) {
    const fs::path dir = lab_dir("override-drag");
    const ScriptedRun r = scripted(dir, R"([{"op": "select", "entity": "lab/Cube/Pebble"},
        {"op": "drag", "widget": "field:/entities/0/overrides/nodes/Cube~1Pebble/transform/translation", "dx": 40, "dy": 0},
        {"op": "save", "file": "saved.json"}])");
    ASSERT_EQ(r.run.code, 0);
    EXPECT_EQ(r.report["undo_steps"], 1) << "a drag is one undo step";
    const json saved = json::parse(read_text(dir / "saved.json"));
    ASSERT_TRUE(saved["entities"][0].contains("overrides")) << saved.dump();
    const json& overrides = saved["entities"][0]["overrides"];
    ASSERT_EQ(overrides["nodes"].size(), 1u) << overrides.dump();
    const json& node = overrides["nodes"]["Cube/Pebble"];
    ASSERT_EQ(node.size(), 1u) << node.dump();
    const json& t = node["transform"]["translation"];
    ASSERT_EQ(t.size(), 3u) << t.dump();
    // Pebble's translation in the glb: (0.22, 0.7, -0.22). The widget's centre (the group's,
    // label included) lies on the last component, z, which 40 px to the right at 0.01 a pixel
    // (less the drag threshold) raises; x and y keep the glb's values.
    EXPECT_NEAR(t[0].get<double>(), 0.22, 1e-4) << t.dump();
    EXPECT_NEAR(t[1].get<double>(), 0.7, 1e-4) << t.dump();
    EXPECT_GT(t[2].get<double>(), -0.22 + 0.2) << t.dump();
    EXPECT_LT(t[2].get<double>(), -0.22 + 0.41) << t.dump();
}

// The hierarchy's node row selects the node, not the placement: the outline is the node's
// (fewer pixels change than when the whole placement is selected).
TEST(EditorOverride, TheOutlineFollowsTheSelectedNode) {
    const fs::path dir = lab_dir("override-outline");
    const ScriptedRun none = scripted(dir, R"([{"op": "frames", "count": 1}])");
    const ScriptedRun node = scripted(dir, R"([{"op": "mouse", "widget": "row:Sphere"}])");
    const ScriptedRun all = scripted(dir, R"([{"op": "select", "entity": "lab"}])");
    ASSERT_EQ(node.run.code, 0);
    EXPECT_EQ(node.report["selection"]["node"], "Sphere") << node.report.dump(2);
    EXPECT_FALSE(all.report["selection"].contains("node"));
    const int node_outline = differing_pixels(none.viewport, node.viewport);
    const int placement_outline = differing_pixels(none.viewport, all.viewport);
    EXPECT_GT(node_outline, 50);
    EXPECT_LT(node_outline, placement_outline);
}

// A node path that is not there: exit 2, the step's index and pointer, and the paths there are.
TEST(EditorOverride, ABadNodePathIsRefusedWithItsPointer) {
    const fs::path dir = lab_dir("override-bad-path");
    const EditorRun r = editor(dir, "scene.json " + script(dir, R"([{"op": "frames", "count": 1},
  {"op": "select", "entity": "lab/Cube/Pebbel"}])") +
                                        " --quit");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("actions.json:2:3: /1/entity: select: no node at path 'Cube/Pebbel' below 'lab'"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("did you mean 'Cube/Pebble'?"), std::string::npos) << r.err;
    EXPECT_EQ(read_text(dir / "scene.json"), kLab);
    // And an override written by hand with that path: the loader's own error, with its pointer.
    const EditorRun patch = editor(dir, "scene.json " + script(dir, R"([{"op": "add", "path": "/entities/0/overrides",
  "value": {"nodes": {"Cube/Pebbel": {"visible": false}}}}])") +
                                            " --quit");
    EXPECT_EQ(patch.code, 2) << patch.err;
    EXPECT_NE(patch.err.find(
                  "/entities/0/overrides/nodes/Cube~1Pebbel: no node at path 'Cube/Pebbel' (did you mean 'Cube/Pebble'?)"),
              std::string::npos)
        << patch.err;
    EXPECT_NE(patch.err.find("actions.json:1:"), std::string::npos) << patch.err;
}

// The node's glTF material is edited through the placement's overrides: a drag on k_s writes
// …/overrides/materials/Rock/phong/ks, starting from the effective value — the override the
// file already gives (0.9), not the glTF's own (0.023) — and the viewport is what `eclat
// render` draws of the saved file.
TEST(EditorOverride, ANodesGltfMaterialIsEditedAsAnOverrideFromItsEffectiveValue) {
    const fs::path dir = lab_dir("override-material");
    const std::string glb = fs::relative(kSource / "assets/blender/eclat_lab.glb", dir).generic_string();
    kLab = R"({
  "camera": {"position": [3.6, 3.4, 6.2], "target": [0, 0.5, 0], "fovY": 40},
  "entities": [
    {"name": "lab", "gltf": ")" +
           glb + R"(", "overrides": {"materials": {"Rock": {"phong": {"ks": 0.9}}}}}
  ]
}
)";
    write_text(dir / "scene.json", kLab);
    const ScriptedRun r = scripted(dir, R"([{"op": "select", "entity": "lab/Sphere"},
        {"op": "drag", "widget": "field:/entities/0/overrides/materials/Rock/phong/ks", "dx": 40, "dy": 0},
        {"op": "select", "entity": null}, {"op": "save", "file": "saved.json"}])");
    ASSERT_EQ(r.run.code, 0);
    EXPECT_EQ(r.report["undo_steps"], 1);
    const json saved = json::parse(read_text(dir / "saved.json"));
    json expected = json::parse(kLab);
    EXPECT_TRUE(r.report["selection"].is_null()) << "a null entity clears the selection (no outline)";
    const double ks = saved["entities"][0]["overrides"]["materials"]["Rock"]["phong"]["ks"].get<double>();
    expected["entities"][0]["overrides"]["materials"]["Rock"]["phong"]["ks"] = ks;
    EXPECT_EQ(saved, expected) << "only k_s changed";
    // 40 px at 0.005 a pixel, less the drag threshold, from 0.9.
    EXPECT_GT(ks, 0.9 + 0.1);
    EXPECT_LT(ks, 0.9 + 0.21);
    EXPECT_EQ(differing_pixels(r.viewport, rendered(dir, dir / "saved.json")), 0)
        << "the viewport is not eclat render of the saved file";
}

// A drag on a parameter the file does not give yet (normalScale of the ball's material) adds it
// and stays one undo step: each new value of the drag is built after the previous step came off,
// so it adds the key again (before, the second value was a replace of the key the undo had just
// removed: an error, and the drag split into several steps).
TEST(EditorOverride, ADragOnAnAbsentMaterialKeyAddsItInOneStep) {
    const fs::path dir = work_dir("absent-key-drag");
    fs::copy_file(kScene, dir / "scene.json");
    const std::string original = read_text(dir / "scene.json");
    EditorRun run = editor(dir, "scene.json " + script(dir, R"([{"op": "select", "entity": "left-ball"},
        {"op": "drag", "widget": "field:/materials/left/normalScale", "dx": 40, "dy": 0},
        {"op": "save", "file": "saved.json"}])") +
                                    " --size " + std::to_string(kWidth) + "x" + std::to_string(kHeight) +
                                    " --report report.json --quit");
    ASSERT_EQ(run.code, 0) << run.err;
    const json report = json::parse(read_text(dir / "report.json"));
    EXPECT_EQ(report["undo_steps"], 1) << report.dump(2);
    EXPECT_TRUE(report["errors"].empty()) << report["errors"].dump();
    json saved = json::parse(read_text(dir / "saved.json"));
    const double scale = saved["materials"]["left"]["normalScale"].get<double>();
    EXPECT_GT(scale, 1.0 + 0.1) << "40 px at 0.005 a pixel, less the drag threshold, from the default 1";
    EXPECT_LT(scale, 1.0 + 0.21);
    saved["materials"]["left"].erase("normalScale");
    EXPECT_EQ(saved, json::parse(original)) << "only the key was added";
}
