// Forward and deferred renders of one scene must agree: both pipelines call the same
// phong_lighting() (shaders/include/lighting.glsl), the deferred one on G-buffer values. The
// issue's bar: mean colour difference below 1/255, and no pixel off by more than 4/255 outside
// edges (where the G-buffer's one sample per pixel meets different geometry than the forward
// pass's interpolants would, and derivatives straddle two surfaces).
#include "render_fixture.hpp"

#include <cstdio>

#include "scene/animation.hpp"
#include "scene/gltf_scene.hpp"

namespace eclat::test {
namespace {

constexpr glm::ivec2 kSize{480, 270};

RenderedImage render_pipeline(Scene& scene, const std::string& name) {
    update_world_transforms(scene.world);
    OffscreenRequest request;
    request.size = kSize;
    request.frame.view = scene.view;
    request.pipeline = source_path("scenes/pipelines/" + name + ".json");
    return shared_renderer().render(scene, request);
}

// A pixel is on an edge when a neighbour in either image differs from it by more than 24/255 in
// some channel: silhouettes, shadow borders and texture discontinuities.
bool on_edge(const std::vector<std::uint8_t>& img, int x, int y) {
    auto at = [&](int px, int py, int c) { return int(img[(static_cast<std::size_t>(py) * kSize.x + px) * 4 + c]); };
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            int nx = std::clamp(x + dx, 0, kSize.x - 1), ny = std::clamp(y + dy, 0, kSize.y - 1);
            for (int c = 0; c < 3; ++c)
                if (std::abs(at(nx, ny, c) - at(x, y, c)) > 24) return true;
        }
    return false;
}

void expect_pipelines_agree(Scene& scene, const std::string& what) {
    RenderedImage forward = render_pipeline(scene, "forward");
    RenderedImage deferred = render_pipeline(scene, "deferred");
    ASSERT_EQ(forward.rgba8.size(), deferred.rgba8.size());
    double sum = 0.0;
    int worst = 0, edges = 0, over = 0;
    for (int y = 0; y < kSize.y; ++y)
        for (int x = 0; x < kSize.x; ++x) {
            bool edge = on_edge(forward.rgba8, x, y) || on_edge(deferred.rgba8, x, y);
            edges += edge;
            for (int c = 0; c < 3; ++c) {
                std::size_t i = (static_cast<std::size_t>(y) * kSize.x + x) * 4 + c;
                int d = std::abs(int(forward.rgba8[i]) - int(deferred.rgba8[i]));
                sum += d;
                if (!edge) {
                    worst = std::max(worst, d);
                    over += d > 4;
                }
            }
        }
    double mean = sum / (3.0 * kSize.x * kSize.y);
    double edge_fraction = double(edges) / (kSize.x * kSize.y);
    EXPECT_LT(mean, 1.0) << what << ": mean difference " << mean << "/255";
    EXPECT_LE(worst, 4) << what << ": " << over << " channel values off by more than 4/255 outside edges";
    // The edge rule must not excuse the whole image (lab/mirror-uv, all fine bumps, has 26 %).
    EXPECT_LT(edge_fraction, 0.3) << what << ": " << edge_fraction * 100 << "% of pixels counted as edges";
    std::printf("%s: mean %.4f/255, max %d/255 outside edges, %.1f%% edge pixels\n", what.c_str(), mean, worst,
                edge_fraction * 100.0);
}

class LabScenes : public ::testing::TestWithParam<std::string> {};

TEST_P(LabScenes, ForwardEqualsDeferred) {
    Scene scene = load_scene(source_path("scenes/" + GetParam() + ".json"));
    expect_pipelines_agree(scene, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Scenes, LabScenes, ::testing::ValuesIn(shipped_scene_names()), scene_param_name);

// Two real samples: a normal-mapped mirror test and blended materials (drawn forward on top of
// the deferred lighting).
class GltfSamples : public ::testing::TestWithParam<std::string> {};

TEST_P(GltfSamples, ForwardEqualsDeferred) {
    std::filesystem::path file = source_path("../shared/gltf-samples/" + GetParam());
    if (!std::filesystem::exists(file))
        GTEST_SKIP() << "no glTF sample at " << file.string() << " (../shared is outside the repo)";
    Scene scene = scene_from_gltf(file);
    expect_pipelines_agree(scene, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Samples, GltfSamples,
                         ::testing::Values("NormalTangentMirrorTest/glTF-Binary/NormalTangentMirrorTest.glb",
                                           "AlphaBlendModeTest/glTF-Binary/AlphaBlendModeTest.glb"),
                         [](const auto& test_info) { return test_info.param.substr(0, test_info.param.find('/')); });

// Animated meshes on every path (issue 11 item 5): skinned (CesiumMan) and morphed
// (AnimatedMorphCube) samples posed at a chosen time draw alike forward and deferred, and the
// debug pipeline's normal view equals the forward one, so the G-buffer and debug passes deform
// as the forward pass does.
struct AnimatedSample {
    std::string file;
    float time;
};

class AnimatedSamples : public ::testing::TestWithParam<AnimatedSample> {};

Scene posed_sample(const AnimatedSample& sample) {
    Scene scene = scene_from_gltf(source_path("../shared/gltf-samples/" + sample.file));
    choose_animation(scene.world, AnimationChoice{"0", sample.time});
    pose_scene(scene);
    return scene;
}

TEST_P(AnimatedSamples, ForwardEqualsDeferredAndDebugNormalsEqualForward) {
    const AnimatedSample& sample = GetParam();
    if (!std::filesystem::exists(source_path("../shared/gltf-samples/" + sample.file)))
        GTEST_SKIP() << "no glTF sample " << sample.file << " (../shared is outside the repo)";
    Scene posed = posed_sample(sample);
    Scene rest = scene_from_gltf(source_path("../shared/gltf-samples/" + sample.file));
    // The pose must change the image, or agreeing pipelines would prove nothing about deforming.
    RenderedImage posed_forward = render_pipeline(posed, "forward");
    RenderedImage rest_forward = render_pipeline(rest, "forward");
    ASSERT_NE(posed_forward.rgba8, rest_forward.rgba8) << sample.file << ": the pose at " << sample.time << " s changes nothing";
    expect_pipelines_agree(posed, sample.file);

    OffscreenRequest forward;
    forward.size = kSize;
    forward.frame.view = ViewMode::normal;
    forward.pipeline = source_path("scenes/pipelines/forward.json");
    OffscreenRequest debug;
    debug.size = kSize;
    debug.pipeline = source_path("scenes/pipelines/debug.json");
    RenderedImage a = shared_renderer().render(posed, forward);
    RenderedImage b = shared_renderer().render(posed, debug);
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.rgba8.size(); ++i) differing += std::abs(int(a.rgba8[i]) - int(b.rgba8[i])) > 1;
    EXPECT_EQ(differing, 0u) << sample.file << ": debug.json's normal view differs from forward's";
}

INSTANTIATE_TEST_SUITE_P(Samples, AnimatedSamples,
                         ::testing::Values(AnimatedSample{"CesiumMan/glTF-Binary/CesiumMan.glb", 1.1f},
                                           AnimatedSample{"AnimatedMorphCube/glTF-Binary/AnimatedMorphCube.glb", 0.6f}),
                         [](const auto& test_info) { return test_info.param.file.substr(0, test_info.param.file.find('/')); });

// debug.json draws each data view with its own program (chosen by switching passes on and off);
// each must show what the forward pipeline's --view shows.
TEST(DebugPipeline, EachViewPassEqualsTheForwardView) {
    Scene scene = load_scene(source_path("scenes/lab/normal-mapping.json"));
    update_world_transforms(scene.world);
    for (ViewMode view : {ViewMode::normal, ViewMode::uv, ViewMode::tangent, ViewMode::ao}) {
        std::string name = view_mode_name(view);
        OffscreenRequest forward;
        forward.size = kSize;
        forward.frame.view = view;
        forward.pipeline = source_path("scenes/pipelines/forward.json");
        OffscreenRequest debug;
        debug.size = kSize;
        debug.pipeline = source_path("scenes/pipelines/debug.json");
        if (view != ViewMode::normal) debug.pass_enabled = {{"normal", false}, {name, true}};
        RenderedImage a = shared_renderer().render(scene, forward);
        RenderedImage b = shared_renderer().render(scene, debug);
        std::size_t differing = 0;
        for (std::size_t i = 0; i < a.rgba8.size(); ++i) differing += std::abs(int(a.rgba8[i]) - int(b.rgba8[i])) > 1;
        EXPECT_EQ(differing, 0u) << name;
    }
}

TEST(DebugPipeline, UnknownPassNameIsAnErrorWithASuggestion) {
    Scene scene = load_scene(source_path("scenes/lab/phong.json"));
    OffscreenRequest request;
    request.size = {64, 64};
    request.pipeline = source_path("scenes/pipelines/debug.json");
    request.pass_enabled = {{"nromal", false}};
    try {
        shared_renderer().render(scene, request);
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no pass 'nromal' (did you mean 'normal'?)"), std::string::npos) << e.what();
    }
}

// The G-buffer holds no UVs or tangents: deferred refuses those views instead of drawing lit.
TEST(DeferredPipeline, RefusesViewsItsGBufferCannotShow) {
    Scene scene = load_scene(source_path("scenes/lab/phong.json"));
    OffscreenRequest request;
    request.size = {64, 64};
    request.pipeline = source_path("scenes/pipelines/deferred.json");
    request.frame.view = ViewMode::uv;
    try {
        shared_renderer().render(scene, request);
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("deferred.json: this pipeline cannot show the view 'uv'"), std::string::npos)
            << e.what();
    }
    request.frame.view = ViewMode::normal;
    EXPECT_NO_THROW(shared_renderer().render(scene, request));
}

}  // namespace
}  // namespace eclat::test
