// glTF animation costs (issue 11's targets):
//  BM_CrowdAnimation: 1,000 placements of CesiumMan in one scene, each at its own time; one
//    iteration is a viewer frame's animation work on one core: apply_animations (57 channels
//    sampled into Transforms), update_world_transforms, update_skins (19 joint matrices). The
//    `us_per_character` counter is what the ≤ 20 µs target is about.
//  BM_CesiumManFrame/skinned vs /rest: the steady frame (1280×720, forward pipeline, glFinish)
//    of CesiumMan posed at 1 s, and the same scene with its Skin components removed (the rest
//    pose, drawn unskinned): their ratio is the skinning cost (target ≤ 5 %).
//  BM_SkinningOverhead: the same two frames alternating within each iteration (rest, skinned,
//    then skinned, rest, ...), each timed in process CPU time (every llvmpipe thread) and real
//    time; the counters are the medians over pairs of skinned / rest − 1, in percent, so a
//    machine whose load drifts slows both frames of a pair alike. /walking:1 skins the pose at
//    1 s (other pixels than the rest pose: coverage and shadow fit differ too); /walking:0 skins
//    the bind pose, the same pixels as the unskinned mesh, so the difference is skinning alone.
// Samples from ../shared/gltf-samples; without them the benchmarks skip with a message.
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "assets/gltf_asset.hpp"
#include "assets/mesh.hpp"
#include "graph/pass_graph_parse.hpp"
#include "platform/graphics_context.hpp"
#include "render/renderer.hpp"
#include "scene/animation.hpp"
#include "scene/bounds.hpp"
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

// What a frame of CesiumMan draws: the mesh as stored (Skin components removed, unskinned), the
// bind pose skinned on the GPU (the file's node transforms; the same pixels as `stored`), the pose
// at 1 s skinned on the GPU, or that pose skinned here on the CPU into the mesh and drawn
// unskinned (the same pixels as `walk`, the joints' work done before the frame).
enum class Pose { stored, bind, walk, walk_baked };

// The glTF skinning formula on the CPU (the eight influences, normals by the inverse transpose,
// tangents by the linear part), written into the mesh; the entity's Skin is removed after. The
// mesh keeps the skinned pose's (conservative) box, so the shadow fit is the skinned frame's.
void bake_skins(Scene& scene) {
    const Bounds skinned_box = world_bounds(scene);
    std::vector<Entity> skinned;
    scene.world.view<Skin, MeshRenderer>().each([&](Entity e, const Skin&, const MeshRenderer&) { skinned.push_back(e); });
    for (Entity e : skinned) {
        const Skin& skin = scene.world.get<Skin>(e);
        MeshData& m = scene.meshes[scene.world.get<MeshRenderer>(e).mesh];
        for (std::size_t v = 0; v < m.vertex_count(); ++v) {
            glm::mat4 s(0.0f);
            for (int k = 0; k < 4; ++k) {
                s += m.weights0[v][k] * skin.joint_matrices[m.joints0[v][k]];
                if (!m.joints1.empty()) s += m.weights1[v][k] * skin.joint_matrices[m.joints1[v][k]];
            }
            m.positions[v] = glm::vec3(s * glm::vec4(m.positions[v], 1.0f));
            if (!m.normals.empty()) m.normals[v] = glm::normalize(glm::transpose(glm::inverse(glm::mat3(s))) * m.normals[v]);
            if (!m.tangents.empty())
                m.tangents[v] = glm::vec4(glm::normalize(glm::mat3(s) * glm::vec3(m.tangents[v])), m.tangents[v].w);
        }
        m.displacement_normals.clear();
        const glm::mat4 to_mesh = glm::inverse(scene.world.get<WorldTransform>(e).matrix);
        m.bounds_min = glm::vec3(std::numeric_limits<float>::max());
        m.bounds_max = glm::vec3(-std::numeric_limits<float>::max());
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec3 world(corner & 1 ? skinned_box.hi.x : skinned_box.lo.x,
                                  corner & 2 ? skinned_box.hi.y : skinned_box.lo.y,
                                  corner & 4 ? skinned_box.hi.z : skinned_box.lo.z);
            const glm::vec3 local(to_mesh * glm::vec4(world, 1.0f));
            m.bounds_min = glm::min(m.bounds_min, local);
            m.bounds_max = glm::max(m.bounds_max, local);
        }
        scene.world.remove<Skin>(e);
    }
}

// `shadows`: every light casts (as --shadows does; CesiumMan's default key light does not), so
// the shadow pass draws the character too.
FrameScene& frame_scene(Pose pose, bool shadows = false) {
    static std::unique_ptr<HeadlessContext> context = create_headless_context({{1280, 720}, false});
    static std::map<std::pair<Pose, bool>, std::unique_ptr<FrameScene>> cache;
    auto& slot = cache[{pose, shadows}];
    if (!slot) {
        slot = std::make_unique<FrameScene>();
        slot->scene = scene_from_gltf(kCesiumMan);
        if (pose == Pose::walk || pose == Pose::walk_baked) choose_animation(slot->scene.world, AnimationChoice{"0", 1.0f});
        pose_scene(slot->scene);
        if (pose == Pose::walk_baked) bake_skins(slot->scene);
        if (shadows) slot->scene.world.view<Light>().each([](Entity, Light& light) { light.cast_shadows = true; });
        if (pose == Pose::stored) {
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
    FrameScene& s = frame_scene(state.range(0) != 0 ? Pose::walk : Pose::stored);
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

double process_cpu_ms() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

double median_of(std::vector<double> xs) {
    if (xs.empty()) return 0.0;
    std::sort(xs.begin(), xs.end());
    const std::size_t n = xs.size();
    return n % 2 ? xs[n / 2] : 0.5 * (xs[n / 2 - 1] + xs[n / 2]);
}

// Arg 0 (pair): 0 bind vs stored, 1 walk vs walk_baked, 2 walk vs stored; arg 1: the key light
// casts a shadow (a shadow pass that skins too).
void BM_SkinningOverhead(benchmark::State& state) {
    if (!std::filesystem::exists(kCesiumMan)) {
        state.SkipWithError("no glTF samples (../shared/gltf-samples)");
        return;
    }
    static const std::pair<Pose, Pose> pairs[] = {{Pose::stored, Pose::bind},
                                                  {Pose::walk_baked, Pose::walk},
                                                  {Pose::stored, Pose::walk}};
    const auto [base, skinned] = pairs[state.range(0)];
    const bool shadows = state.range(1) != 0;
    FrameScene* scenes[2] = {&frame_scene(base, shadows), &frame_scene(skinned, shadows)};
    FrameSettings settings;
    settings.view = scenes[0]->scene.view;
    std::vector<double> cpu[2], real[2], cpu_ratio, real_ratio;
    bool skinned_first = false;
    for (auto _ : state) {
        double c[2] = {}, r[2] = {};
        for (int k = 0; k < 2; ++k) {
            const int which = (k == 0) == skinned_first ? 1 : 0;
            const double c0 = process_cpu_ms();
            const auto t0 = std::chrono::steady_clock::now();
            scenes[which]->renderer->render(scenes[which]->scene, settings);
            glFinish();
            r[which] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            c[which] = process_cpu_ms() - c0;
        }
        for (int which = 0; which < 2; ++which) {
            cpu[which].push_back(c[which]);
            real[which].push_back(r[which]);
        }
        cpu_ratio.push_back(c[1] / c[0] - 1.0);
        real_ratio.push_back(r[1] / r[0] - 1.0);
        skinned_first = !skinned_first;
    }
    // How alike the two frames are: pixels whose colour differs by more than 2/255 in a channel
    // (0 for pairs 0 and 1 means the skinning is all that differs).
    std::vector<std::uint8_t> images[2];
    for (int which = 0; which < 2; ++which) {
        scenes[which]->renderer->render(scenes[which]->scene, settings);
        images[which] = scenes[which]->renderer->read_output();
    }
    double differing = 0.0;
    for (std::size_t i = 0; i + 3 < images[0].size() && images[0].size() == images[1].size(); i += 4) {
        int worst = 0;
        for (std::size_t c = 0; c < 3; ++c) worst = std::max(worst, std::abs(images[0][i + c] - images[1][i + c]));
        if (worst > 2) differing += 1.0;
    }
    state.counters["differing_pixels"] = differing;
    state.counters["base_cpu_ms"] = median_of(cpu[0]);
    state.counters["skinned_cpu_ms"] = median_of(cpu[1]);
    state.counters["base_real_ms"] = median_of(real[0]);
    state.counters["skinned_real_ms"] = median_of(real[1]);
    state.counters["overhead_cpu_pct"] = 100.0 * median_of(cpu_ratio);
    state.counters["overhead_real_pct"] = 100.0 * median_of(real_ratio);
}
BENCHMARK(BM_SkinningOverhead)
    ->ArgNames({"pair", "shadows"})
    ->ArgsProduct({{0, 1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0)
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
