// Steady-state frame cost of the engine: one context, one Renderer, assets uploaded once; each
// iteration is what an interactive viewer pays per frame. glFinish() makes the GPU's
// (llvmpipe's) work part of the measurement; without it we would time only command queuing.
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <vector>

#include "bench_common.hpp"
#include "graph/pass_graph_parse.hpp"
#include "scene/gltf_scene.hpp"

namespace eclat::bench {

namespace {
std::unique_ptr<HeadlessContext> g_context;
std::unique_ptr<OutputTexture> g_output;
// run_encode_pair()'s second renderers, on the context's renderbuffer (by scene path).
std::map<std::string, std::unique_ptr<Renderer>> g_shader_encoders;
std::map<std::string, std::unique_ptr<EngineScene>> g_scenes;
}  // namespace

HeadlessContext& context() {
    if (!g_context) g_context = create_headless_context({kFrameSize, false});
    return *g_context;
}

OutputTexture& engine_output() {
    if (!g_output) g_output = std::make_unique<OutputTexture>(context(), kFrameSize);
    return *g_output;
}

EngineScene& engine_scene(const std::string& relative_scene_path) {
    auto& slot = g_scenes[relative_scene_path];
    if (!slot) {
        OutputTexture& output = engine_output();
        auto s = std::make_unique<EngineScene>(EngineScene{load_any_scene(source_path(relative_scene_path)), nullptr});
        s->renderer = std::make_unique<Renderer>(output, load_pass_graph(s->scene.pipeline));
        s->renderer->upload(s->scene);
        // The first frame allocates the pass graph's targets; keep that out of every timing.
        s->renderer->render(s->scene, frame_settings(s->scene));
        glFinish();
        slot = std::move(s);
    }
    return *slot;
}

void release_gl() {
    release_pipeline_scenes();
    g_shader_encoders.clear();
    g_scenes.clear();
    g_output.reset();
    g_context.reset();
}

namespace {

void run_frames(benchmark::State& state, const std::string& scene_path, bool readback, bool direct = true) {
    EngineScene& s = engine_scene(scene_path);
    FrameSettings settings = frame_settings(s.scene);
    settings.direct_path = direct;
    for (auto _ : state) {
        s.renderer->render(s.scene, settings);
        if (readback) {
            // read_output() waits for the GPU itself (glReadPixels), then flips rows on the CPU.
            std::vector<std::uint8_t> pixels = s.renderer->read_output();
            benchmark::DoNotOptimize(pixels.data());
        } else {
            glFinish();
        }
    }
}

void BM_SteadyFramePhong(benchmark::State& state) { run_frames(state, "scenes/lab/phong.json", false); }
void BM_SteadyFramePhongReadback(benchmark::State& state) { run_frames(state, "scenes/lab/phong.json", true); }
void BM_SteadyFrameShowcase(benchmark::State& state) { run_frames(state, "scenes/showcase.json", false); }
// The same frames through the full graph (scene pass into rgba16f, then the tone-map pass), as
// --no-direct draws them: what the direct path (graph/direct_path.hpp) saves.
void BM_SteadyFramePhongFullGraph(benchmark::State& state) { run_frames(state, "scenes/lab/phong.json", false, false); }
void BM_SteadyFrameShowcaseFullGraph(benchmark::State& state) { run_frames(state, "scenes/showcase.json", false, false); }

// Where a steady frame's time goes, pass by pass: GL_TIME_ELAPSED per pass (FrameSettings::
// gpu_timings, the editor's pass panel uses the same queries), the median over the iterations
// as a counter per pass (`pass:NAME`, ms), beside the wall time of the whole frame. llvmpipe
// times a query on its rasterizer threads, so a pass's figure is the time its binned commands
// took to run, the shading included. DamagedHelmet comes from ../shared (skipped without it).
void run_pass_times(benchmark::State& state, const std::string& scene_path) {
    if (!std::filesystem::exists(source_path(scene_path))) {
        state.SkipWithError(("no " + scene_path + " (the shared samples are absent)").c_str());
        return;
    }
    EngineScene& s = engine_scene(scene_path);
    FrameSettings settings = frame_settings(s.scene);
    settings.gpu_timings = true;
    std::map<std::string, std::vector<double>> per_pass;
    for (auto _ : state) {
        s.renderer->render(s.scene, settings);
        glFinish();
        // Frame N's queries are read at frame N + 1 (Renderer::pass_timings()).
        for (const PassTiming& t : s.renderer->pass_timings())
            if (t.enabled) per_pass[t.name].push_back(t.gpu_ms);
    }
    for (auto& [name, ms] : per_pass) {
        std::nth_element(ms.begin(), ms.begin() + static_cast<std::ptrdiff_t>(ms.size() / 2), ms.end());
        state.counters["pass:" + name] = ms[ms.size() / 2];
    }
}

void BM_PassTimesShowcase(benchmark::State& state) { run_pass_times(state, "scenes/showcase.json"); }
void BM_PassTimesDamagedHelmet(benchmark::State& state) {
    run_pass_times(state, "../shared/gltf-samples/DamagedHelmet/glTF-Binary/DamagedHelmet.glb");
}

// What the direct path's sRGB view saves (render/direct_target.hpp), paired: the same scene drawn
// by the engine's renderer on its output texture (the target encodes) and by a second renderer
// on the context's renderbuffer, which takes no view (the shader encodes with pow()), frames
// alternating so a neighbour's load slows both alike. ratio < 1: the target's encode is cheaper.
void run_encode_pair(benchmark::State& state, const std::string& scene_path) {
    if (!std::filesystem::exists(source_path(scene_path))) {
        state.SkipWithError(("no " + scene_path + " (the shared samples are absent)").c_str());
        return;
    }
    EngineScene& s = engine_scene(scene_path);
    const FrameSettings settings = frame_settings(s.scene);
    auto& shader = g_shader_encoders[scene_path];
    if (!shader) {
        shader = std::make_unique<Renderer>(context(), load_pass_graph(s.scene.pipeline));
        shader->upload(s.scene);
    }
    shader->render(s.scene, settings);
    s.renderer->render(s.scene, settings);
    glFinish();
    if (!s.renderer->last_frame_srgb_target() || !shader->last_frame_direct() || shader->last_frame_srgb_target()) {
        state.SkipWithError("the two renderers did not take the direct path's two encodes");
        return;
    }
    time_paired(
        state, "target_encode", [&] { s.renderer->render(s.scene, settings); }, "shader_encode",
        [&] { shader->render(s.scene, settings); });
}

void BM_EncodeInTargetOverShaderPhong(benchmark::State& state) { run_encode_pair(state, "scenes/lab/phong.json"); }
void BM_EncodeInTargetOverShaderDamagedHelmet(benchmark::State& state) {
    run_encode_pair(state, "../shared/gltf-samples/DamagedHelmet/glTF-Binary/DamagedHelmet.glb");
}

// 5 repetitions of >= 0.5 s each: the median is what we report, the spread says how noisy.
#define ECLAT_FRAME_BENCH(fn) \
    BENCHMARK(fn)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(0.5)->Repetitions(5)->ReportAggregatesOnly(true)
ECLAT_FRAME_BENCH(BM_SteadyFramePhong);
ECLAT_FRAME_BENCH(BM_SteadyFramePhongReadback);
ECLAT_FRAME_BENCH(BM_SteadyFrameShowcase);
ECLAT_FRAME_BENCH(BM_SteadyFramePhongFullGraph);
ECLAT_FRAME_BENCH(BM_SteadyFrameShowcaseFullGraph);
BENCHMARK(BM_EncodeInTargetOverShaderPhong)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_EncodeInTargetOverShaderDamagedHelmet)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_PassTimesShowcase)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_PassTimesDamagedHelmet)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

}  // namespace
}  // namespace eclat::bench

int main(int argc, char** argv) {
    eclat::bench::force_llvmpipe();  // before anything touches EGL
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    eclat::bench::release_gl();
    return 0;
}
