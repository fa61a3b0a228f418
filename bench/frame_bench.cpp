// Steady-state frame cost of the engine: one context, one Renderer, assets uploaded once; each
// iteration is what an interactive viewer pays per frame. glFinish() makes the GPU's
// (llvmpipe's) work part of the measurement; without it we would time only command queuing.
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include "bench_common.hpp"
#include "graph/pass_graph_parse.hpp"
#include "scene/scene_loader.hpp"

namespace eclat::bench {

namespace {
std::unique_ptr<HeadlessContext> g_context;
std::map<std::string, std::unique_ptr<EngineScene>> g_scenes;
}  // namespace

HeadlessContext& context() {
    if (!g_context) g_context = create_headless_context({kFrameSize, false});
    return *g_context;
}

EngineScene& engine_scene(const std::string& relative_scene_path) {
    auto& slot = g_scenes[relative_scene_path];
    if (!slot) {
        HeadlessContext& ctx = context();
        auto s = std::make_unique<EngineScene>(EngineScene{load_scene(source_path(relative_scene_path)), nullptr});
        s->renderer = std::make_unique<Renderer>(ctx, load_pass_graph(s->scene.pipeline));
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
    g_scenes.clear();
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

// 5 repetitions of >= 0.5 s each: the median is what we report, the spread says how noisy.
#define ECLAT_FRAME_BENCH(fn) \
    BENCHMARK(fn)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(0.5)->Repetitions(5)->ReportAggregatesOnly(true)
ECLAT_FRAME_BENCH(BM_SteadyFramePhong);
ECLAT_FRAME_BENCH(BM_SteadyFramePhongReadback);
ECLAT_FRAME_BENCH(BM_SteadyFrameShowcase);
ECLAT_FRAME_BENCH(BM_SteadyFramePhongFullGraph);
ECLAT_FRAME_BENCH(BM_SteadyFrameShowcaseFullGraph);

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
