#pragma once
// What the window.editor_* tests share: running eclat-editor in a fresh Xvfb display (in the
// foreground, or in the background while the test edits files), reading its screenshot and
// cutting it into the panels of editor/app/layout.hpp (the editor's own layout function).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "assets/image.hpp"
#include "layout.hpp"

namespace eclat::editor_test {

namespace fs = std::filesystem;
using eclat::editor::PanelRect;

constexpr int kWidth = 1024, kHeight = 640;
inline const fs::path kSource = ECLAT_SOURCE_DIR;
inline const fs::path kScene = kSource / "tests/data/editor/two_spheres.json";

struct EditorRun {
    int code = -1;
    std::string out, err;
};

inline std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

inline fs::path work_dir(const std::string& name) {
    fs::path dir = fs::path(ECLAT_TEST_OUT) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

inline void write_text(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// Runs the editor in `dir` (its working directory) in a fresh Xvfb display.
inline EditorRun editor(const fs::path& dir, const std::string& args) {
    const std::string command = "cd '" + dir.string() + "' && TMPDIR='" + dir.string() +
                                "' xvfb-run -a -s '-screen 0 1280x800x24' '" ECLAT_EDITOR "' " + args + " >'" +
                                (dir / "stdout").string() + "' 2>'" + (dir / "stderr").string() + "'";
    const int status = std::system(command.c_str());
    EditorRun r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_text(dir / "stdout");
    r.err = read_text(dir / "stderr");
    return r;
}

// Runs the editor in `dir` in the background and, each time it says it waits for a change on
// disk (a script's "wait"), makes the next of `edits` — an edit from outside the editor.
inline EditorRun editor_with_edits(const fs::path& dir, const std::string& args,
                                   const std::vector<std::function<void()>>& edits) {
    const std::string command = "cd '" + dir.string() + "' && TMPDIR='" + dir.string() +
                                "' xvfb-run -a -s '-screen 0 1280x800x24' '" ECLAT_EDITOR "' " + args + " 2>'" +
                                (dir / "stderr").string() + "'";
    EditorRun r;
    FILE* out = popen(command.c_str(), "r");
    if (!out) return r;
    std::size_t next = 0;
    char line[4096];
    while (std::fgets(line, sizeof line, out)) {
        r.out += line;
        if (std::string(line).find("waiting for a change on disk") != std::string::npos && next < edits.size()) edits[next++]();
    }
    const int status = pclose(out);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.err = read_text(dir / "stderr");
    return r;
}

inline std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// A script file in `dir`; returns the --script arguments for it.
inline std::string script(const fs::path& dir, const std::string& json) {
    write_text(dir / "actions.json", json);
    return "--script actions.json";
}

// The window screenshot of a scripted run of `scene`.
inline eclat::ImageData shot(const fs::path& dir, const fs::path& scene, const std::string& actions) {
    const std::string args = quoted(scene) + " " + (actions.empty() ? "" : script(dir, actions)) + " --size " +
                             std::to_string(kWidth) + "x" + std::to_string(kHeight) + " --screenshot shot.png --quit";
    EditorRun r = editor(dir, args);
    EXPECT_EQ(r.code, 0) << r.err;
    eclat::ImageData image = eclat::load_image(dir / "shot.png");
    EXPECT_EQ(image.width, kWidth);
    EXPECT_EQ(image.height, kHeight);
    return image;
}

// RGBA8 pixels of `rect` in `image`, top row first.
struct Crop {
    glm::ivec2 size{0};
    std::vector<std::uint8_t> rgba;
    const std::uint8_t* at(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * size.x + x) * 4]; }
    int luminance(int x, int y) const {
        const std::uint8_t* p = at(x, y);
        return (p[0] * 2 + p[1] * 5 + p[2]) / 8;
    }
};

inline Crop crop(const eclat::ImageData& image, const PanelRect& r) {
    Crop c;
    c.size = r.size;
    for (int y = r.pos.y; y < r.pos.y + r.size.y; ++y)
        for (int x = r.pos.x; x < r.pos.x + r.size.x; ++x)
            for (int k = 0; k < 4; ++k) c.rgba.push_back(image.pixels[(static_cast<std::size_t>(y) * image.width + x) * 4 + k]);
    return c;
}

inline bool same_pixel(const Crop& a, const Crop& b, int x, int y) { return std::equal(a.at(x, y), a.at(x, y) + 3, b.at(x, y)); }

inline const eclat::editor::Layout kLayout = eclat::editor::editor_layout({kWidth, kHeight});

// The viewport of the unedited scene, shared by the tests that compare against it. Its folder
// is named after the test: ctest runs each test in its own process, in parallel, and a shared
// folder would be emptied by one while another reads its screenshot.
inline const Crop& baseline_viewport() {
    static const Crop viewport = crop(
        shot(work_dir(std::string("baseline-") + ::testing::UnitTest::GetInstance()->current_test_info()->name()), kScene, ""),
        kLayout.viewport);
    return viewport;
}

// The sphere centres in viewport pixels: the camera looks down -Z at the origin, the balls sit
// at x = ±0.9, so each centre is a quarter of the way in from its side (fovY 40 at distance 4.5).
inline glm::ivec2 ball_centre(bool left) {
    const glm::ivec2 size = kLayout.viewport.size;
    const double half_height = 4.5 * std::tan(20.0 * 3.14159265358979 / 180.0);
    const double px_per_unit = size.y / (2.0 * half_height);
    const int dx = static_cast<int>(std::lround(0.9 * px_per_unit));
    return {size.x / 2 + (left ? -dx : dx), size.y / 2};
}

}  // namespace eclat::editor_test
