// eclat-editor's world updated in place (issue 13 item 1), end to end under Xvfb: a random
// script of cheap edits with undos and redos is applied in place (the report counts no rebuild)
// and the viewport then equals `eclat render` of the file the script saved; edits that are not
// cheap still rebuild; a bad value exits 2 with its pointer as before.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

#include "app_test_support.hpp"
#include "cheap_edits.hpp"

using namespace eclat::editor_test;

namespace {

const fs::path kIncremental = kSource / "tests/data/editor/incremental.json";

// `eclat render --no-direct` of `scene` at the viewport's size (the editor draws through the
// full graph too), into `png`.
eclat::ImageData render_viewport_size(const fs::path& scene, const fs::path& png) {
    const PanelRect& v = kLayout.viewport;
    const std::string render = "'" ECLAT_CLI "' render --no-direct " + quoted(scene) + " --size " + std::to_string(v.size.x) +
                               "x" + std::to_string(v.size.y) + " -o " + quoted(png) + " >/dev/null";
    EXPECT_EQ(std::system(render.c_str()), 0) << render;
    return eclat::load_image(png);
}

// Channels (RGB) of `viewport` that differ from `reference` by more than `tolerance`.
int differing(const Crop& viewport, const eclat::ImageData& reference, int tolerance) {
    int n = 0;
    for (int y = 0; y < viewport.size.y; ++y)
        for (int x = 0; x < viewport.size.x; ++x)
            for (int k = 0; k < 3; ++k)
                n += std::abs(int(viewport.at(x, y)[k]) -
                              int(reference.pixels[(static_cast<std::size_t>(y) * viewport.size.x + x) * 4 + k])) > tolerance;
    return n;
}

nlohmann::json report(const fs::path& dir) { return nlohmann::json::parse(read_text(dir / "report.json")); }

std::string run_args(const std::string& script_args) {
    return "scene.json " + script_args + " --size " + std::to_string(kWidth) + "x" + std::to_string(kHeight) +
           " --screenshot shot.png --report report.json --quit";
}

}  // namespace

TEST(EditorIncremental, RandomCheapEditsDrawWhatEclatRenderDrawsOfTheSavedFile) {
    const fs::path dir = work_dir("incremental-random");
    fs::copy_file(kIncremental, dir / "scene.json");
    const eclat::edit_test::Doc original = eclat::edit_test::Doc::parse(read_text(kIncremental));
    eclat::edit_test::CheapEdits edits(original, 7);
    nlohmann::ordered_json steps = nlohmann::ordered_json::array();
    int undo_depth = 0, redo_depth = 0, patches = 0;
    for (int i = 0; i < 40; ++i) {
        const std::size_t choice = edits.below(10);
        if (choice < 2 && undo_depth > 0) {
            steps.push_back({{"op", "undo"}});
            --undo_depth, ++redo_depth;
        } else if (choice < 5 && redo_depth > 0) {
            steps.push_back({{"op", "redo"}});
            ++undo_depth, --redo_depth;
        } else {
            steps.push_back(edits.edit(original, false));
            ++undo_depth, redo_depth = 0;
        }
        ++patches;
    }
    steps.push_back({{"op", "save"}});
    EditorRun r = editor(dir, run_args(script(dir, steps.dump(1))));
    ASSERT_EQ(r.code, 0) << r.err;

    const nlohmann::json rep = report(dir);
    EXPECT_EQ(rep["incremental"]["count"], patches) << "every edit, undo and redo is updated in place";
    EXPECT_EQ(rep["rebuilds"]["count"], 0) << "no edit of the script rebuilds the world";
    EXPECT_EQ(rep["world_error"], "");

    const Crop viewport = crop(eclat::load_image(dir / "shot.png"), kLayout.viewport);
    const eclat::ImageData saved = render_viewport_size(dir / "scene.json", dir / "saved.png");
    ASSERT_EQ(saved.width, viewport.size.x);
    EXPECT_EQ(differing(viewport, saved, 0), 0) << "the viewport is not eclat render of the saved file";
    const eclat::ImageData before = render_viewport_size(kIncremental, dir / "original.png");
    EXPECT_GT(differing(viewport, before, 8), 1000) << "the edits should change the image";
}

// Adding an entity and changing the includes are no pieces: they rebuild; a material value after
// them is patched in place again, and the viewport still equals eclat render of the saved file.
TEST(EditorIncremental, EditsThatAreNotCheapRebuild) {
    const fs::path dir = work_dir("incremental-structural");
    fs::copy_file(kIncremental, dir / "scene.json");
    write_text(
        dir / "part.json",
        R"({"entities": [{"name": "pillar", "mesh": {"shape": "cube", "size": 0.5}, "transform": {"translation": [-0.3, 0.25, 1.6]}}]})");
    write_text(
        dir / "part2.json",
        R"({"entities": [{"name": "pillar", "mesh": {"shape": "cube", "size": 0.3}, "transform": {"translation": [1.6, 0.15, -0.5]}}]})");
    const std::string actions = R"([
      {"op": "add", "path": "/entities/-", "value": {"name": "pebble", "mesh": {"shape": "uvsphere", "radius": 0.2}, "material": "lacquer",
                                                  "transform": {"translation": [0.2, 0.2, 1.4]}}},
      {"op": "add", "path": "/include", "value": ["part.json"]},
      {"op": "replace", "path": "/include/0", "value": "part2.json"},
      {"op": "replace", "path": "/materials/lacquer/phong/kd", "value": 0.3},
      {"op": "undo"},
      {"op": "redo"},
      {"op": "save"}
    ])";
    EditorRun r = editor(dir, run_args(script(dir, actions)));
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json rep = report(dir);
    EXPECT_EQ(rep["rebuilds"]["count"], 3) << "the new entity and both include edits rebuild";
    EXPECT_EQ(rep["incremental"]["count"], 3) << "the material value, its undo and its redo do not";
    const Crop viewport = crop(eclat::load_image(dir / "shot.png"), kLayout.viewport);
    EXPECT_EQ(differing(viewport, render_viewport_size(dir / "scene.json", dir / "saved.png"), 0), 0);
}

// A value of the wrong type is refused as before: exit 2 naming the command and the pointer.
TEST(EditorIncremental, BadValueExitsTwoWithItsPointer) {
    const fs::path dir = work_dir("incremental-bad");
    fs::copy_file(kIncremental, dir / "scene.json");
    const std::string actions = R"([
      {"op": "replace", "path": "/materials/jade/phong/ks", "value": 0.2},
      {"op": "replace", "path": "/materials/jade/phong/kd", "value": "shiny"}
    ])";
    EditorRun r = editor(dir, run_args(script(dir, actions)));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("/1"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("the scene no longer loads after this command"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("/materials/jade/phong/kd"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("expected a number"), std::string::npos) << r.err;
}
