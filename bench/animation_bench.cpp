// glTF animation costs (issue 11's targets):
//  BM_CrowdAnimation: 1,000 placements of CesiumMan in one scene, each at its own time; one
//    iteration is a viewer frame's animation work on one core: apply_animations (57 channels
//    sampled into Transforms), update_world_transforms, update_skins (19 joint matrices). The
//    `us_per_character` counter is what the ≤ 20 µs target is about.
//  BM_CesiumManFrame/skinned vs /rest: the steady frame (1280×720, forward pipeline, glFinish)
//    of CesiumMan posed at 1 s, and the same scene with its Skin components removed (the rest
//    pose, drawn unskinned): their ratio is the skinning cost (target ≤ 5 %).
// Samples from ../shared/gltf-samples; without them the benchmarks skip with a message.
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <vector>

#include "assets/gltf_asset.hpp"
#include "graph/pass_graph_parse.hpp"
#include "platform/graphics_context.hpp"
#include "render/renderer.hpp"
#include "scene/animation.hpp"
#include "scene/gltf_instance.hpp"
#include "scene/gltf_scene.hpp"
#include "scene/scene_loader.hpp"

namespace eclat::bench {
namespace {

const std::filesystem::path kCesiumMan = std::filesystem::path(ECLAT_SOURCE_DIR) / ".." / "shared" / "gltf-samples" /
                                         "CesiumMan/glTF-Binary/CesiumMan.glb";

void BM_CrowdAnimation(benchmark::State& state) {
    if (!std::filesystem::exists(kCesiumMan)) {
        state.SkipWithError("no glTF samples (../shared/gltf-samples)");
        return;
    }
    const int characters = static_cast<int>(state.range(0));
    GltfAsset asset = load_gltf(kCesiumMan);
    Scene scene;
    GltfResources resources = append_gltf_resources(scene, asset);
    for (int i = 0; i < characters; ++i) {
        Transform place;
        place.translation = glm::vec3(static_cast<float>(i % 40), 0.0f, static_cast<float>(i / 40));
        Entity root = instantiate_gltf(scene, asset, resources, place, Entity::null());
        AnimationPlayer& p = scene.world.get<AnimationPlayer>(root);
        p.clip = 0;
        p.time = 0.037f * static_cast<float>(i);  // every character in its own phase
    }
    for (auto _ : state) {
        advance_animations(scene.world, 1.0f / 60.0f);
        pose_scene(scene);
        benchmark::ClobberMemory();
    }
    state.counters["us_per_character"] = benchmark::Counter(static_cast<double>(characters) * 1e-6,
                                                            benchmark::Counter::kIsIterationInvariantRate |
                                                                benchmark::Counter::kInvert);
}
BENCHMARK(BM_CrowdAnimation)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

struct FrameScene {
    Scene scene;
    std::unique_ptr<Renderer> renderer;
};

FrameScene& frame_scene(bool skinned) {
    static std::unique_ptr<HeadlessContext> context = create_headless_context({{1280, 720}, false});
    static std::map<bool, std::unique_ptr<FrameScene>> cache;
    auto& slot = cache[skinned];
    if (!slot) {
        slot = std::make_unique<FrameScene>();
        slot->scene = scene_from_gltf(kCesiumMan);
        choose_animation(slot->scene.world, AnimationChoice{"0", 1.0f});
        pose_scene(slot->scene);
        if (!skinned) {
            std::vector<Entity> skins;
            slot->scene.world.view<Skin>().each([&](Entity e, const Skin&) { skins.push_back(e); });
            for (Entity e : skins) slot->scene.world.remove<Skin>(e);
        }
        slot->renderer = std::make_unique<Renderer>(*context, load_pass_graph(slot->scene.pipeline));
        slot->renderer->upload(slot->scene);
        FrameSettings settings;
        slot->renderer->render(slot->scene, settings);
        glFinish();
    }
    return *slot;
}

void BM_CesiumManFrame(benchmark::State& state) {
    if (!std::filesystem::exists(kCesiumMan)) {
        state.SkipWithError("no glTF samples (../shared/gltf-samples)");
        return;
    }
    FrameScene& s = frame_scene(state.range(0) != 0);
    FrameSettings settings;
    settings.view = s.scene.view;
    for (auto _ : state) {
        s.renderer->render(s.scene, settings);
        glFinish();
    }
}
BENCHMARK(BM_CesiumManFrame)
    ->ArgName("skinned")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(0.5)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace eclat::bench

int main(int argc, char** argv) {
    setenv("GALLIUM_DRIVER", "llvmpipe", 0);
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
