#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>

#include "assets/image.hpp"
#include "assets/image_compare.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "core/json.hpp"
#include "render/offscreen_renderer.hpp"
#include "scene/gltf_scene.hpp"

namespace eclat::cli {

namespace {

struct SnapshotOptions {
    std::vector<std::string> inputs;
    std::string goldens;
    std::string out = "snapshot-out";
    std::string size = "480x270";
    std::string tolerance;
    PipelineOptions pipeline;
    AnimationOptions animation;
    CameraOptions camera;
    DisplayOptions display;
    bool update = false;
};

struct SceneEntry {
    std::filesystem::path file;
    std::string name;  // relative to its input folder, without extension: "lab/phong"
};

// Scene files under a folder; pipelines/ and schema/ hold other kinds of JSON.
std::vector<SceneEntry> collect(const std::vector<std::string>& inputs) {
    std::vector<SceneEntry> scenes;
    for (const auto& input : inputs) {
        std::filesystem::path root(input);
        std::error_code ec;
        if (std::filesystem::is_regular_file(root, ec)) {
            scenes.push_back({root, root.stem().string()});
            continue;
        }
        if (!std::filesystem::is_directory(root, ec)) throw Error({input}, "no such scene file or folder");
        std::vector<SceneEntry> found;
        for (auto it = std::filesystem::recursive_directory_iterator(root); it != std::filesystem::recursive_directory_iterator();
             ++it) {
            std::string leaf = it->path().filename().string();
            if (it->is_directory() && (leaf == "pipelines" || leaf == "schema")) {
                it.disable_recursion_pending();
                continue;
            }
            if (it->is_regular_file() && it->path().extension() == ".json") {
                std::filesystem::path rel = std::filesystem::relative(it->path(), root);
                rel.replace_extension();
                found.push_back({it->path(), rel.generic_string()});
            }
        }
        std::sort(found.begin(), found.end(), [](const SceneEntry& a, const SceneEntry& b) { return a.name < b.name; });
        scenes.insert(scenes.end(), found.begin(), found.end());
    }
    return scenes;
}

struct Tolerances {
    CompareTolerance fallback;
    std::map<std::string, CompareTolerance> per_scene;

    const CompareTolerance& operator[](const std::string& name) const {
        auto it = per_scene.find(name);
        return it == per_scene.end() ? fallback : it->second;
    }
};

CompareTolerance read_tolerance(JsonObject o, CompareTolerance base) {
    base.threshold = o.number("threshold", base.threshold, 0.0, 1.0);
    base.max_failing_fraction = o.number("maxFailingFraction", base.max_failing_fraction, 0.0, 1.0);
    o.allow("why");  // a reviewer's note on a loosened tolerance
    o.finish();
    return base;
}

Tolerances load_tolerances(const std::filesystem::path& file) {
    Tolerances t;
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return t;
    JsonDocument doc = JsonDocument::load(file);
    JsonObject root(doc, doc.root(), "");
    if (root.has("default")) t.fallback = read_tolerance(root.object("default"), t.fallback);
    if (root.has("scenes")) {
        JsonObject scenes = root.object("scenes");
        for (const auto& [name, value] : scenes.json().items()) {
            scenes.allow(name);
            t.per_scene[name] = read_tolerance(JsonObject(doc, value, scenes.pointer_of(name)), t.fallback);
        }
        scenes.finish();
    }
    root.finish();
    return t;
}

int run_snapshot(const SnapshotOptions& o) {
    using Clock = std::chrono::steady_clock;
    glm::ivec2 size = parse_size(o.size);
    std::filesystem::path goldens(o.goldens);
    std::filesystem::path out(o.out);
    Tolerances tolerances = load_tolerances(o.tolerance.empty() ? goldens / "tolerance.json"
                                                                : std::filesystem::path(o.tolerance));
    std::vector<SceneEntry> scenes = collect(o.inputs);
    if (scenes.empty()) throw Error({o.inputs.empty() ? "" : o.inputs.front()}, "no scene files found");

    OffscreenRenderer renderer;
    int passed = 0, failed = 0;
    for (const auto& entry : scenes) {
        auto start = Clock::now();
        std::filesystem::path golden = goldens / (entry.name + ".png");
        std::filesystem::path actual = out / (entry.name + ".png");
        std::filesystem::path diff = out / (entry.name + ".diff.png");
        std::string verdict;
        bool ok = false;
        try {
            Scene scene = load_any_scene(entry.file);
            apply_animation_options(o.animation, scene);
            apply_camera_options(o.camera, scene);
            OffscreenRequest request;
            request.size = size;
            apply_pipeline_options(o.pipeline, request);
            request.frame.view = scene.view;  // scenes carry their own view and map switches
            apply_display_options(o.display, request.frame);
            RenderedImage image = renderer.render(scene, request);
            std::filesystem::path target = o.update ? golden : actual;
            std::filesystem::create_directories(target.parent_path());
            save_image_rgba8(target, size.x, size.y, image.rgba8);
            if (o.update) {
                ok = true;
                verdict = "updated " + golden.string();
            } else if (!std::filesystem::exists(golden)) {
                verdict = "no golden at " + golden.string() + " (review " + actual.string() + ", then run with --update)";
            } else {
                std::filesystem::remove(diff);
                CompareResult r = compare_images(actual, golden, tolerances[entry.name], diff);
                ok = r.passed;
                verdict = r.summary() + (ok ? "" : "; diff: " + diff.string());
            }
        } catch (const Error& e) {
            verdict = e.what();
        }
        double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        std::printf("%s %s (%.0f ms): %s\n", ok ? "PASS" : "FAIL", entry.name.c_str(), ms, verdict.c_str());
        (ok ? passed : failed)++;
    }
    std::printf("snapshots: %d passed, %d failed\n", passed, failed);
    return failed == 0 ? kExitOk : kExitTestFailure;
}

}  // namespace

Action add_snapshot_command(CLI::App& app) {
    auto o = std::make_shared<SnapshotOptions>();
    CLI::App* cmd = app.add_subcommand("snapshot", "Render scenes headless and compare them with reviewed golden images");
    cmd->add_option("scenes", o->inputs, "Scene files or folders (searched recursively; pipelines/ and schema/ skipped)")
        ->required();
    cmd->add_option("--goldens", o->goldens, "Folder of golden PNGs, one per scene (name relative to its folder)")->required();
    cmd->add_option("--out", o->out, "Where rendered images and diffs go")->capture_default_str();
    cmd->add_option("--size", o->size, "Render size WIDTHxHEIGHT")->capture_default_str();
    cmd->add_option("--tolerance", o->tolerance, "Tolerance JSON (default: GOLDENS/tolerance.json)");
    add_pipeline_options(*cmd, o->pipeline);
    add_animation_options(*cmd, o->animation);
    add_camera_options(*cmd, o->camera);
    add_display_options(*cmd, o->display);
    cmd->add_flag("--update", o->update, "Write the renders as the new goldens (review them before committing)");
    return [o] { return run_snapshot(*o); };
}

}  // namespace eclat::cli
