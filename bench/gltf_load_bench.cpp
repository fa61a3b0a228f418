// glTF load time against its floor: decoding the file's images alone, on all cores. The target
// is load ≤ 1.15 × that floor; "to first frame" adds context-independent GL upload and one
// frame. Peak memory against the bytes resident on the GPU (target ≤ 1.3 ×) is measured both in
// a fresh `eclat render` process and in this one. Samples come from ../shared/gltf-samples
// (skipped when absent).
#include <benchmark/benchmark.h>

#include <epoxy/gl.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <cstdlib>
#include <fstream>
#include <future>
#include <sstream>

#include "assets/gltf_asset.hpp"
#include "assets/image.hpp"
#include "bench_common.hpp"
#include "graph/pass_graph_parse.hpp"
#include "scene/gltf_scene.hpp"
#include "scene/scene_loader.hpp"

extern char** environ;

namespace eclat::bench {
namespace {

std::filesystem::path sample(const std::string& relative) {
    return std::filesystem::path(ECLAT_SOURCE_DIR) / ".." / "shared" / "gltf-samples" / relative;
}

const char* const kWaterBottle = "WaterBottle/glTF/WaterBottle.gltf";
const char* const kFlightHelmet = "FlightHelmet/glTF/FlightHelmet.gltf";
const char* const kDamagedHelmet = "DamagedHelmet/glTF-Binary/DamagedHelmet.glb";
// No textures, 24 vertices: what `eclat render` takes with (next to) no scene at all.
const char* const kBox = "Box/glTF/Box.gltf";

bool have(benchmark::State& state, const std::filesystem::path& file) {
    if (std::filesystem::exists(file)) return true;
    state.SkipWithError(("sample missing: " + file.string()).c_str());
    return false;
}

void BM_GltfLoad(benchmark::State& state, const char* relative) {
    auto file = sample(relative);
    if (!have(state, file)) return;
    std::size_t images = 0;
    for (auto _ : state) {
        GltfAsset asset = load_gltf(file);
        images = asset.images.size();
        benchmark::DoNotOptimize(asset);
    }
    state.counters["images"] = double(images);
}

// The floor: the same image files decoded by OpenImageIO, one task per image, all at once.
void BM_GltfImagesOnly(benchmark::State& state, const char* relative) {
    auto file = sample(relative);
    if (!have(state, file)) return;
    std::vector<std::filesystem::path> paths;
    for (const auto& e : std::filesystem::directory_iterator(file.parent_path())) {
        std::string ext = e.path().extension().string();
        if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") paths.push_back(e.path());
    }
    for (auto _ : state) {
        std::vector<std::future<ImageData>> jobs;
        for (const auto& p : paths) jobs.push_back(std::async(std::launch::async, [p] { return load_image(p); }));
        for (auto& j : jobs) benchmark::DoNotOptimize(j.get());
    }
    state.counters["images"] = double(paths.size());
}

void BM_GltfLoadToFirstFrame(benchmark::State& state, const char* relative) {
    auto file = sample(relative);
    if (!have(state, file)) return;
    HeadlessContext& ctx = context();
    ctx.resize(kFrameSize);
    for (auto _ : state) {
        Scene scene = scene_from_gltf(file);
        Renderer renderer(ctx, load_pass_graph(scene.pipeline));
        renderer.upload(scene);
        renderer.render(scene, frame_settings(scene));
        glFinish();
    }
}

// --- memory --------------------------------------------------------------------------------

constexpr double kMiB = 1024.0 * 1024.0;

// A line of /proc/self/status ("VmRSS", "VmHWM") in bytes.
double status_bytes(const char* key) {
    std::ifstream in("/proc/self/status");
    std::string line;
    const std::string prefix = std::string(key) + ":";
    while (std::getline(in, line))
        if (line.rfind(prefix, 0) == 0) return std::stod(line.substr(prefix.size())) * 1024.0;  // "  123 kB"
    return 0;
}

// Sets VmHWM back to the current VmRSS (Linux ≥ 4.0), so a later VmHWM is the peak since now.
void reset_peak() { std::ofstream("/proc/self/clear_refs") << "5"; }

// Returns freed heap memory to the system, so RSS before a phase holds what is live.
void trim_heap() {
#if defined(__GLIBC__)
    malloc_trim(0);
#endif
}

// `eclat render FILE -o x.png --timings` in a fresh process, and what its memory line says.
// Its own VmHWM, not wait4()'s ru_maxrss: posix_spawn starts the child with vfork, and exec
// then charges the child with this (much bigger) process's peak as well.
struct FreshRender {
    double start = 0, peak = 0, gpu = 0;  // bytes: RSS at start (libraries), VmHWM at exit, GPU
};
FreshRender eclat_render_memory(const std::filesystem::path& file) {
    const auto dir = std::filesystem::temp_directory_path();
    const std::string tag = "eclat-bench-rss-" + std::to_string(getpid());
    const std::string out = (dir / (tag + ".png")).string(), err = (dir / (tag + ".txt")).string();
    std::vector<std::string> args = {ECLAT_BINARY, "render", file.string(), "-o", out, "--timings"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) throw std::runtime_error("cannot start " + args[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    std::ifstream in(err);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    std::filesystem::remove(out);
    std::filesystem::remove(err);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error("eclat render " + file.string() + " failed: " + text);
    // "eclat: memory (MiB): RSS at start 130.1 | after scene load 200.2 | peak 300.3 | on the GPU 85.6"
    auto value = [&](const std::string& label) {
        const std::size_t at = text.find(label, text.find("memory (MiB):"));
        if (at == std::string::npos) throw std::runtime_error("no '" + label + "' in eclat's memory line: " + text);
        return std::stod(text.substr(at + label.size())) * kMiB;
    };
    return {value("RSS at start "), value("| peak "), value("on the GPU ")};
}

// Peak RSS against the bytes the scene puts on the GPU, in two readings:
//  - fresh process: `eclat render FILE` exactly as a user runs it (its VmHWM), next to
//    `eclat render Box.gltf` (24 vertices, no texture): the libraries, EGL/llvmpipe context,
//    shaders, render targets, JIT and PNG encode that any scene pays. scene_over_gpu =
//    (peak − that) / GPU bytes.
//  - this process: context, pipeline, render targets and a first frame made first (of
//    Box.gltf, dropped again), then VmRSS = baseline and VmHWM reset; load, upload, first
//    frame; VmHWM = peak. Each phase's own peak is a counter too, to show where the peak is.
// On llvmpipe "GPU" memory is process memory: every GPU byte is also an RSS byte, so the
// scene's share of the peak can never be below 1.0 × its GPU bytes.
void BM_GltfPeakRss(benchmark::State& state, const char* relative) {
    auto file = sample(relative);
    if (!have(state, file) || !have(state, sample(kBox))) return;
    const bool release = state.range(0) != 0;
    HeadlessContext& ctx = context();
    ctx.resize(kFrameSize);
    double fresh_peak = 0, fresh_fixed = 0, fresh_start = 0, fresh_gpu = 0, after_upload = 0, baseline = 0, peak = 0,
           load_peak = 0, upload_peak = 0, frame_peak = 0, gpu = 0;
    for (auto _ : state) {
        fresh_fixed = eclat_render_memory(sample(kBox)).peak;
        const FreshRender fresh = eclat_render_memory(file);
        fresh_peak = fresh.peak;
        fresh_start = fresh.start;
        fresh_gpu = fresh.gpu;

        // What any scene pays is made before the baseline: pipeline, programs, render targets,
        // a shadow map and the JIT of a plain lit draw (one frame of Box.gltf, its key light
        // included), then Box is dropped again.
        Scene scene = scene_from_gltf(sample(kBox));
        auto renderer = std::make_unique<Renderer>(ctx, load_pass_graph(scene.pipeline));
        renderer->upload(scene);
        renderer->render(scene, frame_settings(scene));
        glFinish();
        scene = Scene{};
        trim_heap();
        baseline = status_bytes("VmRSS");
        reset_peak();
        scene = scene_from_gltf(file);
        load_peak = status_bytes("VmHWM");
        reset_peak();
        renderer->upload(scene, UploadOptions{.release_cpu_copies = release});
        glFinish();
        upload_peak = status_bytes("VmHWM");
        after_upload = status_bytes("VmRSS");
        reset_peak();
        renderer->render(scene, frame_settings(scene));
        glFinish();
        frame_peak = status_bytes("VmHWM");
        peak = std::max({load_peak, upload_peak, frame_peak});
        gpu = double(renderer->gpu_bytes());
        renderer.reset();
        scene = Scene{};
        trim_heap();
    }
    state.counters["gpu_MiB"] = gpu / kMiB;
    state.counters["fresh_peak_MiB"] = fresh_peak / kMiB;
    state.counters["fresh_fixed_MiB"] = fresh_fixed / kMiB;
    state.counters["fresh_start_MiB"] = fresh_start / kMiB;
    state.counters["fresh_gpu_MiB"] = fresh_gpu / kMiB;
    state.counters["fresh_peak_over_gpu"] = fresh_peak / fresh_gpu;
    state.counters["fresh_scene_over_gpu"] = (fresh_peak - fresh_fixed) / fresh_gpu;
    state.counters["baseline_MiB"] = baseline / kMiB;
    state.counters["peak_MiB"] = peak / kMiB;
    state.counters["load_peak_MiB"] = load_peak / kMiB;
    state.counters["upload_peak_MiB"] = upload_peak / kMiB;
    state.counters["after_upload_MiB"] = after_upload / kMiB;
    state.counters["frame_peak_MiB"] = frame_peak / kMiB;
    state.counters["peak_over_gpu"] = peak / gpu;
    state.counters["scene_over_gpu"] = (peak - baseline) / gpu;
}

BENCHMARK_CAPTURE(BM_GltfLoad, WaterBottle, kWaterBottle)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK_CAPTURE(BM_GltfImagesOnly, WaterBottle, kWaterBottle)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK_CAPTURE(BM_GltfLoadToFirstFrame, WaterBottle, kWaterBottle)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_GltfLoad, FlightHelmet, kFlightHelmet)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK_CAPTURE(BM_GltfImagesOnly, FlightHelmet, kFlightHelmet)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK_CAPTURE(BM_GltfLoadToFirstFrame, FlightHelmet, kFlightHelmet)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);
BENCHMARK_CAPTURE(BM_GltfLoad, DamagedHelmet, kDamagedHelmet)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
// release:1 is what `eclat render` does (UploadOptions::release_cpu_copies); release:0 keeps the
// CPU copies, as tests and snapshot batches must.
BENCHMARK_CAPTURE(BM_GltfPeakRss, WaterBottle, kWaterBottle)
    ->ArgName("release")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_GltfPeakRss, FlightHelmet, kFlightHelmet)
    ->ArgName("release")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
}  // namespace eclat::bench
