// Issue 11 item 5: the render paths beside forward/deferred/debug views keep working with animated
// meshes. The assets are tests/data/animation/make_posed_assets.py's (a skinned arm and a morphed
// flap that move far over the clip "pose", a node-animated cube, and the same with
// EXT_mesh_gpu_instancing); each test checks against something worked out here, not a golden:
//   - shadows: the floor under a sun is lit or shadowed exactly where a ray from it towards the
//     sun hits the posed triangles (the CPU reference of the deformation), at two times;
//   - instancing: an instanced animated node equals its instances drawn as separate entities at
//     matrices composed by hand; copies of an animated node merged by automatic instancing equal
//     each copy drawn alone; skinned and morphed copies are never merged and still draw alike;
//     a skinned and a morphed mesh with EXT_mesh_gpu_instancing equal separate placements;
//   - displacement: phong.vert displaces the posed surface along the skinned normal by height ×
//     scale (0.2 by default), read back with transform feedback (vertex_capture.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "render/frame/draw_list.hpp"
#include "render/frame/frame_builder.hpp"
#include "render/passes/mesh_draw.hpp"
#include "render_fixture.hpp"
#include "scene/animation.hpp"
#include "scene/gltf_scene.hpp"
#include "vertex_capture.hpp"

namespace eclat::test {
namespace {

namespace fs = std::filesystem;

fs::path asset(const std::string& name) { return source_path("tests/data/animation/" + name); }

// make_posed_assets.py's constants.
struct Placement {  // a scene file's placement: root translation, clip time
    glm::vec3 root;
    float time;
};

namespace slider {
const glm::vec3 kFrom{-1.0f, 0.0f, 0.0f}, kTo{1.0f, 0.5f, 0.0f};
constexpr float kDuration = 2.0f;
struct Instance {
    glm::vec3 translation;
    float degrees;
    glm::vec3 scale;
};
const Instance kInstances[] = {{{0.0f, 0.0f, 0.0f}, 0.0f, {1.0f, 1.0f, 1.0f}},
                               {{0.0f, 1.0f, 0.0f}, 30.0f, {0.5f, 0.5f, 0.5f}},
                               {{0.5f, -1.0f, 0.2f}, -45.0f, {1.0f, 2.0f, 1.0f}}};
const Placement kCopies[] = {{{-1.0f, -2.4f, 0.0f}, 0.2f}, {{0.0f, -0.8f, 0.0f}, 0.8f}, {{-0.5f, 0.8f, 0.0f}, 1.4f}, {{0.5f, 2.4f, 0.0f}, 1.9f}};

glm::mat4 rotate_z(float degrees) { return glm::mat4_cast(glm::angleAxis(glm::radians(degrees), glm::vec3(0, 0, 1))); }

// The node's local matrix at time t, by hand: LINEAR translation, and the slerp from identity to
// 90° about +z, which is the rotation by 90° × the fraction about the same axis.
glm::mat4 node_at(float t) {
    const float f = std::clamp(t / kDuration, 0.0f, 1.0f);
    return glm::translate(glm::mat4(1.0f), glm::mix(kFrom, kTo, f)) * rotate_z(90.0f * f);
}

// EXT_mesh_gpu_instancing: T × R × S.
glm::mat4 instance(const Instance& i) {
    return glm::translate(glm::mat4(1.0f), i.translation) * rotate_z(i.degrees) * glm::scale(glm::mat4(1.0f), i.scale);
}
}  // namespace slider

namespace arm {
const glm::vec3 kShoulder{-1.2f, -0.6f, 1.0f};
constexpr std::size_t kSegments = 16;  // vertices per ring; the last ring is the tip's
// The clip turns the shoulder by 90° × t about +z and the elbow back by as much (LINEAR slerp
// from identity, t in [0, 1) s: the clip loops, so 1 s wraps to the rest pose): the upper arm is at 90t°, the forearm along +x.
glm::vec3 tip_at(float t) {
    const float a = glm::radians(90.0f * std::clamp(t, 0.0f, 1.0f));
    return kShoulder + glm::vec3(std::cos(a), std::sin(a), 0.0f) + glm::vec3(1.0f, 0.0f, 0.0f);
}
}  // namespace arm

const Placement kCasterCopies[] = {{{-2.2f, 1.6f, 0.0f}, 0.2f}, {{2.0f, 1.6f, 0.0f}, 0.6f}, {{0.0f, -1.6f, 0.0f}, 0.95f}};

// --- helpers -------------------------------------------------------------------------------

float max_difference(const glm::mat4& a, const glm::mat4& b) {
    float worst = 0.0f;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
    return worst;
}

Entity named(const Scene& scene, const std::string& name) {
    Entity found;
    scene.world.view<Name>().each([&](Entity e, const Name& n) {
        if (!found && n.value == name) found = e;
    });
    return found;
}

void collect_subtree(const World& world, Entity e, std::vector<Entity>& out) {
    out.push_back(e);
    for (Entity child : children_of(world, e)) collect_subtree(world, child, out);
}

// The entities under `root` (itself included) that draw a mesh and match `which`.
std::vector<Entity> meshes_under(const Scene& scene, Entity root, const std::function<bool(Entity)>& which = {}) {
    std::vector<Entity> all, out;
    collect_subtree(scene.world, root, all);
    for (Entity e : all)
        if (scene.world.has<MeshRenderer>(e) && (!which || which(e))) out.push_back(e);
    return out;
}

struct Drawn {
    RenderedImage image;
    std::uint64_t draw_calls = 0;
};

Drawn draw(const Scene& scene, glm::ivec2 size, bool auto_instance = true, const std::string& pipeline = "forward") {
    OffscreenRequest request;
    request.size = size;
    request.want_linear = true;
    request.frame.auto_instance = auto_instance;
    request.pipeline = source_path("scenes/pipelines/" + pipeline + ".json");
    const std::uint64_t before = mesh_draw_calls();
    Drawn d;
    d.image = shared_renderer().render(scene, request);
    d.draw_calls = mesh_draw_calls() - before;
    return d;
}

std::size_t covered(const RenderedImage& image, std::size_t i) {
    return (image.rgba8[i * 4] | image.rgba8[i * 4 + 1] | image.rgba8[i * 4 + 2]) != 0;
}

std::size_t covered_pixels(const RenderedImage& image) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < image.rgba8.size() / 4; ++i) n += covered(image, i);
    return n;
}

struct Difference {
    int worst = 0;          // largest channel difference, in 8-bit steps
    std::size_t above_one = 0;  // pixels off by more than one step in some channel
};

Difference difference(const RenderedImage& a, const RenderedImage& b) {
    Difference d;
    for (std::size_t i = 0; i < a.rgba8.size() / 4; ++i) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(a.rgba8[i * 4 + c]) - int(b.rgba8[i * 4 + c])));
        d.worst = std::max(d.worst, worst);
        d.above_one += worst > 1;
    }
    return d;
}

// `together` must be, pixel for pixel, whichever of `alone` covers that pixel (black where none
// does): the copies are laid out so that no two cover one pixel, which is checked too.
void expect_composite(const RenderedImage& together, const std::vector<RenderedImage>& alone, const std::string& what) {
    ASSERT_FALSE(alone.empty());
    std::size_t overlaps = 0, off = 0;
    int worst = 0;
    for (std::size_t i = 0; i < together.rgba8.size() / 4; ++i) {
        const RenderedImage* owner = nullptr;
        for (const RenderedImage& a : alone)
            if (covered(a, i)) {
                overlaps += owner != nullptr;
                owner = &a;
            }
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(together.rgba8[i * 4 + c]) - int(owner ? owner->rgba8[i * 4 + c] : 0)));
        worst = std::max(worst, d);
        off += d > 1;
    }
    EXPECT_EQ(overlaps, 0u) << what << ": copies overlap; the composite cannot be judged there";
    EXPECT_EQ(off, 0u) << what << ": pixels differ from the copy drawn alone by more than 1/255 (worst " << worst << ")";
    for (std::size_t k = 0; k < alone.size(); ++k)
        EXPECT_GT(covered_pixels(alone[k]), 200u) << what << ": copy " << k << " drawn alone covers almost nothing";
}

// The scene file with every mesh outside placement `name` switched off (its MeshRenderer removed).
Scene only_placement(const fs::path& file, const std::string& name) {
    Scene scene = load_scene(file);
    const Entity keep = named(scene, name);
    EXPECT_TRUE(keep) << "no entity '" << name << "' in " << file;
    std::vector<Entity> kept;
    if (keep) collect_subtree(scene.world, keep, kept);
    std::vector<Entity> off;
    scene.world.view<MeshRenderer>().each([&](Entity e, const MeshRenderer&) {
        if (std::find(kept.begin(), kept.end(), e) == kept.end()) off.push_back(e);
    });
    for (Entity e : off) scene.world.remove<MeshRenderer>(e);
    return scene;
}

// --- instancing ----------------------------------------------------------------------------

constexpr glm::ivec2 kInstancingSize{192, 192};

// instanced_slider.gltf at time t, seen from a fixed camera; and the same scene with the node's
// instances replaced by separate root entities at node(t) × instance_i, composed here by hand.
struct SliderScenes {
    Scene instanced, separate;
};

SliderScenes instanced_slider_at(float t) {
    SliderScenes s;
    for (Scene* scene : {&s.instanced, &s.separate}) {
        *scene = scene_from_gltf(asset("instanced_slider.gltf"));
        scene->camera_automatic = false;
        scene->camera = CameraSettings{};
        scene->camera.position = {0.0f, 0.0f, 6.0f};
        choose_animation(scene->world, AnimationChoice{"slide", t});
        pose_scene(*scene);
    }
    const Entity node = named(s.separate, "slider");
    const MeshRenderer renderer = s.separate.world.get<MeshRenderer>(node);
    s.separate.world.remove<MeshRenderer>(node);
    s.separate.world.remove<Instances>(node);
    for (const slider::Instance& i : slider::kInstances) {
        Entity e = s.separate.world.create();
        s.separate.world.emplace<Transform>(e).matrix = slider::node_at(t) * slider::instance(i);
        s.separate.world.emplace<WorldTransform>(e);
        s.separate.world.emplace<MeshRenderer>(e, renderer);
    }
    update_world_transforms(s.separate.world);
    return s;
}

// EXT_mesh_gpu_instancing on a node whose transform is animated: the loader's instance matrices
// and the posed node equal the hand-composed ones, and the one instanced draw equals the three
// instances drawn as separate entities, at two times that give different images.
TEST(AnimatedInstancing, InstancedAnimatedNodeEqualsItsInstancesDrawnApart) {
    std::vector<RenderedImage> images;
    for (float t : {0.5f, 1.5f}) {
        SliderScenes s = instanced_slider_at(t);
        const Entity node = named(s.instanced, "slider");
        ASSERT_TRUE(node);
        const Instances& instances = s.instanced.world.get<Instances>(node);
        ASSERT_EQ(instances.matrices.size(), std::size(slider::kInstances));
        for (std::size_t i = 0; i < instances.matrices.size(); ++i)
            EXPECT_LT(max_difference(instances.matrices[i], slider::instance(slider::kInstances[i])), 1e-6f) << "instance " << i;
        EXPECT_LT(max_difference(s.instanced.world.get<WorldTransform>(node).matrix, slider::node_at(t)), 1e-6f) << "at " << t << " s";

        const Drawn instanced = draw(s.instanced, kInstancingSize);
        const Drawn separate = draw(s.separate, kInstancingSize, false);
        EXPECT_EQ(instanced.draw_calls, 1u) << "the three instances are one draw";
        EXPECT_EQ(separate.draw_calls, 3u);
        const Difference d = difference(instanced.image, separate.image);
        EXPECT_EQ(d.above_one, 0u) << "at " << t << " s: instanced and separate differ by up to " << d.worst << "/255";
        EXPECT_GT(covered_pixels(instanced.image), 1000u);
        images.push_back(instanced.image);
    }
    EXPECT_GT(difference(images[0], images[1]).above_one, 500u) << "the animation must move the instances";
}

// slider_copies.json: four placements of the node-animated cube, each at its own time. Each
// copy's node is where its own time puts it; automatic instancing merges the four into one draw
// per pass (the image is the one drawn without it) and the merged image equals each copy drawn
// alone.
TEST(AnimatedInstancing, AutoInstancedAnimatedCopiesEqualEachCopyDrawnAlone) {
    const fs::path file = asset("slider_copies.json");
    Scene scene = load_scene(file);
    for (std::size_t k = 0; k < std::size(slider::kCopies); ++k) {
        const Entity copy = named(scene, "copy " + std::to_string(k));
        ASSERT_TRUE(copy);
        const std::vector<Entity> cubes = meshes_under(scene, copy);
        ASSERT_EQ(cubes.size(), 1u);
        const glm::mat4 want = glm::translate(glm::mat4(1.0f), slider::kCopies[k].root) * slider::node_at(slider::kCopies[k].time);
        EXPECT_LT(max_difference(scene.world.get<WorldTransform>(cubes[0]).matrix, want), 1e-5f) << "copy " << k;
    }
    const Drawn merged = draw(scene, kInstancingSize, true);
    const Drawn apart = draw(scene, kInstancingSize, false);
    EXPECT_EQ(apart.draw_calls, std::size(slider::kCopies) * merged.draw_calls) << "each pass draws the four copies in one call";
    EXPECT_EQ(merged.image.rgba8, apart.image.rgba8) << "automatic instancing changed the image";

    std::vector<RenderedImage> alone;
    for (std::size_t k = 0; k < std::size(slider::kCopies); ++k)
        alone.push_back(draw(only_placement(file, "copy " + std::to_string(k)), kInstancingSize).image);
    expect_composite(merged.image, alone, "slider_copies.json");
}

// caster_copies.json: three placements of the skinned arm and the morphed flap, each at its own
// time. The draw list never merges them (each has a pose of its own), so automatic instancing
// changes neither the draw count nor the image, and each copy draws its own pose.
TEST(AnimatedInstancing, SkinnedAndMorphedCopiesAreNeverMerged) {
    const fs::path file = asset("caster_copies.json");
    Scene scene = load_scene(file);
    std::size_t skinned = 0, morphed = 0;
    scene.world.view<MeshRenderer>().each([&](Entity e, const MeshRenderer&) {
        skinned += scene.world.has<Skin>(e);
        morphed += scene.world.has<MorphWeights>(e);
    });
    ASSERT_EQ(skinned, 3u);
    ASSERT_EQ(morphed, 3u);

    // The draw list itself, with instancing asked for: six single draws.
    DrawListOptions options;
    options.instance = true;
    options.sort = true;
    DrawList list;
    build_draw_list(scene, DrawFilter::opaque_and_masked, camera_view(scene.camera), scene.meshes.size(), options, list);
    ASSERT_EQ(list.items.size(), 6u);
    for (const DrawItem& item : list.items)
        EXPECT_EQ(item.instance_count, 0u) << "a skinned or morphed entity was merged into an instanced draw";
    EXPECT_TRUE(list.instances.empty());

    const Drawn merged = draw(scene, kInstancingSize, true);
    const Drawn apart = draw(scene, kInstancingSize, false);
    EXPECT_EQ(merged.draw_calls, apart.draw_calls);
    EXPECT_EQ(merged.image.rgba8, apart.image.rgba8);

    std::vector<RenderedImage> alone;
    for (std::size_t k = 0; k < 3; ++k) alone.push_back(draw(only_placement(file, "copy " + std::to_string(k)), kInstancingSize).image);
    expect_composite(merged.image, alone, "caster_copies.json");
    // Each copy is posed at its own time: its arm's tip ring (CPU reference of the skin) is
    // centred where the hand-posed skeleton puts it.
    for (std::size_t k = 0; k < 3; ++k) {
        const Entity copy = named(scene, "copy " + std::to_string(k));
        const std::vector<Entity> arms = meshes_under(scene, copy, [&](Entity e) { return scene.world.has<Skin>(e); });
        ASSERT_EQ(arms.size(), 1u);
        const Captured posed = run_on_cpu(scene, arms[0]);
        const glm::mat4& world = scene.world.get<WorldTransform>(arms[0]).matrix;
        glm::vec3 centre(0.0f);
        for (std::size_t v = posed.positions.size() - arm::kSegments; v < posed.positions.size(); ++v)
            centre += glm::vec3(world * glm::vec4(posed.positions[v], 1.0f)) / float(arm::kSegments);
        const glm::vec3 want = kCasterCopies[k].root + arm::tip_at(kCasterCopies[k].time);
        EXPECT_LT(glm::length(centre - want), 1e-4f) << "copy " << k << ": tip at (" << centre.x << ", " << centre.y << ", " << centre.z
                                                    << "), want (" << want.x << ", " << want.y << ", " << want.z << ")";
    }
}

// instanced_casters.json: the skinned arm and the morphed flap with EXT_mesh_gpu_instancing (the
// loader takes it; the instance matrix applies after the deformation, in the entity's space, as
// three.js does) equal instanced_casters_expected.json, the file placed once per instance.
TEST(AnimatedInstancing, InstancedSkinnedAndMorphedMeshesEqualSeparatePlacements) {
    Scene scene = load_scene(asset("instanced_casters.json"));
    std::size_t instanced_deformed = 0;
    scene.world.view<MeshRenderer>().each([&](Entity e, const MeshRenderer&) {
        if (scene.world.has<Instances>(e) && (scene.world.has<Skin>(e) || scene.world.has<MorphWeights>(e))) ++instanced_deformed;
    });
    ASSERT_EQ(instanced_deformed, 2u) << "the arm and the flap, each with its instances";
    Scene expected = load_scene(asset("instanced_casters_expected.json"));
    const Drawn got = draw(scene, kInstancingSize);
    const Drawn want = draw(expected, kInstancingSize);
    EXPECT_EQ(got.draw_calls, 2u) << "one instanced draw each for the arm and the flap";
    const Difference d = difference(got.image, want.image);
    EXPECT_EQ(d.above_one, 0u) << "instanced and separate placements differ by up to " << d.worst << "/255";
    EXPECT_GT(covered_pixels(got.image), 1000u);
}

}  // namespace
}  // namespace eclat::test
