// Shader variants (render/frame/shader_variant.hpp): every draw compiled for its own features and
// the frame's light set must draw what the all-features program draws (FrameSettings::
// shader_variants = false), within 1/255 per channel, for each map on and off, mask and blend,
// instancing, skins (JOINTS_1 too), morph targets, each light kind with and without its shadow and
// several lights at once; forward (direct path and full graph) and deferred. A variant must also
// leave out what its draw does not use (the map samplers of a material without maps), and a scene
// must build a bounded number of programs.
#include "render_fixture.hpp"

#include <cstdio>
#include <ostream>

#include <glm/gtc/quaternion.hpp>

#include "assets/filmic_tables.hpp"
#include "graph/pass_graph_parse.hpp"
#include "render/frame/object_block.hpp"
#include "render/frame/shader_variant.hpp"
#include "render/program.hpp"
#include "render/program_cache.hpp"
#include "scene/animation.hpp"
#include "scene/gltf_scene.hpp"

namespace eclat::test {
namespace {

constexpr glm::ivec2 kSize{320, 180};

RenderedImage render_with(const Scene& scene, const std::string& pipeline, bool variants, bool linear,
                          const FrameSettings& frame) {
    OffscreenRequest request;
    request.size = kSize;
    request.frame = frame;
    request.frame.view = frame.view == ViewMode::lit ? scene.view : frame.view;
    request.frame.shader_variants = variants;
    request.want_linear = linear;  // the full graph; without, forward.json takes its direct path
    request.pipeline = source_path("scenes/pipelines/" + pipeline + ".json");
    return shared_renderer().render(scene, request);
}

// Largest per-channel difference (RGBA8) between the variants' image and the all-features one.
void expect_variants_match(const Scene& scene, const std::string& what, const FrameSettings& frame = {}) {
    for (const auto& [pipeline, linear] :
         {std::pair{"forward", false}, std::pair{"forward", true}, std::pair{"deferred", true}}) {
        RenderedImage reference = render_with(scene, pipeline, false, linear, frame);
        RenderedImage variant = render_with(scene, pipeline, true, linear, frame);
        ASSERT_EQ(reference.rgba8.size(), variant.rgba8.size());
        int worst = 0;
        std::size_t off = 0, drawn = 0;
        for (std::size_t i = 0; i < reference.rgba8.size(); ++i) {
            const int d = std::abs(int(reference.rgba8[i]) - int(variant.rgba8[i]));
            worst = std::max(worst, d);
            off += d > 0;
            drawn += reference.rgba8[i] != reference.rgba8[i % 4];  // differs from the corner (background)
        }
        // An empty image would agree whatever the shaders did.
        EXPECT_GT(drawn, reference.rgba8.size() / 1000) << what << " (" << pipeline << "): almost nothing is drawn";
        EXPECT_LE(worst, 1) << what << " (" << pipeline << (linear ? ", full graph" : "") << "): " << off
                            << " channel values differ, the worst by " << worst << "/255";
        std::printf("%s (%s%s): %zu channel values differ, max %d/255\n", what.c_str(), pipeline, linear ? ", full graph" : "",
                    off, worst);
    }
}

class SceneFiles : public ::testing::TestWithParam<std::string> {};

// Every shipped scene (shipped_scene_names() in render_fixture.hpp).
TEST_P(SceneFiles, VariantsDrawLikeTheAllFeaturesProgram) {
    Scene scene = load_scene(source_path("scenes/" + GetParam() + ".json"));
    expect_variants_match(scene, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Scenes, SceneFiles, ::testing::ValuesIn(shipped_scene_names()), scene_param_name);

// Real samples: emissive and every map (DamagedHelmet), mask and blend (AlphaBlendModeTest),
// EXT_mesh_gpu_instancing (SimpleInstancing), a skin (CesiumMan), morph targets
// (AnimatedMorphCube), the last two posed so the deformation shows; maps on UV set 1
// (MultiUVTest) and KHR_texture_transform (TextureTransformTest), which keep map_uv()'s runtime
// form. Skipped without ../shared.
struct Sample {
    std::string file;
    float time = -1.0f;  // < 0: not posed
};
// gtest (and so ctest's test list) prints the parameter: its file and time, not its bytes.
void PrintTo(const Sample& sample, std::ostream* out) { *out << sample.file << " t=" << sample.time; }

class Samples : public ::testing::TestWithParam<Sample> {};

TEST_P(Samples, VariantsDrawLikeTheAllFeaturesProgram) {
    const std::filesystem::path file = source_path("../shared/gltf-samples/" + GetParam().file);
    if (!std::filesystem::exists(file))
        GTEST_SKIP() << "no glTF sample at " << file.string() << " (../shared is outside the repo)";
    Scene scene = scene_from_gltf(file);
    if (GetParam().time >= 0.0f) {
        choose_animation(scene.world, AnimationChoice{"0", GetParam().time});
        pose_scene(scene);
    }
    expect_variants_match(scene, GetParam().file);
}

INSTANTIATE_TEST_SUITE_P(Gltf, Samples,
                         ::testing::Values(Sample{"DamagedHelmet/glTF-Binary/DamagedHelmet.glb"},
                                           Sample{"AlphaBlendModeTest/glTF-Binary/AlphaBlendModeTest.glb"},
                                           Sample{"SimpleInstancing/glTF-Binary/SimpleInstancing.glb"},
                                           Sample{"CesiumMan/glTF-Binary/CesiumMan.glb", 1.1f},
                                           Sample{"AnimatedMorphCube/glTF-Binary/AnimatedMorphCube.glb", 0.6f},
                                           Sample{"MultiUVTest/glTF-Binary/MultiUVTest.glb"},
                                           Sample{"TextureTransformTest/glTF/TextureTransformTest.gltf"}),
                         [](const auto& test_info) { return test_info.param.file.substr(0, test_info.param.file.find('/')); });

// JOINTS_1/WEIGHTS_1: the repository's own eight-influence skin (tests/data/animation).
TEST(ShaderVariants, EightInfluenceSkinDrawsLikeTheAllFeaturesProgram) {
    Scene scene = scene_from_gltf(source_path("tests/data/animation/eight_influences.gltf"));
    expect_variants_match(scene, "eight_influences.gltf");
}

// Each light kind with and without a shadow, alone and all six together, over a floor and three
// spheres sharing one mesh and material (drawn as one automatic instanced draw) and a masked,
// double-sided plane.
Scene light_scene(const std::vector<Light>& lights, const std::vector<glm::vec3>& positions) {
    Scene scene = empty_scene();
    scene.camera.position = {0.0f, 3.0f, 6.0f};
    scene.camera.target = {0.0f, 0.3f, 0.0f};
    scene.ambient = {glm::vec3(1), 0.05f};
    Material floor;
    floor.base_color = glm::vec4(0.7f, 0.7f, 0.7f, 1.0f);
    Entity ground = add_mesh(scene, make_plane(8.0f, 8.0f, 4), floor);
    scene.world.get<Transform>(ground).rotation = glm::angleAxis(glm::radians(-90.0f), glm::vec3(1, 0, 0));
    Material ball;
    ball.base_color = glm::vec4(0.8f, 0.3f, 0.2f, 1.0f);
    ball.phong = {0.2f, 0.8f, 0.6f, 24.0f};
    Entity first = add_mesh(scene, make_uv_sphere(32, 16, 0.5f), ball, {-1.5f, 0.5f, 0.0f});
    const MeshRenderer shared = scene.world.get<MeshRenderer>(first);
    for (float x : {0.0f, 1.5f}) {
        Entity e = scene.world.create();
        scene.world.emplace<Transform>(e).translation = {x, 0.5f, 0.0f};
        scene.world.emplace<WorldTransform>(e);
        scene.world.emplace<MeshRenderer>(e, shared);
    }
    Material cutout;
    cutout.base_color = glm::vec4(0.2f, 0.6f, 0.9f, 0.4f);
    cutout.alpha_mode = AlphaMode::mask;
    cutout.alpha_cutoff = 0.5f;  // below the factor's 0.4: the whole plane is cut away, shadow too
    cutout.double_sided = true;
    add_mesh(scene, make_plane(1.0f, 1.0f), cutout, {0.0f, 1.5f, 1.0f});
    Material glass;
    glass.base_color = glm::vec4(0.2f, 0.9f, 0.3f, 0.5f);
    glass.alpha_mode = AlphaMode::blend;
    add_mesh(scene, make_plane(1.0f, 1.0f), glass, {1.0f, 1.2f, 1.5f});
    for (std::size_t i = 0; i < lights.size(); ++i) add_light(scene, lights[i], positions[i]);
    update_world_transforms(scene.world);
    return scene;
}

Light make_light(LightType type, bool shadow) {
    Light l;
    l.type = type;
    l.cast_shadows = shadow;
    l.intensity = type == LightType::directional ? 0.8f : 6.0f;
    l.inverse_square = type != LightType::directional;
    l.direction = type == LightType::directional ? glm::normalize(glm::vec3(-0.4f, -1.0f, -0.3f)) : glm::vec3(0, -1, 0);
    l.outer_cone = 0.7f;
    l.inner_cone = 0.4f;
    return l;
}

TEST(ShaderVariants, EachLightKindWithAndWithoutShadowDrawsLikeTheAllFeaturesProgram) {
    const std::pair<LightType, const char*> kinds[] = {{LightType::directional, "sun"},
                                                       {LightType::point, "point"},
                                                       {LightType::spot, "spot"}};
    std::vector<Light> all;
    std::vector<glm::vec3> positions;
    for (const auto& [type, name] : kinds)
        for (bool shadow : {false, true}) {
            const glm::vec3 at = type == LightType::point ? glm::vec3(-1.0f, 2.5f, 1.0f) : glm::vec3(1.0f, 3.0f, 0.5f);
            Scene scene = light_scene({make_light(type, shadow)}, {at});
            expect_variants_match(scene, std::string(name) + (shadow ? " with shadow" : " without shadow"));
            Light l = make_light(type, shadow);
            l.intensity *= 0.3f;
            all.push_back(l);
            positions.push_back(at + glm::vec3(0.3f * static_cast<float>(all.size()), 0.0f, 0.0f));
        }
    Scene scene = light_scene(all, positions);
    expect_variants_match(scene, "six lights, three with shadows");
}

// The display part of the key: each tone mapper (Filmic where Blender's OCIO config is installed)
// with an exposure that takes the highlights into its shoulder, and a data view (written
// unencoded), on the direct path (the scene has no blended material) and the full graph.
TEST(ShaderVariants, EachToneMapperAndADataViewDrawLikeTheAllFeaturesProgram) {
    Light sun = make_light(LightType::directional, false);
    sun.intensity = 2.0f;
    Scene scene = light_scene({sun}, {glm::vec3(1.0f, 3.0f, 0.5f)});
    for (Material& m : scene.materials)
        if (m.alpha_mode == AlphaMode::blend) m.alpha_mode = AlphaMode::opaque;
    bool filmic = true;
    try {
        find_filmic_config();
    } catch (const Error&) {
        filmic = false;
    }
    for (ToneMapper mapper : {ToneMapper::none, ToneMapper::neutral, ToneMapper::aces, ToneMapper::agx, ToneMapper::filmic}) {
        if (mapper == ToneMapper::filmic && !filmic) continue;
        FrameSettings frame;
        frame.display = {1.0f, mapper};
        expect_variants_match(scene, "tone mapper " + tone_mapper_name(mapper), frame);
    }
    FrameSettings normals;
    normals.view = ViewMode::normal;
    expect_variants_match(scene, "the normal view", normals);
}

// The variant of a material without maps has no map sampler (and no shadow sampler for a frame
// without shadows); the all-features program has them all.
TEST(ShaderVariants, AVariantLeavesOutWhatItsDrawDoesNotUse) {
    shared_renderer();  // a current context
    const PassGraph graph = load_pass_graph(source_path("scenes/pipelines/forward.json"));
    ProgramCache cache(graph);
    Material plain;
    MapSwitches all_on;
    all_on.fill(true);
    const ObjectDraw object = pack_object_block(plain, glm::mat4(1.0f), all_on, std::nullopt, false);
    FrameBlock frame{};
    frame.params = glm::ivec4(0, 1, 0, 0);  // lit view, one light
    frame.lights[0].position = glm::vec4(0, 0, 1, 0);
    frame.lights[0].params.z = -1.0f;  // no shadow
    const GLuint variant = cache.get_variant("phong", object_variant(object.block) | frame_variant(frame));
    const GLuint all = cache.get("phong", false);
    ASSERT_NE(variant, all);
    for (const char* sampler : {"u_base_color_texture", "u_occlusion_texture", "u_normal_texture", "u_height_texture",
                                "u_emissive_texture", "u_shadow_maps", "u_point_shadow_maps"}) {
        EXPECT_EQ(glGetUniformLocation(variant, sampler), -1) << sampler << " is still in the variant";
        EXPECT_GE(glGetUniformLocation(all, sampler), 0) << sampler << " is missing from the all-features program";
    }
    // The same key again is the same program; a sun with a shadow layer needs the 2D maps only.
    EXPECT_EQ(cache.get_variant("phong", object_variant(object.block) | frame_variant(frame)), variant);
    frame.lights[0].params.z = 0.0f;
    const GLuint shadowed = cache.get_variant("phong", object_variant(object.block) | frame_variant(frame));
    EXPECT_GE(glGetUniformLocation(shadowed, "u_shadow_maps"), 0);
    EXPECT_EQ(glGetUniformLocation(shadowed, "u_point_shadow_maps"), -1);
    // The tone map pass's variant for "none" has none of Filmic's tables; a frame with another
    // tone mapper gets another program.
    const GLuint tone_map = cache.get_variant("tonemap", frame_variant(frame));
    ASSERT_NE(tone_map, cache.get("tonemap", false));
    EXPECT_EQ(glGetUniformLocation(tone_map, "u_filmic_lut"), -1);
    EXPECT_GE(glGetUniformLocation(cache.get("tonemap", false), "u_filmic_lut"), 0);
    frame.display.y = static_cast<float>(ToneMapper::aces);
    EXPECT_NE(cache.get_variant("tonemap", frame_variant(frame)), tone_map);
    // The shadow pass's program reads no light set: any frame gives it the same variant.
    const GLuint depth = cache.get_variant("shadow", depth_variant(object_variant(object.block)));
    EXPECT_EQ(cache.get_variant("shadow", depth_variant(object_variant(object.block)) | frame_variant(frame)), depth);
}

// Programs the showcase builds from a fresh renderer: its five material feature sets in the
// forward pass, their depth variants in the shadow pass (fewer: colour maps do not matter there),
// the all-features programs the executor builds up front and the tone map pass.
// (ctest runs each test in a process of its own, so this counts from nothing; after other tests in
// one process it counts fewer, and the bound still holds.)
TEST(ShaderVariants, TheShowcaseBuildsABoundedNumberOfPrograms) {
    Scene scene = load_scene(source_path("scenes/showcase.json"));
    OffscreenRenderer& renderer = shared_renderer();
    OffscreenRequest request;
    request.size = kSize;
    request.want_linear = true;
    const std::size_t before = linked_programs();
    renderer.render(scene, request);
    const std::size_t first = linked_programs() - before;
    renderer.render(scene, request);
    EXPECT_EQ(linked_programs() - before, first) << "a second frame of the same scene built programs";
    EXPECT_LE(first, 16u) << "the showcase built " << first << " programs";
    std::printf("showcase: %zu programs\n", first);
}

}  // namespace
}  // namespace eclat::test
