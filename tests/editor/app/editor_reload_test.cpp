// Live reload in eclat-editor under Xvfb: the editor runs a script that waits for a change on
// disk ("wait"), the test changes a file from outside (as another program would) when the editor
// says it waits, and the screenshot and --report tell what the editor made of it: the new file
// shown as `eclat render` shows it, a bad edit's error with the last good image kept, and the
// user's choice between the disk's version and unsaved edits honoured.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app_test_support.hpp"

using namespace eclat::editor_test;
using nlohmann::json;

namespace {

struct LiveRun {
    EditorRun run;
    eclat::ImageData image;
    json report;
};

// Runs `actions` on dir/scene.json, making `edits` when the editor waits; screenshot and report.
LiveRun live(const fs::path& dir, const std::string& actions, const std::vector<std::function<void()>>& edits) {
    LiveRun r;
    r.run = editor_with_edits(dir,
                              "scene.json " + script(dir, actions) + " --size " + std::to_string(kWidth) + "x" +
                                  std::to_string(kHeight) + " --screenshot shot.png --report report.json --quit",
                              edits);
    EXPECT_EQ(r.run.code, 0) << r.run.err;
    if (r.run.code != 0) return r;
    r.image = eclat::load_image(dir / "shot.png");
    r.report = json::parse(read_text(dir / "report.json"));
    return r;
}

// `eclat render` of `scene` at the viewport's size, into `png`.
Crop rendered(const fs::path& scene, const fs::path& png) {
    const PanelRect& v = kLayout.viewport;
    const std::string command = "'" ECLAT_CLI "' render --no-direct " + quoted(scene) + " --size " + std::to_string(v.size.x) +
                                "x" + std::to_string(v.size.y) + " -o " + quoted(png) + " >/dev/null";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    return crop(eclat::load_image(png), {{0, 0}, v.size});
}

int differing_pixels(const Crop& a, const Crop& b) {
    int n = 0;
    for (int y = 0; y < a.size.y; ++y)
        for (int x = 0; x < a.size.x; ++x) n += !same_pixel(a, b, x, y);
    return n;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

// The scene with right-ball green: what "someone else" writes.
std::string others_edit() {
    return replaced(read_text(kScene), R"("baseColor": [0.2, 0.5, 0.8, 1.0])", R"("baseColor": [0.2, 0.8, 0.3, 1.0])");
}

// Left-ball's k_d lowered: what the script edits.
constexpr const char* kOwnEdit = R"({"op": "replace", "path": "/materials/left/phong/kd", "value": 0.2})";

void solid_png(const fs::path& file, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    std::vector<std::uint8_t> rgba;
    for (int i = 0; i < 16 * 16; ++i) rgba.insert(rgba.end(), {r, g, b, 255});
    eclat::save_image_rgba8(file, 16, 16, rgba);
}

}  // namespace

// Someone else rewrites the scene file while the editor has no unsaved changes: the editor
// reloads it, and the viewport is exactly `eclat render` of the new file.
TEST(EditorReload, ExternalEditOfTheSceneReloadsIt) {
    const fs::path dir = work_dir("reload-scene");
    fs::copy_file(kScene, dir / "scene.json");
    const std::string edited = others_edit();
    const LiveRun r = live(dir, R"([{"op": "wait"}])", {[&] { write_text(dir / "scene.json", edited); }});
    ASSERT_EQ(r.run.code, 0);
    EXPECT_FALSE(r.report["dirty"].get<bool>()) << r.report.dump(2);
    EXPECT_EQ(r.report["errors"], json::array()) << r.report.dump(2);
    const Crop viewport = crop(r.image, kLayout.viewport);
    EXPECT_GT(differing_pixels(baseline_viewport(), viewport), 1000) << "the edit did not show";
    EXPECT_EQ(differing_pixels(rendered(dir / "scene.json", dir / "render.png"), viewport), 0)
        << "the viewport is not eclat render of the edited file";
}

// A texture a material uses is rewritten: the viewport shows the new texture (eclat render of
// the scene with it), not the old one.
TEST(EditorReload, ExternalEditOfATextureReloadsIt) {
    const fs::path dir = work_dir("reload-texture");
    write_text(dir / "scene.json", replaced(read_text(kScene), R"("left": {)", R"("left": {"baseColorTexture": "tex.png", )"));
    solid_png(dir / "tex.png", 250, 250, 250);
    const Crop before = rendered(dir / "scene.json", dir / "before.png");
    const LiveRun r = live(dir, R"([{"op": "wait"}])", {[&] { solid_png(dir / "tex.png", 20, 220, 40); }});
    ASSERT_EQ(r.run.code, 0);
    const Crop viewport = crop(r.image, kLayout.viewport);
    EXPECT_GT(differing_pixels(before, viewport), 1000) << "the new texture did not show";
    EXPECT_EQ(differing_pixels(rendered(dir / "scene.json", dir / "after.png"), viewport), 0)
        << "the viewport is not eclat render with the new texture";
    EXPECT_EQ(r.report["errors"], json::array()) << r.report.dump(2);
}

// A bad external edit — a file that no longer parses, or one that parses but is no valid scene —
// shows its error (file:line:col in the report and red text in the error panel) and the viewport
// keeps the last good image.
TEST(EditorReload, BadExternalEditShowsTheErrorAndKeepsTheLastGoodImage) {
    const std::string clean = read_text(kScene);
    const fs::path base_dir = work_dir("reload-bad-base");
    fs::copy_file(kScene, base_dir / "scene.json");
    const LiveRun base = live(base_dir, "[]", {});
    ASSERT_EQ(base.run.code, 0);
    struct Case {
        std::string name, text, expected;
    };
    const std::vector<Case> cases = {
        {"syntax", clean.substr(0, clean.size() / 2), "scene.json:"},
        {"schema", replaced(clean, R"("kd": 0.9)", R"("kd": "high")"), "kd"},
    };
    for (const Case& c : cases) {
        const fs::path dir = work_dir("reload-bad-" + c.name);
        fs::copy_file(kScene, dir / "scene.json");
        const LiveRun r = live(dir, R"([{"op": "wait"}])", {[&] { write_text(dir / "scene.json", c.text); }});
        ASSERT_EQ(r.run.code, 0) << c.name;
        ASSERT_FALSE(r.report["errors"].empty()) << c.name << "\n" << r.report.dump(2);
        const std::string error = r.report["errors"].back().get<std::string>();
        EXPECT_NE(error.find(c.expected), std::string::npos) << c.name << ": " << error;
        EXPECT_NE(error.find("scene.json:"), std::string::npos) << c.name << ": the error names no file:line:col: " << error;
        EXPECT_EQ(differing_pixels(crop(base.image, kLayout.viewport), crop(r.image, kLayout.viewport)), 0)
            << c.name << ": the last good image was not kept";
        const Crop panel = crop(r.image, kLayout.errors);
        int red = 0;
        for (int y = 0; y < panel.size.y; ++y)
            for (int x = 0; x < panel.size.x; ++x) red += panel.at(x, y)[0] > 180 && panel.at(x, y)[1] < 140;
        EXPECT_GT(red, 30) << c.name << ": no error text in the error panel";
    }
}

// Unsaved edits and a change on disk: the editor asks; clicking "Reload" takes the disk's
// version (nothing unsaved, the viewport as eclat render of the file), clicking "Keep mine" keeps
// the edit and Ctrl+S then writes it over the disk's version without asking again.
TEST(EditorReload, ConflictWithUnsavedEditsHonoursReloadAndKeepMine) {
    const std::string theirs = others_edit();
    {
        const fs::path dir = work_dir("reload-conflict-reload");
        fs::copy_file(kScene, dir / "scene.json");
        const LiveRun r = live(dir, std::string("[") + kOwnEdit + R"(, {"op": "wait"}, {"op": "mouse", "widget": "reload"}])",
                               {[&] { write_text(dir / "scene.json", theirs); }});
        ASSERT_EQ(r.run.code, 0);
        EXPECT_FALSE(r.report["dirty"].get<bool>()) << r.report.dump(2);
        EXPECT_FALSE(r.report["disk_conflict"].get<bool>());
        EXPECT_EQ(r.report["undo_steps"], 0) << "a reload starts a new history";
        EXPECT_EQ(read_text(dir / "scene.json"), theirs);
        EXPECT_EQ(differing_pixels(rendered(dir / "scene.json", dir / "render.png"), crop(r.image, kLayout.viewport)), 0)
            << "the viewport is not the disk's version";
    }
    {
        const fs::path dir = work_dir("reload-conflict-keep");
        fs::copy_file(kScene, dir / "scene.json");
        const LiveRun r =
            live(dir,
                 std::string("[") + kOwnEdit +
                     R"(, {"op": "wait"}, {"op": "mouse", "widget": "keep-mine"}, {"op": "key", "key": "S", "mods": ["ctrl"]}])",
                 {[&] { write_text(dir / "scene.json", theirs); }});
        ASSERT_EQ(r.run.code, 0);
        EXPECT_FALSE(r.report["dirty"].get<bool>()) << "Ctrl+S after keep mine did not save\n" << r.report.dump(2);
        EXPECT_FALSE(r.report["disk_conflict"].get<bool>());
        const std::string mine = replaced(read_text(kScene), R"("kd": 0.9)", R"("kd": 0.2)");
        EXPECT_EQ(read_text(dir / "scene.json"), mine) << "the file is not the editor's version";
        bool asked = false;
        for (const auto& e : r.report["errors"]) asked |= e.get<std::string>().find("changed on disk") != std::string::npos;
        EXPECT_TRUE(asked) << "the conflict was never shown\n" << r.report.dump(2);
        EXPECT_EQ(differing_pixels(rendered(dir / "scene.json", dir / "render.png"), crop(r.image, kLayout.viewport)), 0);
    }
}
