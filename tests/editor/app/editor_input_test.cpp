// eclat-editor driven by real input under Xvfb: the script's mouse, drag and key ops are X events
// made by the server's XTEST extension (editor/app/x11_input.hpp), so they reach the editor
// through GLFW and Dear ImGui's callbacks like a person's hand. Each test checks what the user
// would see (the screenshot cut into panels), what the editor reports (--report JSON) and what
// it writes (the scene file).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app_test_support.hpp"

using namespace eclat::editor_test;
using nlohmann::json;

namespace {

struct ScriptedRun {
    EditorRun run;
    eclat::ImageData image;
    json report;
};

// Runs `actions` on `scene` (in `dir`), with a screenshot and a report after the last command.
ScriptedRun scripted(const fs::path& dir, const std::string& scene, const std::string& actions) {
    ScriptedRun r;
    r.run = editor(dir, scene + " " + script(dir, actions) + " --size " + std::to_string(kWidth) + "x" + std::to_string(kHeight) +
                            " --screenshot shot.png --report report.json --quit");
    EXPECT_EQ(r.run.code, 0) << r.run.err;
    if (r.run.code != 0) return r;
    r.image = eclat::load_image(dir / "shot.png");
    r.report = json::parse(read_text(dir / "report.json"));
    return r;
}

std::string copy_scene(const fs::path& dir) {
    fs::copy_file(kScene, dir / "scene.json");
    return "scene.json";
}

int differing_pixels(const Crop& a, const Crop& b) {
    int n = 0;
    for (int y = 0; y < a.size.y; ++y)
        for (int x = 0; x < a.size.x; ++x) n += !same_pixel(a, b, x, y);
    return n;
}

// The viewport as `eclat render` draws `scene` at the viewport's size (with `extra` options).
Crop rendered(const fs::path& dir, const fs::path& scene, const std::string& extra = "") {
    const PanelRect& v = kLayout.viewport;
    const std::string size = std::to_string(v.size.x) + "x" + std::to_string(v.size.y);
    const fs::path out = dir / "render.png";
    const std::string command = "cd '" + dir.string() + "' && '" ECLAT_CLI "' render --no-direct " + quoted(scene) + " --size " +
                                size + " " + extra + " -o " + quoted(out) + " >/dev/null";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    eclat::ImageData image = eclat::load_image(out);
    return crop(image, {{0, 0}, v.size});
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream s(text);
    for (std::string line; std::getline(s, line);) out.push_back(line);
    return out;
}

// The lines of `after` that differ from `before` (same line count required).
std::vector<std::string> changed_lines(const std::string& before, const std::string& after) {
    const auto a = lines_of(before), b = lines_of(after);
    EXPECT_EQ(a.size(), b.size());
    std::vector<std::string> out;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
        if (a[i] != b[i]) out.push_back(b[i]);
    return out;
}

std::string click_at(glm::ivec2 p) {
    return R"({"op": "mouse", "action": "click", "panel": "viewport", "x": )" + std::to_string(p.x) + R"(, "y": )" +
           std::to_string(p.y) + "}";
}

}  // namespace

// A click on the left ball's projected centre selects left-ball: the report names it, the
// hierarchy highlights a row (pixels change there) and the viewport shows the outline around
// that ball only. A click on the background then clears the selection and the outline.
TEST(EditorInput, ClickOnABallSelectsItAndOnTheBackgroundClears) {
    const fs::path dir = work_dir("input-pick");
    const std::string scene = quoted(kScene);
    const ScriptedRun base = scripted(work_dir("input-pick-base"), scene, "[]");
    ASSERT_EQ(base.run.code, 0);
    EXPECT_TRUE(base.report["selection"].is_null());

    const ScriptedRun picked = scripted(dir, scene, "[" + click_at(ball_centre(true)) + "]");
    ASSERT_EQ(picked.run.code, 0);
    ASSERT_TRUE(picked.report["selection"].is_object()) << picked.report.dump(2);
    EXPECT_EQ(picked.report["selection"]["name"], "left-ball");
    EXPECT_EQ(picked.report["selection"]["pointer"], "/entities/0");
    EXPECT_FALSE(picked.report["dirty"].get<bool>()) << "a click is not an edit";
    const Crop before = crop(base.image, kLayout.viewport), after = crop(picked.image, kLayout.viewport);
    int left = 0, right = 0;
    for (int y = 0; y < before.size.y; ++y)
        for (int x = 0; x < before.size.x; ++x)
            if (!same_pixel(before, after, x, y)) ++(x < before.size.x / 2 ? left : right);
    EXPECT_GT(left, 100) << "no outline around left-ball";
    EXPECT_EQ(right, 0) << "the outline reached right-ball";
    EXPECT_GT(differing_pixels(crop(base.image, kLayout.hierarchy), crop(picked.image, kLayout.hierarchy)), 200)
        << "the hierarchy row of left-ball is not highlighted";

    const ScriptedRun cleared = scripted(work_dir("input-pick-clear"), scene,
                                         "[" + click_at(ball_centre(true)) + ", " + click_at({8, 8}) + "]");
    ASSERT_EQ(cleared.run.code, 0);
    EXPECT_TRUE(cleared.report["selection"].is_null()) << cleared.report.dump(2);
    EXPECT_EQ(differing_pixels(before, crop(cleared.image, kLayout.viewport)), 0) << "the outline stayed";
    EXPECT_EQ(differing_pixels(crop(base.image, kLayout.hierarchy), crop(cleared.image, kLayout.hierarchy)), 0)
        << "the hierarchy still highlights a row";
}

// Ctrl+Z undoes (the image is the unedited scene's again, nothing left to undo), Ctrl+Shift+Z
// and Ctrl+Y redo (one step back on the undo stack, the edit visible again).
TEST(EditorInput, CtrlZUndoesAndCtrlShiftZOrCtrlYRedoes) {
    const std::string edit = R"({"op": "replace", "path": "/materials/left/phong/kd", "value": 0.2})";
    const std::string ctrl_z = R"({"op": "key", "key": "Z", "mods": ["ctrl"]})";
    const ScriptedRun edited = scripted(work_dir("input-keys-edited"), quoted(kScene), "[" + edit + "]");
    const ScriptedRun undone = scripted(work_dir("input-keys-undo"), quoted(kScene), "[" + edit + ", " + ctrl_z + "]");
    ASSERT_EQ(undone.run.code, 0);
    EXPECT_EQ(undone.report["undo_steps"], 0) << undone.report.dump(2);
    EXPECT_TRUE(undone.report["can_redo"].get<bool>());
    EXPECT_FALSE(undone.report["dirty"].get<bool>());
    EXPECT_EQ(differing_pixels(baseline_viewport(), crop(undone.image, kLayout.viewport)), 0);

    for (const std::string redo :
         {R"({"op": "key", "key": "Z", "mods": ["ctrl", "shift"]})", R"({"op": "key", "key": "Y", "mods": ["ctrl"]})"}) {
        const ScriptedRun redone = scripted(work_dir("input-keys-redo"), quoted(kScene),
                                            "[" + edit + ", " + ctrl_z + ", " + redo + "]");
        ASSERT_EQ(redone.run.code, 0);
        EXPECT_EQ(redone.report["undo_steps"], 1) << redo << "\n" << redone.report.dump(2);
        EXPECT_FALSE(redone.report["can_redo"].get<bool>()) << redo;
        EXPECT_TRUE(redone.report["dirty"].get<bool>()) << redo;
        EXPECT_EQ(differing_pixels(crop(edited.image, kLayout.viewport), crop(redone.image, kLayout.viewport)), 0) << redo;
    }
    // Without Ctrl, Z is no shortcut: the edit stays.
    const ScriptedRun plain = scripted(work_dir("input-keys-plain"), quoted(kScene),
                                       "[" + edit + R"(, {"op": "key", "key": "Z"}])");
    EXPECT_EQ(plain.report["undo_steps"], 1);
}

// Ctrl+S after one edit writes the scene file: a one-line diff, and nothing unsaved remains.
TEST(EditorInput, CtrlSWritesTheFileAsAOneLineDiff) {
    const fs::path dir = work_dir("input-save");
    const std::string scene = copy_scene(dir);
    const ScriptedRun r = scripted(dir, scene, R"([{"op": "replace", "path": "/materials/right/phong/ks", "value": 0.05},
                                                   {"op": "key", "key": "S", "mods": ["ctrl"]}])");
    ASSERT_EQ(r.run.code, 0);
    EXPECT_FALSE(r.report["dirty"].get<bool>()) << r.report.dump(2);
    const auto changed = changed_lines(read_text(kScene), read_text(dir / "scene.json"));
    ASSERT_EQ(changed.size(), 1u);
    EXPECT_NE(changed[0].find("\"ks\": 0.05"), std::string::npos) << changed[0];
}

// A left drag across the viewport's background orbits: the camera moves at the same distance
// (Ctrl+S after it saves and does not fly back with S), the image changes, nothing is selected
// and the scene file is untouched (a camera move is not an edit).
TEST(EditorInput, ViewportDragOrbitsWithoutEditingTheFile) {
    const fs::path dir = work_dir("input-orbit");
    const std::string scene = copy_scene(dir);
    const ScriptedRun r = scripted(
        dir, scene,
        R"([{"op": "drag", "panel": "viewport", "x": 40, "y": 40, "dx": 120, "dy": 30}, {"op": "key", "key": "S", "mods": ["ctrl"]}])");
    ASSERT_EQ(r.run.code, 0);
    EXPECT_TRUE(r.report["camera"]["moved"].get<bool>()) << r.report.dump(2);
    const json& p = r.report["camera"]["position"];
    EXPECT_GT(std::abs(p[0].get<double>()) + std::abs(p[1].get<double>()), 0.1) << "the eye did not leave the z axis";
    EXPECT_NEAR(std::hypot(p[0].get<double>(), p[1].get<double>(), p[2].get<double>()), 4.5, 1e-3)
        << "an orbit keeps the distance to the target";
    EXPECT_TRUE(r.report["selection"].is_null()) << "a drag is not a click";
    EXPECT_GT(differing_pixels(baseline_viewport(), crop(r.image, kLayout.viewport)), 1000);
    EXPECT_EQ(read_text(dir / "scene.json"), read_text(kScene)) << "orbiting changed the scene file";
}

// A drag to the left on the inspector's k_d field of the selected ball's material lowers k_d
// through the command layer: one undo step, and after Ctrl+S the file differs in that line only.
TEST(EditorInput, InspectorDragChangesAValueThroughTheCommandLayer) {
    const fs::path dir = work_dir("input-inspector");
    const std::string scene = copy_scene(dir);
    const ScriptedRun r = scripted(dir, scene, R"([{"op": "select", "entity": "left-ball"},
        {"op": "drag", "widget": "field:/materials/left/phong/kd", "dx": -60, "dy": 0},
        {"op": "key", "key": "S", "mods": ["ctrl"]}])");
    ASSERT_EQ(r.run.code, 0) << r.run.err;
    EXPECT_EQ(r.report["undo_steps"], 1) << "a drag is one undo step\n" << r.report.dump(2);
    const auto changed = changed_lines(read_text(kScene), read_text(dir / "scene.json"));
    ASSERT_EQ(changed.size(), 1u);
    const std::size_t at = changed[0].find("\"kd\": ");
    ASSERT_NE(at, std::string::npos) << changed[0];
    const double kd = std::stod(changed[0].substr(at + 6));
    EXPECT_LT(kd, 0.85) << changed[0];
    EXPECT_GT(kd, 0.4) << "60 px at 0.005 a pixel, less the drag threshold: " << changed[0];
    EXPECT_NE(changed[0].find("\"ks\": 0.3"), std::string::npos) << "the line's other values stay: " << changed[0];
}

// The pass-graph panel's switch for the tone-map pass turns it off: the viewport is then what
// `eclat render --pass tonemap=off` draws, which differs from the scene with it on.
TEST(EditorInput, PassSwitchTurnsAPassOffAsThePassOptionDoes) {
    const fs::path dir = work_dir("input-pass");
    const ScriptedRun r = scripted(dir, quoted(kScene), R"([{"op": "mouse", "widget": "pass:tonemap"}])");
    ASSERT_EQ(r.run.code, 0) << r.run.err;
    ASSERT_EQ(r.report["passes_off"], json::array({"tonemap"})) << r.report.dump(2);
    const Crop viewport = crop(r.image, kLayout.viewport);
    EXPECT_GT(differing_pixels(baseline_viewport(), viewport), 1000) << "switching tonemap off changed nothing";
    EXPECT_EQ(differing_pixels(rendered(dir, kScene, "--pass tonemap=off"), viewport), 0)
        << "the viewport is not eclat render --pass tonemap=off";
}

// "place" on a .glb in the asset list adds an entity placing it (relative path, a new name);
// Ctrl+Z removes it again, the document byte for byte as it was.
TEST(EditorInput, PlacingAGlbFromTheAssetListAddsAnEntityAndUndoRemovesIt) {
    const fs::path dir = work_dir("input-place");
    fs::create_directories(dir / "scenes");
    fs::create_directories(dir / "assets");
    fs::copy_file(kScene, dir / "scenes/scene.json");
    // point.glb names its textures next to it.
    fs::copy_file(kSource / "assets/blender/point.glb", dir / "assets/lamp.glb");
    for (const char* png : {"ao.png", "height.png"}) fs::copy_file(kSource / "assets/blender" / png, dir / "assets" / png);
    const ScriptedRun r = scripted(dir, "scenes/scene.json", R"([{"op": "mouse", "widget": "place:assets/lamp.glb"},
        {"op": "save", "file": "placed.json"}, {"op": "key", "key": "Z", "mods": ["ctrl"]}, {"op": "save", "file": "undone.json"}])");
    ASSERT_EQ(r.run.code, 0) << r.run.err;
    const json placed = json::parse(read_text(dir / "placed.json"));
    const json original = json::parse(read_text(kScene));
    ASSERT_EQ(placed["entities"].size(), original["entities"].size() + 1);
    EXPECT_EQ(placed["entities"].back()["gltf"], "../assets/lamp.glb") << placed["entities"].back().dump();
    EXPECT_EQ(placed["entities"].back()["name"], "lamp-2") << "'lamp' is taken by the light";
    EXPECT_EQ(read_text(dir / "undone.json"), read_text(kScene)) << "undo did not restore the document byte for byte";
    EXPECT_EQ(r.report["undo_steps"], 0);
    EXPECT_EQ(read_text(dir / "scenes/scene.json"), read_text(kScene)) << "nothing saved the scene's own file";
}

// Input ops name what they point at; a widget that is not on screen is an error naming the
// command and listing the widgets there are.
TEST(EditorInput, UnknownWidgetExitsTwoNamingTheCommand) {
    const fs::path dir = work_dir("input-bad");
    const std::string scene = copy_scene(dir);
    EditorRun r = editor(dir, scene + " " + script(dir, R"([{"op": "mouse", "widget": "pass:tonemapp"}])") + " --quit");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("/0"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("pass:tonemapp"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("pass:tonemap'"), std::string::npos) << "no did-you-mean: " << r.err;
    EditorRun bad_key = editor(dir, scene + " " + script(dir, R"([{"op": "key", "key": "Ctrl"}])") + " --quit");
    EXPECT_EQ(bad_key.code, 2);
    EXPECT_NE(bad_key.err.find("actions.json:1:"), std::string::npos) << bad_key.err;
    EXPECT_NE(bad_key.err.find("/0/key"), std::string::npos) << bad_key.err;
}
