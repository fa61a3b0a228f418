// Forward vs deferred (and their FXAA variants) on the same scenes: steady frames at 1280×720,
// one Renderer per (scene, pipeline), assets uploaded once. Scenes with a shadowing light pay
// for the 2048² shadow pass in every pipeline alike.
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include "bench_common.hpp"
#include "graph/pass_graph_parse.hpp"
#include "scene/gltf_scene.hpp"

namespace eclat::bench {
namespace {

struct PipelineScene {
    Scene scene;
    std::unique_ptr<Renderer> renderer;
};
std::map<std::string, std::unique_ptr<PipelineScene>> g_pipeline_scenes;

PipelineScene* pipeline_scene(const std::filesystem::path& scene_file, const std::string& pipeline) {
    std::string key = scene_file.string() + "|" + pipeline;
    auto& slot = g_pipeline_scenes[key];
    if (!slot) {
        if (!std::filesystem::exists(scene_file)) return nullptr;
        auto s = std::make_unique<PipelineScene>();
        s->scene = load_any_scene(scene_file);
        update_world_transforms(s->scene.world);
        s->renderer = std::make_unique<Renderer>(context(),
                                                 load_pass_graph(source_path("scenes/pipelines/" + pipeline + ".json")));
        s->renderer->upload(s->scene);
        s->renderer->render(s->scene, frame_settings(s->scene));
        glFinish();
        slot = std::move(s);
    }
    return slot.get();
}

void run(benchmark::State& state, const std::filesystem::path& scene_file, const std::string& pipeline) {
    PipelineScene* s = pipeline_scene(scene_file, pipeline);
    if (!s) {
        state.SkipWithError(("missing " + scene_file.string()).c_str());
        return;
    }
    const FrameSettings settings = frame_settings(s->scene);
    for (auto _ : state) {
        s->renderer->render(s->scene, settings);
        glFinish();
    }
    state.counters["alias_saved_MiB"] = double(s->renderer->alias_plan().bytes_unaliased -
                                               s->renderer->alias_plan().bytes_aliased) /
                                        (1024.0 * 1024.0);
    state.counters["targets_MiB"] = double(s->renderer->alias_plan().bytes_aliased) / (1024.0 * 1024.0);
}

const std::filesystem::path kSamples = source_path("../shared/gltf-samples");

#define ECLAT_PIPELINE_BENCH(name, scene, pipeline) \
    BENCHMARK_CAPTURE(run, name, scene, pipeline)   \
        ->Unit(benchmark::kMillisecond)             \
        ->UseRealTime()                             \
        ->MinTime(0.5)                              \
        ->Repetitions(3)                            \
        ->ReportAggregatesOnly(true)

ECLAT_PIPELINE_BENCH(shadows_forward, source_path("scenes/lab/shadows.json"), "forward");
ECLAT_PIPELINE_BENCH(shadows_deferred, source_path("scenes/lab/shadows.json"), "deferred");
ECLAT_PIPELINE_BENCH(shadows_forward_fxaa, source_path("scenes/lab/shadows.json"), "forward-fxaa");
ECLAT_PIPELINE_BENCH(phong_forward, source_path("scenes/lab/phong.json"), "forward");
ECLAT_PIPELINE_BENCH(phong_deferred, source_path("scenes/lab/phong.json"), "deferred");
ECLAT_PIPELINE_BENCH(helmet_forward, kSamples / "DamagedHelmet/glTF-Binary/DamagedHelmet.glb", "forward");
ECLAT_PIPELINE_BENCH(helmet_deferred, kSamples / "DamagedHelmet/glTF-Binary/DamagedHelmet.glb", "deferred");

}  // namespace

void release_pipeline_scenes() { g_pipeline_scenes.clear(); }

}  // namespace eclat::bench
