// Live reload in `eclat view`, measured without the window: the view's own reload code
// (apps/cli_support/live_scene.cpp) and file watcher on a headless context of the view's default size.
//
// BM_SaveToNewFrame: a material colour edit of scenes/showcase.json saved (by rename, as editors
// do), then the watcher's report (debounce included), the reload, and the next frame finished
// (glFinish). Issue 12's target is ≤ 100 ms.
// BM_ReloadMemory: 1000 reloads of the same scene, each drawn; peak RSS after the first 10 and
// after all 1000 (issue 16's target: ≤ +5 %), at a 160×90 output.
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <chrono>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "bench_common.hpp"
#include "core/file_io.hpp"
#include "core/path_policy.hpp"
#include "live_scene.hpp"
#include "platform/file_watcher.hpp"

namespace eclat::bench {

namespace fs = std::filesystem;

namespace {
std::unique_ptr<HeadlessContext> g_context;

HeadlessContext& reload_context() {
    if (!g_context) g_context = create_headless_context({kFrameSize, false});
    return *g_context;
}

// showcase.json in a temporary directory, its relative paths rewritten so the copy loads the
// same files; `lacquer` is the material the edits change.
struct ShowcaseCopy {
    fs::path dir, file;
    nlohmann::json doc;

    ShowcaseCopy() {
        dir = fs::temp_directory_path() / ("eclat-reload-bench-" + std::to_string(::getpid()));
        fs::create_directories(dir);
        file = dir / "showcase.json";
        fs::path scenes = source_path("scenes");
        doc = nlohmann::json::parse(read_text_file(scenes / "showcase.json"));
        // Relative to the copy, as confinement (docs/security.md) refuses absolute paths; the
        // textures are outside the copy's folder, so their folder is allowed as --allow-path would.
        set_allowed_paths({source_path("assets").string()});
        auto from_copy = [&](const std::string& named) { return fs::relative(scenes / named, dir).string(); };
        doc["pipeline"] = from_copy(doc["pipeline"].get<std::string>());
        for (auto& [name, material] : doc["materials"].items()) {
            if (!material.contains("baseColorTexture")) continue;
            auto& t = material["baseColorTexture"];
            auto& f = t.is_string() ? t : t["file"];
            f = from_copy(f.get<std::string>());
        }
        save(0);
    }
    ~ShowcaseCopy() { fs::remove_all(dir); }
    void save(int edit) {
        float red = 0.5f + 0.25f * static_cast<float>(edit % 2);
        doc["materials"]["lacquer"]["baseColor"] = {red, 0.12, 0.08, 1.0};
        write_text_file_atomically(file, doc.dump(1));
    }
};

cli::LiveSceneOptions options_for(const fs::path& file) {
    cli::LiveSceneOptions o;
    o.scene_file = file;
    o.prepare = [](Scene& scene) { return frame_settings(scene); };
    return o;
}

// The process's peak resident set (VmHWM) in KiB.
long peak_rss_kib() {
    std::ifstream status("/proc/self/status");
    std::string key;
    long value = 0;
    while (status >> key) {
        if (key == "VmHWM:") return status >> value, value;
        status.ignore(1 << 20, '\n');
    }
    return 0;
}
}  // namespace

static void BM_SaveToNewFrame(benchmark::State& state) {
    ShowcaseCopy copy;
    cli::LiveScene live(reload_context(), options_for(copy.file));
    live.render();
    glFinish();
    FileWatcher watcher;  // the view's debounce
    watcher.watch(live.dependencies());
    double reload_ms = 0, wait_ms = 0, frame_ms = 0;
    int edit = 1;
    auto ms_since = [](std::chrono::steady_clock::time_point t) {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
    };
    for (auto _ : state) {
        auto start = std::chrono::steady_clock::now();
        copy.save(edit++);
        std::vector<fs::path> changed = watcher.wait(std::chrono::milliseconds(5000));
        wait_ms += ms_since(start);
        if (changed.empty()) {
            state.SkipWithError("the watcher saw no change within 5 s");
            break;
        }
        cli::ReloadResult r = live.reload(changed);
        if (!r.ok) {
            state.SkipWithError(r.error.c_str());
            break;
        }
        auto frame_start = std::chrono::steady_clock::now();
        live.render();
        glFinish();
        frame_ms += ms_since(frame_start);
        auto end = std::chrono::steady_clock::now();
        state.SetIterationTime(std::chrono::duration<double>(end - start).count());
        reload_ms += r.ms;
        watcher.watch(live.dependencies());
    }
    // Where the time goes, per save: the watcher's report (the debounce included), the reload
    // (load, build, upload), and the first frame after it.
    const double n = static_cast<double>(std::max<benchmark::IterationCount>(state.iterations(), 1));
    state.counters["save_to_report_ms"] = wait_ms / n;
    state.counters["reload_ms"] = reload_ms / n;
    state.counters["frame_ms"] = frame_ms / n;
    // For comparison: a frame with nothing reloaded.
    auto steady = std::chrono::steady_clock::now();
    for (int i = 0; i < 5; ++i) live.render();
    glFinish();
    state.counters["steady_frame_ms"] = ms_since(steady) / 5.0;
}
BENCHMARK(BM_SaveToNewFrame)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(30);

static void BM_ReloadMemory(benchmark::State& state) {
    ShowcaseCopy copy;
    // Memory, not speed: a small output keeps 1000 frames short (the scene, its textures, the
    // programs and the shadow map are what they are at any size).
    reload_context().resize({160, 90});
    cli::LiveScene live(reload_context(), options_for(copy.file));
    live.render();
    glFinish();
    const int reloads = static_cast<int>(state.range(0));
    long after_10 = 0, after_all = 0;
    for (auto _ : state) {
        for (int i = 1; i <= reloads; ++i) {
            copy.save(i);
            cli::ReloadResult r = live.reload({copy.file});
            if (!r.ok) {
                state.SkipWithError(r.error.c_str());
                return;
            }
            live.render();
            glFinish();
            if (i == 10) after_10 = peak_rss_kib();
        }
        after_all = peak_rss_kib();
    }
    state.counters["peak_rss_after_10_MiB"] = static_cast<double>(after_10) / 1024.0;
    state.counters["peak_rss_after_all_MiB"] = static_cast<double>(after_all) / 1024.0;
    state.counters["growth_pct"] = after_10 > 0
                                       ? 100.0 * static_cast<double>(after_all - after_10) / static_cast<double>(after_10)
                                       : 0.0;
}
BENCHMARK(BM_ReloadMemory)->Arg(1000)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace eclat::bench

int main(int argc, char** argv) {
    eclat::bench::force_llvmpipe();
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    eclat::bench::g_context.reset();
    benchmark::Shutdown();
    return 0;
}
