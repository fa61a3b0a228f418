// eclat-editor end to end under Xvfb: scripted runs through the command layer, whole-window
// screenshots read back and cut into the panels of editor/app/layout.hpp (the editor's own
// layout function), saves, and the exit codes of bad scripts and bad command lines.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "app_test_support.hpp"

using namespace eclat::editor_test;

// The panels are drawn and the viewport is the engine's own image: the viewport's pixels equal
// `eclat render` of the scene at the viewport's size, and the hierarchy shows text (the entity
// names) where the panel is otherwise its flat background.
TEST(EditorApp, ScreenshotHasPanelsAndTheSceneInTheViewport) {
    const fs::path dir = work_dir("panels");
    eclat::ImageData image = shot(dir, kScene, "");
    const Crop viewport = crop(image, kLayout.viewport);
    const PanelRect& v = kLayout.viewport;
    const std::string size = std::to_string(v.size.x) + "x" + std::to_string(v.size.y);
    const std::string render = "'" ECLAT_CLI "' render --no-direct " + quoted(kScene) + " --size " + size + " -o " +
                               quoted(dir / "render.png") + " >/dev/null";
    ASSERT_EQ(std::system(render.c_str()), 0);
    eclat::ImageData reference = eclat::load_image(dir / "render.png");
    ASSERT_EQ(reference.width, v.size.x);
    ASSERT_EQ(reference.height, v.size.y);
    int differing = 0;
    for (int y = 0; y < v.size.y; ++y)
        for (int x = 0; x < v.size.x; ++x)
            for (int k = 0; k < 3; ++k)
                differing += viewport.at(x, y)[k] != reference.pixels[(static_cast<std::size_t>(y) * v.size.x + x) * 4 + k];
    EXPECT_EQ(differing, 0) << "the viewport is not the scene as eclat render draws it";

    // Three entities: three rows of bright text below the file name; the rest is background.
    const Crop hierarchy = crop(image, kLayout.hierarchy);
    int text_rows = 0;
    for (int y = 0; y < hierarchy.size.y; ++y) {
        int bright = 0;
        for (int x = 0; x < hierarchy.size.x; ++x) bright += hierarchy.luminance(x, y) > 160;
        text_rows += bright > 3;
    }
    EXPECT_GT(text_rows, 3 * 6) << "the hierarchy should list left-ball, right-ball and lamp";
    const Crop inspector = crop(image, kLayout.inspector);
    int bright = 0;
    for (int y = 0; y < inspector.size.y; ++y)
        for (int x = 0; x < inspector.size.x; ++x) bright += inspector.luminance(x, y) > 160;
    EXPECT_GT(bright, 50) << "the inspector should show the scene's camera and ambient headers";
}

// select draws the outline: pixels change around the selected ball only; its centre and the
// other ball stay exactly as they were.
TEST(EditorApp, SelectOutlinesTheEntityInTheViewport) {
    const Crop& before = baseline_viewport();
    const Crop after = crop(shot(work_dir("select"), kScene, R"([{"op": "select", "entity": "left-ball"}])"), kLayout.viewport);
    int changed_left = 0, changed_right = 0;
    for (int y = 0; y < before.size.y; ++y)
        for (int x = 0; x < before.size.x; ++x)
            if (!same_pixel(before, after, x, y)) ++(x < before.size.x / 2 ? changed_left : changed_right);
    EXPECT_GT(changed_left, 100) << "no outline around left-ball";
    EXPECT_EQ(changed_right, 0) << "the outline reached the other ball";
    const glm::ivec2 c = ball_centre(true);
    EXPECT_TRUE(same_pixel(before, after, c.x, c.y)) << "the outline covered the ball's inside";
}

// A material change shows where that material is, and nowhere else.
TEST(EditorApp, MaterialChangeIsVisibleWhereTheMaterialIs) {
    const Crop& before = baseline_viewport();
    const Crop after = crop(shot(work_dir("material"), kScene,
                                 R"([{"op": "replace", "path": "/materials/left/phong/kd", "value": 0.2}])"),
                            kLayout.viewport);
    const glm::ivec2 c = ball_centre(true);
    EXPECT_LT(after.luminance(c.x, c.y) + 20, before.luminance(c.x, c.y)) << "k_d 0.9 → 0.2 should darken left-ball";
    int changed_right = 0;
    for (int y = 0; y < before.size.y; ++y)
        for (int x = before.size.x / 2; x < before.size.x; ++x) changed_right += !same_pixel(before, after, x, y);
    EXPECT_EQ(changed_right, 0) << "right-ball has its own material";
}

// Undo after an edit gives back the same image; the world follows the inverse patch.
TEST(EditorApp, UndoRestoresTheImage) {
    const Crop& before = baseline_viewport();
    const Crop after = crop(shot(work_dir("undo"), kScene,
                                 R"([{"op": "replace", "path": "/materials/left/phong/kd", "value": 0.2}, {"op": "undo"}])"),
                            kLayout.viewport);
    ASSERT_EQ(before.rgba.size(), after.rgba.size());
    EXPECT_TRUE(before.rgba == after.rgba);
}

// One replace, saved: the file differs from the original in exactly one line, that value's.
TEST(EditorApp, SaveAfterOneReplaceIsAOneLineDiff) {
    const fs::path dir = work_dir("save");
    fs::copy_file(kScene, dir / "scene.json");
    EditorRun r = editor(dir,
                         "scene.json " +
                             script(dir,
                                    R"([{"op": "replace", "path": "/materials/right/phong/ks", "value": 0.05}, {"op": "save"},
                                            {"op": "save", "file": "copy.json"}])") +
                             " --quit");
    ASSERT_EQ(r.code, 0) << r.err;
    auto lines = [](const std::string& text) {
        std::vector<std::string> out;
        std::stringstream s(text);
        for (std::string line; std::getline(s, line);) out.push_back(line);
        return out;
    };
    const auto old_lines = lines(read_text(kScene));
    const auto new_lines = lines(read_text(dir / "scene.json"));
    ASSERT_EQ(old_lines.size(), new_lines.size());
    std::vector<std::size_t> differing;
    for (std::size_t i = 0; i < old_lines.size(); ++i)
        if (old_lines[i] != new_lines[i]) differing.push_back(i);
    ASSERT_EQ(differing.size(), 1u);
    EXPECT_NE(new_lines[differing[0]].find("\"ks\": 0.05"), std::string::npos) << new_lines[differing[0]];
    EXPECT_EQ(read_text(dir / "copy.json"), read_text(dir / "scene.json")) << "save with a file writes the same text there";
}

// Bad scripts: exit 2 before or while running, the message naming the command's index and
// pointer (and where in actions.json), and nothing saved.
TEST(EditorApp, BadScriptsExitTwoWithIndexAndPointer) {
    struct Case {
        const char* actions;
        std::vector<std::string> expected;
    };
    const std::vector<Case> cases = {
        {R"([{"op": "select", "entity": "left-ball"}, {"op": "frobnicate"}])", {"actions.json:1:", "/1/op", "frobnicate"}},
        {R"([{"op": "replace", "path": "/materials/nope/phong/kd", "value": 1}, {"op": "save"}])",
         {"/0/path", "/materials/nope"}},
        {R"([{"op": "frames", "count": 1}, {"op": "select", "entity": "ghost"}])", {"/1", "ghost"}},
        {R"([{"op": "view", "mode": "nromal"}])", {"/0", "nromal", "normal"}},
        {R"([{"op": "replace", "path": "/materials/left/phong/kd", "value": "high"}, {"op": "save"}])",
         {"/0", "no longer loads", "kd"}},
    };
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const fs::path dir = work_dir("bad-script-" + std::to_string(i));
        fs::copy_file(kScene, dir / "scene.json");
        EditorRun r = editor(dir, "scene.json " + script(dir, cases[i].actions) + " --quit");
        EXPECT_EQ(r.code, 2) << cases[i].actions << "\n" << r.err;
        for (const std::string& text : cases[i].expected)
            EXPECT_NE(r.err.find(text), std::string::npos) << "case " << i << ": '" << text << "' not in: " << r.err;
        EXPECT_EQ(read_text(dir / "scene.json"), read_text(kScene)) << "case " << i << " changed the file";
    }
}

// --quit alone exits 0 after one frame; bad command lines exit 2 with a message.
TEST(EditorApp, QuitExitsZeroAndBadCommandLinesTwo) {
    const fs::path dir = work_dir("cli");
    EXPECT_EQ(editor(dir, quoted(kScene) + " --quit").code, 0);
    EditorRun no_file = editor(dir, "missing.json --quit");
    EXPECT_EQ(no_file.code, 2);
    EXPECT_NE(no_file.err.find("missing.json"), std::string::npos) << no_file.err;
    EXPECT_EQ(editor(dir, quoted(kScene) + " --size 0x0 --quit").code, 2);
    EXPECT_EQ(editor(dir, quoted(kScene) + " --frobnicate --quit").code, 2);
    EditorRun bad_view = editor(dir, quoted(kScene) + " --view nromal --quit");
    EXPECT_EQ(bad_view.code, 2);
    EXPECT_NE(bad_view.err.find("nromal"), std::string::npos) << bad_view.err;
    EXPECT_EQ(editor(dir, quoted(kScene) + " --script missing-actions.json --quit").code, 2);
}
