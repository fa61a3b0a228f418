// The editor's passes (graph/editor_passes.hpp) on the shipped pass graphs: Renderer::pick finds
// the entity drawn at a pixel (instanced meshes included) and nothing on the background; the
// selection outline changes exactly the 2-pixel band around the selected entities and leaves
// every other byte as the frame without a selection; with nothing selected, a graph with the
// editor passes draws the same bytes as the graph without them; GPU timings list the compiled
// passes in order with a time for each pass that ran.
#include <cstdio>
#include <set>

#include "graph/editor_passes.hpp"
#include "graph/pass_graph_parse.hpp"
#include "graph/pass_switches.hpp"
#include "render/frame/frame_builder.hpp"
#include "scene/animation.hpp"
#include "scene/gltf_scene.hpp"
#include "render_fixture.hpp"

namespace eclat::test {
namespace {

constexpr glm::ivec2 kSize{160, 120};

struct Shapes {
    Scene scene;
    Entity left, middle, right, instanced;
    std::vector<glm::vec3> centres;  // world positions, parallel to `entities`
    std::vector<Entity> entities;
};

Material coloured(glm::vec3 colour) {
    Material m;
    m.base_color = glm::vec4(colour, 1.0f);
    m.phong = PhongParameters{0.2f, 0.7f, 0.4f, 16.0f};
    return m;
}

// Three shapes in a row and one mesh drawn twice through EXT_mesh_gpu_instancing-style
// instances, lit by a shadow-casting sun, seen from +Z.
Shapes make_shapes() {
    Shapes s;
    s.scene = empty_scene();
    s.scene.camera.position = {0, 0, 8};
    s.scene.camera.target = {0, 0, 0};
    s.scene.ambient = {glm::vec3(1.0f), 0.3f};
    s.left = add_mesh(s.scene, make_uv_sphere(32, 16, 0.6f), coloured({0.8f, 0.2f, 0.2f}), {-2.2f, 0.8f, 0.0f});
    s.middle = add_mesh(s.scene, make_cube(1.0f), coloured({0.2f, 0.8f, 0.2f}), {0.0f, 0.0f, 0.0f});
    s.right = add_mesh(s.scene, make_uv_sphere(32, 16, 0.6f), coloured({0.2f, 0.2f, 0.8f}), {2.2f, -0.8f, 0.0f});
    s.instanced = add_mesh(s.scene, make_cube(0.6f), coloured({0.8f, 0.8f, 0.2f}));
    const glm::vec3 a{-2.0f, -1.6f, 0.0f}, b{2.0f, 1.6f, 0.0f};
    s.scene.world.emplace<Instances>(s.instanced,
                                     Instances{{glm::translate(glm::mat4(1.0f), a), glm::translate(glm::mat4(1.0f), b)}});
    s.entities = {s.left, s.middle, s.right, s.instanced, s.instanced};
    s.centres = {{-2.2f, 0.8f, 0.0f}, {0, 0, 0}, {2.2f, -0.8f, 0.0f}, a, b};
    Light sun;
    sun.direction = glm::normalize(glm::vec3(-0.3f, -0.4f, -1.0f));
    sun.cast_shadows = true;
    add_light(s.scene, sun);
    update_world_transforms(s.scene.world);
    return s;
}

// Top-left pixel coordinates of a world position, as the camera projects it.
glm::ivec2 screen_of(const Scene& scene, glm::vec3 world) {
    glm::vec4 clip = camera_projection(scene.camera, kSize) * camera_view(scene.camera) * glm::vec4(world, 1.0f);
    glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {static_cast<int>((ndc.x * 0.5f + 0.5f) * kSize.x), static_cast<int>((0.5f - ndc.y * 0.5f) * kSize.y)};
}

PassGraph shipped(const std::string& name) { return load_pass_graph(source_path("scenes/pipelines/" + name + ".json")); }

struct Drawn {
    std::vector<std::uint8_t> rgba8;
    std::vector<float> linear;
};

Drawn draw(Renderer& renderer, const Scene& scene, const FrameSettings& settings = {}) {
    shared_renderer().context().resize(kSize);
    renderer.upload(scene);
    // The linear image is the full graph's HDR target, which the direct path (graph/direct_path.hpp)
    // never draws; both graphs compared here then draw the same passes.
    FrameSettings full = settings;
    full.direct_path = false;
    renderer.render(scene, full);
    // A frame presented: the GPU is done with it before the next one starts (as after a swap
    // with vsync), so the next render() finds its timer queries available.
    glFinish();
    Drawn f{renderer.read_output(), {}};
    if (!renderer.graph().linear_output.empty()) f.linear = renderer.read_linear_output();
    return f;
}

class EditorPasses : public ::testing::TestWithParam<std::string> {};

TEST_P(EditorPasses, PickReturnsTheEntityAtEachShapesCentreAndNothingOnTheBackground) {
    Shapes s = make_shapes();
    Renderer renderer(shared_renderer().context(), with_editor_passes(shipped(GetParam())));
    draw(renderer, s.scene);
    for (std::size_t i = 0; i < s.entities.size(); ++i) {
        const glm::ivec2 p = screen_of(s.scene, s.centres[i]);
        std::optional<Entity> picked = renderer.pick(p);
        ASSERT_TRUE(picked.has_value()) << "shape " << i << " at " << p.x << "," << p.y;
        EXPECT_EQ(*picked, s.entities[i]) << "shape " << i << ": picked " << to_string(*picked);
    }
    for (glm::ivec2 corner : {glm::ivec2(1, 1), glm::ivec2(kSize.x - 2, 1), glm::ivec2(1, kSize.y - 2), kSize - 2})
        EXPECT_FALSE(renderer.pick(corner).has_value()) << corner.x << "," << corner.y;
    // Outside the output: nothing, not an error.
    EXPECT_FALSE(renderer.pick({-1, 5}).has_value());
    EXPECT_FALSE(renderer.pick({5, kSize.y}).has_value());
}

TEST_P(EditorPasses, WithNothingSelectedTheImageIsByteIdenticalToTheGraphWithoutEditorPasses) {
    Shapes s = make_shapes();
    Renderer plain(shared_renderer().context(), shipped(GetParam()));
    Renderer editor(shared_renderer().context(), with_editor_passes(shipped(GetParam())));
    FrameSettings settings;
    const Drawn a = draw(plain, s.scene, settings);
    const Drawn b = draw(editor, s.scene, settings);
    ASSERT_EQ(a.rgba8.size(), b.rgba8.size());
    EXPECT_TRUE(a.rgba8 == b.rgba8) << "the editor passes changed the output with an empty selection";
    EXPECT_TRUE(a.linear == b.linear) << "the editor passes changed linearOutput";
}

TEST_P(EditorPasses, OutlineChangesExactlyTheTwoPixelBandAroundTheSelection) {
    Shapes s = make_shapes();
    Renderer renderer(shared_renderer().context(), with_editor_passes(shipped(GetParam())));
    FrameSettings settings;
    const Drawn before = draw(renderer, s.scene, settings);
    settings.selected = {s.left, s.instanced};
    const Drawn after = draw(renderer, s.scene, settings);

    // Which pixels show a selected entity, from the ID pass itself.
    std::vector<char> selected(static_cast<std::size_t>(kSize.x * kSize.y), 0);
    for (int y = 0; y < kSize.y; ++y)
        for (int x = 0; x < kSize.x; ++x) {
            std::optional<Entity> e = renderer.pick({x, y});
            selected[static_cast<std::size_t>(y * kSize.x + x)] = e && (*e == s.left || *e == s.instanced);
        }
    auto is_selected = [&](int x, int y) {
        return x >= 0 && y >= 0 && x < kSize.x && y < kSize.y && selected[static_cast<std::size_t>(y * kSize.x + x)];
    };
    int band = 0, wrong_band = 0, changed_elsewhere = 0;
    for (int y = 0; y < kSize.y; ++y)
        for (int x = 0; x < kSize.x; ++x) {
            bool near = false;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx)
                    if (dx * dx + dy * dy <= 4 && is_selected(x + dx, y + dy)) near = true;
            const bool in_band = near && !is_selected(x, y);
            const std::size_t i = static_cast<std::size_t>(y * kSize.x + x) * 4;
            if (in_band) {
                ++band;
                // editor_outline.frag's colour (1, 0.6, 0.1), stored unencoded in the RGBA8 output.
                const bool outline = after.rgba8[i] == 255 && std::abs(int(after.rgba8[i + 1]) - 153) <= 1 &&
                                     std::abs(int(after.rgba8[i + 2]) - 26) <= 1;
                wrong_band += !outline;
            } else {
                for (int c = 0; c < 4; ++c) changed_elsewhere += after.rgba8[i + c] != before.rgba8[i + c];
            }
        }
    // Two spheres' worth of silhouette (each ~11 px across), so a band of a few hundred pixels.
    EXPECT_GT(band, 150);
    EXPECT_EQ(wrong_band, 0) << "of " << band << " band pixels";
    EXPECT_EQ(changed_elsewhere, 0) << "channel values changed away from the outline band";
    // The linear image is what the lighting computed: the outline never reaches it.
    EXPECT_TRUE(before.linear == after.linear);
}

INSTANTIATE_TEST_SUITE_P(Pipelines, EditorPasses,
                         ::testing::Values("forward", "deferred", "forward-fxaa", "deferred-fxaa", "debug"),
                         [](const auto& test_info) {
                             std::string name = test_info.param;
                             for (char& c : name)
                                 if (c == '-') c = '_';
                             return name;
                         });

TEST(EditorPassTimings, ListTheCompiledOrderWithATimeForEveryPassThatRan) {
    Shapes s = make_shapes();
    PassGraph graph = with_editor_passes(shipped("forward"));
    set_passes_enabled(graph, {{std::string(kEditorOutlinePass), false}});
    Renderer renderer(shared_renderer().context(), std::move(graph));
    FrameSettings settings;
    draw(renderer, s.scene, settings);
    EXPECT_TRUE(renderer.pass_timings().empty()) << "no frame was measured";

    settings.gpu_timings = true;
    draw(renderer, s.scene, settings);
    EXPECT_TRUE(renderer.pass_timings().empty()) << "frame N's queries are read at frame N + 1, not at once";
    draw(renderer, s.scene, settings);
    const std::vector<PassTiming>& timings = renderer.pass_timings();

    const CompiledPassGraph& compiled = renderer.compiled();
    ASSERT_EQ(timings.size(), renderer.graph().passes.size());
    for (std::size_t i = 0; i < compiled.order.size(); ++i)
        EXPECT_EQ(timings[i].name, compiled.pass_names[static_cast<std::size_t>(compiled.order[i])]) << i;
    std::set<std::string> ran;
    for (const PassTiming& t : timings) {
        std::printf("%s: %.4f ms%s\n", t.name.c_str(), t.gpu_ms, t.enabled ? "" : " (did not run)");
        if (t.enabled) {
            EXPECT_GT(t.gpu_ms, 0.0) << t.name;
            EXPECT_LT(t.gpu_ms, 10000.0) << t.name;
            ran.insert(t.name);
        } else {
            EXPECT_EQ(t.gpu_ms, 0.0) << t.name;
        }
    }
    // Shadow map, lit pass, tone mapping and the ID pass ran; the TBN lines run only in the tbn
    // view, and the switched-off outline not at all (it is listed after the compiled order).
    EXPECT_EQ(ran, (std::set<std::string>{"shadow-map", "forward", "tonemap", std::string(kEditorIdPass)}));
    EXPECT_EQ(timings.back().name, kEditorOutlinePass);
    EXPECT_FALSE(timings.back().enabled);
    // Picking does not need the outline: the ID resource is a root of the graph.
    EXPECT_EQ(renderer.pick(screen_of(s.scene, s.centres[1])), std::optional<Entity>(s.middle));
}

TEST(EditorPassTimings, DisabledPassRunningAsACopyIsTimedButReportedDisabled) {
    Shapes s = make_shapes();
    PassGraph graph = shipped("forward-fxaa");
    set_passes_enabled(graph, {{"fxaa", false}});
    Renderer renderer(shared_renderer().context(), std::move(graph));
    FrameSettings settings;
    settings.gpu_timings = true;
    draw(renderer, s.scene, settings);
    draw(renderer, s.scene, settings);
    bool found = false;
    for (const PassTiming& t : renderer.pass_timings()) {
        if (t.name != "fxaa") continue;
        found = true;
        EXPECT_FALSE(t.enabled);
        EXPECT_GT(t.gpu_ms, 0.0) << "its copy ran";
    }
    EXPECT_TRUE(found);
}

// A skinned mesh picks where it is drawn: with the pose moving the legs, the pixels the ID pass
// covers are the pixels the lit pass covers (the normal view: never black where a surface is),
// and the pose moved more of them than that comparison lets through.
TEST(EditorPasses, SkinnedMeshPicksWhereThePoseDrawsIt) {
    const std::filesystem::path file = std::filesystem::path(ECLAT_SOURCE_DIR) / ".." / "shared" / "gltf-samples" /
                                       "CesiumMan/glTF-Binary/CesiumMan.glb";
    if (!std::filesystem::exists(file)) GTEST_SKIP() << "no glTF samples at " << file.parent_path();
    Scene scene = scene_from_gltf(file);
    float duration = 0.0f;
    scene.world.view<AnimationPlayer>().each([&](Entity, const AnimationPlayer& p) { duration = (*p.clips)[0].duration; });
    ASSERT_GT(duration, 0.0f);
    Renderer renderer(shared_renderer().context(), with_editor_passes(shipped("forward")));
    FrameSettings settings;
    settings.view = ViewMode::normal;
    auto coverage = [&](float t, std::vector<char>& drawn, std::vector<char>& picked) {
        choose_animation(scene.world, AnimationChoice{"0", t});
        pose_scene(scene);
        const Drawn image = draw(renderer, scene, settings);
        drawn.assign(static_cast<std::size_t>(kSize.x * kSize.y), 0);
        picked = drawn;
        for (int y = 0; y < kSize.y; ++y)
            for (int x = 0; x < kSize.x; ++x) {
                const std::size_t i = static_cast<std::size_t>(y * kSize.x + x);
                drawn[i] = image.rgba8[i * 4] || image.rgba8[i * 4 + 1] || image.rgba8[i * 4 + 2];
                const std::optional<Entity> e = renderer.pick({x, y});
                picked[i] = e && scene.world.has<Skin>(*e);
            }
    };
    auto differ = [](const std::vector<char>& a, const std::vector<char>& b) {
        int n = 0;
        for (std::size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
        return n;
    };
    std::vector<char> rest_drawn, rest_picked, drawn, picked;
    coverage(0.0f, rest_drawn, rest_picked);
    coverage(0.35f * duration, drawn, picked);
    int covered = 0;
    for (char c : drawn) covered += c;
    ASSERT_GT(covered, 200) << "the figure fills part of the frame";
    const int tolerance = covered / 100;  // silhouette pixels the two programs may round apart
    EXPECT_LE(differ(drawn, picked), tolerance) << "posed: ID coverage vs drawn coverage, of " << covered;
    EXPECT_LE(differ(rest_drawn, rest_picked), tolerance) << "rest: ID coverage vs drawn coverage";
    EXPECT_GT(differ(rest_drawn, drawn), 5 * tolerance) << "the pose must move the figure for this test to mean anything";
}

TEST(EditorPasses, PickWithoutTheEditorPassesIsAnErrorNamingThePipeline) {
    Shapes s = make_shapes();
    Renderer renderer(shared_renderer().context(), shipped("forward"));
    draw(renderer, s.scene);
    try {
        (void)renderer.pick({10, 10});
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("forward.json"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("editor"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace eclat::test
