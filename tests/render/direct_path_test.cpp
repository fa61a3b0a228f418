// The direct path (graph/direct_path.hpp) draws the tone-mapped, sRGB-encoded colour straight
// into the output; the full graph stores linear HDR in rgba16f and tone-maps it in a second
// pass. Both must give the same image within 1/255 (the float16 rounding of the HDR target is
// the only difference), for every shipped scene, every view and every analytic tone mapper,
// so no golden changes. Frames the direct path cannot draw must take the full graph.
#include "render_fixture.hpp"

#include <cstdlib>

#include "graph/pass_graph_parse.hpp"
#include "render/output_texture.hpp"
#include "scene/gltf_scene.hpp"

namespace eclat::test {
namespace {

constexpr glm::ivec2 kSize{160, 90};

RenderedImage render_with(Scene& scene, const FrameSettings& settings, bool direct) {
    OffscreenRequest request;
    request.size = kSize;
    request.frame = settings;
    request.frame.direct_path = direct;
    return shared_renderer().render(scene, request);
}

// The largest channel difference between the two images (alpha included).
int max_difference(const RenderedImage& a, const RenderedImage& b) {
    int worst = 0;
    for (std::size_t i = 0; i < a.rgba8.size(); ++i) worst = std::max(worst, std::abs(int(a.rgba8[i]) - int(b.rgba8[i])));
    return worst;
}

void expect_paths_agree(Scene& scene, const FrameSettings& settings, const std::string& what) {
    RenderedImage full = render_with(scene, settings, false);
    RenderedImage direct = render_with(scene, settings, true);
    ASSERT_FALSE(full.direct) << what;
    ASSERT_TRUE(direct.direct) << what << ": the frame did not take the direct path";
    ASSERT_EQ(full.rgba8.size(), direct.rgba8.size());
    EXPECT_LE(max_difference(full, direct), 1) << what;
}

class ShippedScenes : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScenes, DirectEqualsFullGraphInEveryViewAndToneMapper) {
    Scene scene = load_scene(source_path("scenes/" + GetParam() + ".json"));
    for (const std::string& name : view_mode_names()) {
        const ViewMode view = *parse_view_mode(name);
        if (view == ViewMode::tbn) continue;  // its lines are a view-only pass: the full graph draws it (below)
        FrameSettings settings;
        settings.view = view;
        expect_paths_agree(scene, settings, GetParam() + " --view " + name);
    }
    for (ToneMapper mapper : {ToneMapper::neutral, ToneMapper::aces, ToneMapper::agx}) {
        FrameSettings settings;
        settings.display = {1.0f, mapper};  // one stop up, so the curves' shoulders are reached
        expect_paths_agree(scene, settings, GetParam() + " --tonemap " + tone_mapper_name(mapper) + " --exposure 1");
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedScenes,
                         ::testing::Values("showcase", "gltf/blender-lab", "lab/phong", "lab/ao", "lab/height",
                                           "lab/normal-mapping", "lab/all-maps", "lab/tessellated", "lab/mirror-uv",
                                           "lab/shadows", "lab/spot", "lab/density-high", "lab/density-low"),
                         [](const auto& test_info) {
                             std::string name = test_info.param;
                             for (char& ch : name)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return name;
                         });

TEST(DirectPath, RealSampleAgrees) {
    std::filesystem::path file = source_path("../shared/gltf-samples/DamagedHelmet/glTF-Binary/DamagedHelmet.glb");
    if (!std::filesystem::exists(file))
        GTEST_SKIP() << "no glTF sample at " << file.string() << " (../shared is outside the repo)";
    Scene scene = scene_from_gltf(file);
    expect_paths_agree(scene, FrameSettings{}, "DamagedHelmet");
}

// The direct path on an output texture (OffscreenRenderer's, render/output_texture.hpp) draws
// through an sRGB view and leaves the encode to the target; on the context's own renderbuffer,
// which takes no view, its shader encodes exactly. The two, and the full graph, agree within
// 1/255 (llvmpipe's encode rounds some values one step away from pow()); a data view goes out
// unencoded on both, byte for byte.
class SrgbTarget : public ::testing::TestWithParam<std::string> {};

TEST_P(SrgbTarget, TargetEncodeAgreesWithShaderEncodeAndFullGraph) {
    constexpr glm::ivec2 size{320, 180};
    Scene scene = load_scene(source_path("scenes/" + GetParam() + ".json"));
    HeadlessContext& context = shared_renderer().context();
    context.resize(size);
    OutputTexture texture(context, size);
    Renderer on_texture(texture, load_pass_graph(scene.pipeline));
    Renderer on_renderbuffer(context, load_pass_graph(scene.pipeline));
    on_texture.upload(scene);
    on_renderbuffer.upload(scene);
    auto draw = [&](Renderer& renderer, FrameSettings settings, bool direct) {
        settings.direct_path = direct;
        renderer.render(scene, settings);
        return renderer.read_output();
    };
    auto worst = [](const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
        int w = 0;
        for (std::size_t i = 0; i < a.size(); ++i) w = std::max(w, std::abs(int(a[i]) - int(b[i])));
        return w;
    };
    for (ViewMode view : {ViewMode::lit, ViewMode::diffuse, ViewMode::normal, ViewMode::uv}) {
        FrameSettings settings;
        settings.view = view;
        const std::string what = GetParam() + " --view " + view_mode_name(view);
        const std::vector<std::uint8_t> target_encoded = draw(on_texture, settings, true);
        ASSERT_TRUE(on_texture.last_frame_srgb_target()) << what;
        const std::vector<std::uint8_t> shader_encoded = draw(on_renderbuffer, settings, true);
        ASSERT_TRUE(on_renderbuffer.last_frame_direct()) << what;
        ASSERT_FALSE(on_renderbuffer.last_frame_srgb_target()) << what;
        const std::vector<std::uint8_t> full = draw(on_texture, settings, false);
        ASSERT_FALSE(on_texture.last_frame_srgb_target()) << what;
        ASSERT_EQ(target_encoded.size(), full.size());
        ASSERT_EQ(shader_encoded.size(), full.size());
        EXPECT_LE(worst(target_encoded, shader_encoded), 1) << what;
        EXPECT_LE(worst(target_encoded, full), 1) << what;
        const bool data = is_data_view(view);
        if (data) EXPECT_EQ(target_encoded, shader_encoded) << what << ": a data view must go out unencoded";
        else EXPECT_NE(target_encoded, std::vector<std::uint8_t>(target_encoded.size(), 0)) << what << ": nothing drawn";
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, SrgbTarget, ::testing::Values("lab/phong", "showcase", "lab/all-maps"), scene_param_name);

// What the direct path cannot draw goes through the full graph, and looks as before.
TEST(DirectPath, FallsBackWhereItMust) {
    Scene scene = load_scene(source_path("scenes/lab/normal-mapping.json"));
    FrameSettings tbn;
    tbn.view = ViewMode::tbn;  // forward's "tbn-lines" pass draws into the HDR target
    EXPECT_FALSE(render_with(scene, tbn, true).direct);

    OffscreenRequest linear;  // an EXR needs the HDR target itself
    linear.size = kSize;
    linear.want_linear = true;
    RenderedImage with_linear = shared_renderer().render(scene, linear);
    EXPECT_FALSE(with_linear.direct);
    EXPECT_EQ(with_linear.linear_rgba.size(), std::size_t(kSize.x) * kSize.y * 4);

    // A blended material: blending onto tone-mapped colours would differ from blending in linear.
    Scene blended = load_scene(source_path("scenes/lab/phong.json"));
    ASSERT_FALSE(blended.materials.empty());
    blended.materials[0].alpha_mode = AlphaMode::blend;
    blended.materials[0].base_color.a = 0.5f;
    EXPECT_FALSE(render_with(blended, FrameSettings{}, true).direct);

    // Graphs without a direct path (deferred) never take it.
    OffscreenRequest deferred;
    deferred.size = kSize;
    deferred.pipeline = source_path("scenes/pipelines/deferred.json");
    EXPECT_FALSE(shared_renderer().render(scene, deferred).direct);
}

}  // namespace
}  // namespace eclat::test
