#pragma once
// Shared by the frame benchmarks: the environment every run needs, one headless context per
// process (creating a context per benchmark would only add untimed noise), and the engine's
// cached setup per scene so repetitions reuse uploaded meshes and built programs.
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include <time.h>

#include "platform/graphics_context.hpp"
#include "render/output_texture.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

namespace eclat::bench {

inline constexpr glm::ivec2 kFrameSize{1280, 720};

// Results must not depend on the machine's GPU; overwrite = 0 so a caller can still choose.
inline void force_llvmpipe() {
    setenv("GALLIUM_DRIVER", "llvmpipe", 0);
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
}

inline std::filesystem::path source_path(const std::string& relative) {
    return std::filesystem::path(ECLAT_SOURCE_DIR) / relative;
}

// The process's one context, current on the main thread (benchmarks run single-threaded).
HeadlessContext& context();
// What engine_scene()'s renderers draw into: an output texture of kFrameSize, as OffscreenRenderer
// draws `eclat render`'s frames (the direct path views it as sRGB, render/direct_target.hpp).
OutputTexture& engine_output();

// A loaded scene with its Renderer: pipeline built, assets uploaded, targets allocated.
struct EngineScene {
    Scene scene;
    std::unique_ptr<Renderer> renderer;
};
EngineScene& engine_scene(const std::string& relative_scene_path);

// What `eclat render` uses: the scene's own view, every other setting at its default.
inline FrameSettings frame_settings(const Scene& scene) {
    FrameSettings settings;
    settings.view = scene.view;
    return settings;
}

// CPU seconds (user + system) of the whole process so far, llvmpipe's rasterizer threads included:
// steadier than wall time when neighbours share the cores.
inline double process_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

// Two frames timed in turn every iteration, each to glFinish, so a neighbour stealing CPU (2
// cores, shared with llvmpipe's threads) slows both alike: counters `<a>_ms`, `<b>_ms` (means)
// and `ratio` = a / b of wall time; `<a>_cpu_ms`, `<b>_cpu_ms` and `cpu_ratio` of the process's
// CPU time (process_cpu_seconds()), which a neighbour's load disturbs less.
template <typename A, typename B>
void time_paired(benchmark::State& state, const char* a_name, A&& a, const char* b_name, B&& b) {
    using Clock = std::chrono::steady_clock;
    double a_s = 0, b_s = 0, a_cpu = 0, b_cpu = 0;
    for (auto _ : state) {
        const auto t0 = Clock::now();
        const double c0 = process_cpu_seconds();
        a();
        glFinish();
        const auto t1 = Clock::now();
        const double c1 = process_cpu_seconds();
        b();
        glFinish();
        const auto t2 = Clock::now();
        const double c2 = process_cpu_seconds();
        a_s += std::chrono::duration<double>(t1 - t0).count();
        b_s += std::chrono::duration<double>(t2 - t1).count();
        a_cpu += c1 - c0;
        b_cpu += c2 - c1;
    }
    const double n = static_cast<double>(state.iterations());
    state.counters[std::string(a_name) + "_ms"] = a_s * 1e3 / n;
    state.counters[std::string(b_name) + "_ms"] = b_s * 1e3 / n;
    state.counters["ratio"] = a_s / b_s;
    state.counters[std::string(a_name) + "_cpu_ms"] = a_cpu * 1e3 / n;
    state.counters[std::string(b_name) + "_cpu_ms"] = b_cpu * 1e3 / n;
    state.counters["cpu_ratio"] = b_cpu > 0 ? a_cpu / b_cpu : 0.0;
}

// Frees the cached scenes, then the context, while GL is still usable (called from main, so
// static destruction order never decides it).
void release_gl();
// The pipeline benchmarks' renderers (pipeline_bench.cpp); release_gl() calls it first.
void release_pipeline_scenes();

}  // namespace eclat::bench
