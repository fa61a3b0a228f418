// Issue 11 item 5: the render paths beside forward/deferred/debug views keep working with animated
// meshes. The assets are tests/data/animation/make_posed_assets.py's (a skinned arm and a morphed
// flap that move far over the clip "pose", a node-animated cube, and the same with
// EXT_mesh_gpu_instancing); each test checks against something worked out here, not a golden:
//   - shadows: the floor under a sun is lit or shadowed exactly where a ray from it towards the
//     sun hits the posed triangles (the CPU reference of the deformation), at two times; also
//     CesiumMan's walk when ../shared has it;
//   - instancing: an instanced animated node equals its instances drawn as separate entities at
//     matrices composed by hand; copies of an animated node merged by automatic instancing equal
//     each copy drawn alone; skinned and morphed copies are never merged and still draw alike;
//     a skinned and a morphed mesh with EXT_mesh_gpu_instancing equal separate placements;
//   - displacement: phong.vert displaces the posed surface along the skinned normal by height ×
//     scale (0.2 by default), read back with transform feedback (vertex_capture.hpp); tessellated
//     displacement of the posed arm has the vertex-displaced silhouette.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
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
const Placement kCopies[] = {{{-1.0f, -2.4f, 0.0f}, 0.2f},
                             {{0.0f, -0.8f, 0.0f}, 0.8f},
                             {{-0.5f, 0.8f, 0.0f}, 1.4f},
                             {{0.5f, 2.4f, 0.0f}, 1.9f}};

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
// from identity, t in [0, 1) s: the clip loops, so 1 s wraps to the rest pose): the upper arm is
// at 90t°, the forearm along +x.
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

bool covered(const RenderedImage& image, std::size_t i) {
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
        for (int c = 0; c < 3; ++c)
            d = std::max(d, std::abs(int(together.rgba8[i * 4 + c]) - int(owner ? owner->rgba8[i * 4 + c] : 0)));
        worst = std::max(worst, d);
        off += d > 1;
    }
    ::testing::Test::RecordProperty("composite_worst_difference", worst);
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
        EXPECT_LT(max_difference(s.instanced.world.get<WorldTransform>(node).matrix, slider::node_at(t)), 1e-6f)
            << "at " << t << " s";

        const Drawn instanced = draw(s.instanced, kInstancingSize);
        const Drawn separate = draw(s.separate, kInstancingSize, false);
        EXPECT_EQ(instanced.draw_calls, 1u) << "the three instances are one draw";
        EXPECT_EQ(separate.draw_calls, 3u);
        const Difference d = difference(instanced.image, separate.image);
        RecordProperty("worst_difference_at_" + std::to_string(images.size()), d.worst);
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
        const glm::mat4 want = glm::translate(glm::mat4(1.0f), slider::kCopies[k].root) *
                               slider::node_at(slider::kCopies[k].time);
        EXPECT_LT(max_difference(scene.world.get<WorldTransform>(cubes[0]).matrix, want), 1e-5f) << "copy " << k;
    }
    const Drawn merged = draw(scene, kInstancingSize, true);
    const Drawn apart = draw(scene, kInstancingSize, false);
    EXPECT_EQ(apart.draw_calls, std::size(slider::kCopies) * merged.draw_calls) << "each pass draws the four copies in one call";
    EXPECT_EQ(difference(merged.image, apart.image).worst, 0) << "automatic instancing changed the image";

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
    EXPECT_EQ(list.items.size(), 6u);
    for (const DrawItem& item : list.items)
        EXPECT_EQ(item.instance_count, 0u) << "a skinned or morphed entity was merged into an instanced draw";
    EXPECT_TRUE(list.instances.empty());

    const Drawn merged = draw(scene, kInstancingSize, true);
    const Drawn apart = draw(scene, kInstancingSize, false);
    EXPECT_EQ(merged.draw_calls, apart.draw_calls);
    EXPECT_EQ(difference(merged.image, apart.image).worst, 0) << "automatic instancing changed the image";

    std::vector<RenderedImage> alone;
    for (std::size_t k = 0; k < 3; ++k)
        alone.push_back(draw(only_placement(file, "copy " + std::to_string(k)), kInstancingSize).image);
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
        EXPECT_LT(glm::length(centre - want), 1e-4f)
            << "copy " << k << ": tip at (" << centre.x << ", " << centre.y << ", " << centre.z << "), want (" << want.x << ", "
            << want.y << ", " << want.z << ")";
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
    RecordProperty("worst_difference", d.worst);
    EXPECT_EQ(d.above_one, 0u) << "instanced and separate placements differ by up to " << d.worst << "/255";
    EXPECT_GT(covered_pixels(got.image), 1000u);
}

// --- shadows -------------------------------------------------------------------------------

namespace shadow {
constexpr glm::ivec2 kSize{257, 257};
const glm::vec3 kFloorColour{0.8f, 0.5f, 0.3f};
const glm::vec3 kAmbient{0.3f, 0.35f, 0.4f};
const PhongParameters kDiffuseOnly{0.2f, 0.7f, 0.0f, 8.0f};  // no specular: no view dependence
constexpr float kFloorHalf = 3.0f;                           // the floor is 6 × 6 at z = 0, facing +z
const glm::vec3 kSun = glm::normalize(glm::vec3(0.5f, 0.3f, -1.0f));
// Floor points this close to a footprint's edge are not judged: PCF's soft edge and the normal
// offset are a few millimetres with the shipped 2048² map fitted to this 6 × 6 floor
// (render.Shadows.* judges box footprints with the same margin).
constexpr float kEdgeMargin = 0.03f;

struct Triangle {
    glm::vec3 a, b, c;
};

struct Casters {
    std::vector<Triangle> triangles;
    glm::vec3 lo{1e30f}, hi{-1e30f};  // their box
};

// The posed casters' triangles in world space: every skinned or morphed mesh of the scene
// through the CPU reference of its deformation (vertex_capture.hpp), then its world matrix.
Casters posed_casters(const Scene& scene) {
    Casters out;
    scene.world.view<MeshRenderer, WorldTransform>().each([&](Entity e, const MeshRenderer& r, const WorldTransform& w) {
        if (!scene.world.has<Skin>(e) && !scene.world.has<MorphWeights>(e)) return;
        const Captured posed = run_on_cpu(scene, e);
        std::vector<glm::vec3> p;
        for (const glm::vec3& v : posed.positions) {
            p.push_back(glm::vec3(w.matrix * glm::vec4(v, 1.0f)));
            out.lo = glm::min(out.lo, p.back());
            out.hi = glm::max(out.hi, p.back());
        }
        const std::vector<std::uint32_t>& idx = scene.meshes[r.mesh].indices;
        for (std::size_t i = 0; i + 2 < idx.size(); i += 3) out.triangles.push_back({p[idx[i]], p[idx[i + 1]], p[idx[i + 2]]});
    });
    return out;
}

// The casters' triangles binned by where they project onto the floor plane (z = 0), along the
// sun or from the eye: the ray between a floor point and the sun (or the eye) can only cross the
// triangles of that point's cell (each triangle lies in every cell its projection's box touches).
class FloorGrid {
public:
    static constexpr float kCell = 0.05f;
    static constexpr int kCells = static_cast<int>(2.0f * kFloorHalf / kCell);

    FloorGrid(const Casters& casters, const std::function<glm::vec2(glm::vec3)>& project) : cells_(kCells * kCells) {
        for (std::uint32_t i = 0; i < casters.triangles.size(); ++i) {
            const Triangle& t = casters.triangles[i];
            const glm::vec2 a = project(t.a), b = project(t.b), c = project(t.c);
            const glm::ivec2 lo = cell(glm::min(a, glm::min(b, c))), hi = cell(glm::max(a, glm::max(b, c)));
            for (int y = lo.y; y <= hi.y; ++y)
                for (int x = lo.x; x <= hi.x; ++x) cells_[static_cast<std::size_t>(y * kCells + x)].push_back(i);
        }
    }
    const std::vector<std::uint32_t>& at(glm::vec3 floor_point) const {
        const glm::ivec2 c = cell(glm::vec2(floor_point));
        return cells_[static_cast<std::size_t>(c.y * kCells + c.x)];
    }

private:
    static glm::ivec2 cell(glm::vec2 p) {
        return glm::clamp(glm::ivec2(glm::floor((p + glm::vec2(kFloorHalf)) / kCell)), glm::ivec2(0), glm::ivec2(kCells - 1));
    }
    std::vector<std::vector<std::uint32_t>> cells_;
};

// Whether o + s·d, s ∈ (0, s_max), crosses any of the candidate triangles (Möller–Trumbore,
// either side).
bool hits(const Casters& casters, const std::vector<std::uint32_t>& candidates, glm::vec3 o, glm::vec3 d, float s_max) {
    for (std::uint32_t i : candidates) {
        const Triangle& t = casters.triangles[i];
        const glm::vec3 e1 = t.b - t.a, e2 = t.c - t.a, q = glm::cross(d, e2);
        const float det = glm::dot(e1, q);
        if (std::abs(det) < 1e-12f) continue;
        const glm::vec3 to = o - t.a;
        const float u = glm::dot(to, q) / det;
        if (u < 0.0f || u > 1.0f) continue;
        const glm::vec3 r = glm::cross(to, e1);
        const float v = glm::dot(d, r) / det;
        if (v < 0.0f || u + v > 1.0f) continue;
        const float s = glm::dot(e2, r) / det;
        if (s > 1e-5f && s < s_max) return true;
    }
    return false;
}

Material floor_material() {
    Material m;
    m.base_color = glm::vec4(kFloorColour, 1.0f);
    m.phong = kDiffuseOnly;
    return m;
}

// A glTF file posed at `clip`, time t, its placement's root at `root`, over a floor, under a
// shadow-casting sun (instead of the key light a file without lights gets), seen from above.
Scene casters_over_floor(const fs::path& file, const std::string& clip, float t, const Transform& root) {
    Scene scene = scene_from_gltf(file);
    std::vector<Entity> lights;
    scene.world.view<Light>().each([&](Entity e, const Light&) { lights.push_back(e); });
    for (Entity e : lights) scene.world.destroy(e);
    const Entity placement = named(scene, file.filename().string());
    EXPECT_TRUE(placement) << "no placement root for " << file;
    if (placement) scene.world.get<Transform>(placement) = root;
    scene.camera_automatic = false;
    scene.camera = CameraSettings{};
    scene.camera.position = {0.0f, 0.0f, 7.0f};
    scene.ambient = {kAmbient, 1.0f};
    choose_animation(scene.world, AnimationChoice{clip, t});
    pose_scene(scene);
    add_mesh(scene, make_plane(2.0f * kFloorHalf, 2.0f * kFloorHalf), floor_material());
    Light sun;
    sun.type = LightType::directional;
    sun.direction = kSun;
    sun.cast_shadows = true;
    add_light(scene, sun);
    update_world_transforms(scene.world);
    return scene;
}

enum class Reach { lit, shadowed, unjudged };

struct Judged {
    std::vector<Reach> reach;  // per pixel, row 0 at the top
    int shadowed = 0, lit = 0, failures = 0;
};

// Every pixel that sees the floor, and sees it away from the casters and from a footprint's edge
// (the same answer at its floor point and at eight points kEdgeMargin around it), must be the
// floor's ambient term alone where the ray towards the sun hits a posed triangle and ambient +
// diffuse where it does not, within 1/255 in linear light.
Judged judge(const Scene& scene, const RenderedImage& image, const std::string& what) {
    const Casters casters = posed_casters(scene);
    const glm::vec3 eye = scene.camera.position;
    EXPECT_GT(casters.lo.z, 0.0f) << what << ": the casters must float above the floor";
    EXPECT_LT(casters.hi.z, eye.z) << what << ": and below the eye";
    const FloorGrid towards_sun(casters, [](glm::vec3 p) { return glm::vec2(p - p.z / kSun.z * kSun); });
    const FloorGrid towards_eye(casters, [&](glm::vec3 p) { return glm::vec2(eye + (p - eye) * (eye.z / (eye.z - p.z))); });
    const glm::mat4 inverse = glm::inverse(camera_projection(scene.camera, kSize) * camera_view(scene.camera));
    const glm::vec3 ambient = kDiffuseOnly.ka * kFloorColour * kAmbient;
    const glm::vec3 diffuse = kDiffuseOnly.kd * -kSun.z * kFloorColour;
    Judged j;
    j.reach.assign(static_cast<std::size_t>(kSize.x * kSize.y), Reach::unjudged);
    for (int y = 0; y < kSize.y; ++y)
        for (int x = 0; x < kSize.x; ++x) {
            const glm::vec2 ndc((x + 0.5f) / kSize.x * 2.0f - 1.0f, 1.0f - (y + 0.5f) / kSize.y * 2.0f);
            const glm::vec4 near_point = inverse * glm::vec4(ndc, -1.0f, 1.0f), far_point = inverse * glm::vec4(ndc, 1.0f, 1.0f);
            const glm::vec3 o = glm::vec3(near_point) / near_point.w, d = glm::vec3(far_point) / far_point.w - o;
            if (d.z >= 0.0f) continue;
            const glm::vec3 p = o - o.z / d.z * d;
            if (std::abs(p.x) > kFloorHalf - kEdgeMargin || std::abs(p.y) > kFloorHalf - kEdgeMargin) continue;
            int in_shadow = 0, seen = 0;
            for (int k = 0; k < 9; ++k) {
                const float a = 0.25f * glm::pi<float>() * static_cast<float>(k);
                const glm::vec3 q = k == 8 ? p : p + kEdgeMargin * glm::vec3(std::cos(a), std::sin(a), 0.0f);
                seen += !hits(casters, towards_eye.at(q), eye, q - eye, 1.0f);
                in_shadow += hits(casters, towards_sun.at(q), q, -kSun, 100.0f);
            }
            if (seen < 9 || (in_shadow != 0 && in_shadow != 9)) continue;
            const bool shadowed = in_shadow == 9;
            j.reach[static_cast<std::size_t>(y * kSize.x + x)] = shadowed ? Reach::shadowed : Reach::lit;
            ++(shadowed ? j.shadowed : j.lit);
            const glm::vec3 want = shadowed ? ambient : ambient + diffuse;
            const glm::vec3 got = linear_pixel(image, x, y);
            for (int c = 0; c < 3; ++c)
                if (std::abs(got[c] - want[c]) > 1.0f / 255.0f && j.failures++ < 10)
                    ADD_FAILURE() << what << ": pixel (" << x << ", " << y << ") at floor (" << p.x << ", " << p.y << "), "
                                  << (shadowed ? "shadowed" : "lit") << ": channel " << c << " is " << got[c] << ", want "
                                  << want[c];
        }
    return j;
}
}  // namespace shadow

// At each of two times the floor is judged against the posed casters (no pixel off, enough
// shadowed and lit pixels judged), and the footprint moved between the times: many pixels are
// shadowed at one time and lit at the other, both ways.
void expect_posed_shadows(const fs::path& file, const std::string& clip, float t0, float t1, const Transform& root,
                          const std::string& pipeline, int min_shadowed, int min_moved) {
    std::vector<shadow::Judged> judged;
    for (float t : {t0, t1}) {
        Scene scene = shadow::casters_over_floor(file, clip, t, root);
        OffscreenRequest request;
        request.size = shadow::kSize;
        request.want_linear = true;
        request.pipeline = source_path("scenes/pipelines/" + pipeline + ".json");
        const RenderedImage image = shared_renderer().render(scene, request);
        const std::string what = file.filename().string() + ", " + pipeline + ", at " + std::to_string(t) + " s";
        shadow::Judged j = shadow::judge(scene, image, what);
        EXPECT_EQ(j.failures, 0) << what << ": floor pixels off the posed shadow";
        EXPECT_GT(j.shadowed, min_shadowed) << what << ": too few shadowed pixels judged";
        EXPECT_GT(j.lit, 20000) << what << ": too few lit pixels judged";
        ::testing::Test::RecordProperty("shadowed_pixels_" + std::to_string(judged.size()), j.shadowed);
        judged.push_back(std::move(j));
    }
    int moved_in = 0, moved_out = 0;
    for (std::size_t i = 0; i < judged[0].reach.size(); ++i) {
        moved_out += judged[0].reach[i] == shadow::Reach::shadowed && judged[1].reach[i] == shadow::Reach::lit;
        moved_in += judged[0].reach[i] == shadow::Reach::lit && judged[1].reach[i] == shadow::Reach::shadowed;
    }
    ::testing::Test::RecordProperty("moved_out", moved_out);
    ::testing::Test::RecordProperty("moved_in", moved_in);
    EXPECT_GT(moved_out, min_moved) << file << ": the footprint must move with the pose";
    EXPECT_GT(moved_in, min_moved) << file << ": the footprint must move with the pose";
}

class AnimatedShadows : public ::testing::TestWithParam<std::string> {};

// A skinned arm and a morphed flap cast their POSED shadows: at 0.45 and 0.9 s the floor is
// shadowed exactly where the posed triangles block the sun (so the shadow pass skins and morphs),
// and the footprints differ between the times.
TEST_P(AnimatedShadows, FootprintFollowsThePose) {
    expect_posed_shadows(asset("posed_casters.gltf"), "pose", 0.45f, 0.9f, Transform{}, GetParam(), 800, 300);
}

// CesiumMan (19 joints, a walk) stood on the floor (its +y up turned to +z, twice its size, feet
// 0.2 above the floor so the whole shadow lies apart from it), at two times of the walk. Skipped
// without ../shared.
TEST(AnimatedShadows, CesiumManFootprintFollowsTheWalk) {
    const fs::path file = source_path("../shared/gltf-samples/CesiumMan/glTF-Binary/CesiumMan.glb");
    if (!fs::exists(file)) GTEST_SKIP() << "no glTF samples at " << file.parent_path();
    Transform root;
    root.rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(1, 0, 0));
    root.scale = glm::vec3(2.0f);  // so the legs' swing moves many pixels of the shadow
    // Centre the rest pose over the floor, its lowest point 0.2 above it.
    const shadow::Casters rest = shadow::posed_casters(shadow::casters_over_floor(file, "0", 0.0f, root));
    ASSERT_FALSE(rest.triangles.empty());
    const glm::vec3 centre = 0.5f * (rest.lo + rest.hi);
    root.translation = {-centre.x - 0.4f, -centre.y - 0.3f, 0.2f - rest.lo.z};
    expect_posed_shadows(file, "0", 0.5f, 1.5f, root, "forward", 800, 200);
}

INSTANTIATE_TEST_SUITE_P(Pipelines, AnimatedShadows, ::testing::Values("forward", "deferred"),
                         [](const auto& param_info) { return param_info.param; });

// --- displacement --------------------------------------------------------------------------

// posed_casters.gltf with a white height map (height 1) on the mesh `entity` draws, at the
// default scale and offset and the default vertex displacement.
void add_white_height_map(Scene& scene, Entity entity) {
    ImageData white;
    white.width = white.height = 4;
    white.source_channels = 4;
    white.type = PixelType::u8;
    white.pixels.assign(4 * 4 * 4, 255);
    scene.images.push_back(std::move(white));
    scene.image_files.push_back("(generated)");
    Material& m = scene.materials[scene.world.get<MeshRenderer>(entity).material];
    m.map(MapKind::height).image = static_cast<int>(scene.images.size() - 1);
}

Entity first_mesh(const Scene& scene, bool skinned) {
    Entity found;
    scene.world.view<MeshRenderer>().each([&](Entity e, const MeshRenderer&) {
        if (!found && (skinned ? scene.world.has<Skin>(e) : scene.world.has<MorphWeights>(e))) found = e;
    });
    return found;
}

// The skinned arm with a height map: phong.vert moves each posed vertex by (height - offset) ×
// scale = 0.2 along its SKINNED normal (the rest normal through the inverse transpose of its skin
// matrix; the tube has no split normals, so its displacement normals are its normals), at two
// times. The poses turn the normals far from the rest ones, so displacing along the rest normal
// (or not at all) is off by much more than the tolerance.
TEST(AnimatedDisplacement, SkinnedArmDisplacesAlongItsSkinnedNormal) {
    Scene scene = scene_from_gltf(asset("posed_casters.gltf"));
    const Entity arm = first_mesh(scene, true);
    ASSERT_TRUE(arm);
    add_white_height_map(scene, arm);
    const Material& material = scene.materials[scene.world.get<MeshRenderer>(arm).material];
    EXPECT_FLOAT_EQ(material.height_scale, 0.2f) << "the default scale";
    EXPECT_FLOAT_EQ(material.height_offset, 0.0f);
    EXPECT_EQ(material.displacement, Displacement::vertex);
    const MeshData& mesh = scene.meshes[scene.world.get<MeshRenderer>(arm).mesh];
    EXPECT_EQ(displacement_normals(mesh), mesh.normals);
    for (float t : {0.3f, 0.8f}) {
        choose_animation(scene.world, AnimationChoice{"pose", t});
        pose_scene(scene);
        const Skin& skin = scene.world.get<Skin>(arm);
        const Captured cpu = run_on_cpu(scene, arm);
        const Captured gpu = run_on_gpu(scene, arm, true);
        ASSERT_EQ(gpu.positions.size(), mesh.vertex_count());
        float worst = 0.0f, turned = 0.0f;
        for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
            const glm::mat3 s(skin_matrix(mesh, skin, v));
            const glm::vec3 n = glm::normalize(glm::transpose(glm::inverse(s)) * mesh.normals[v]);
            worst = std::max(worst, glm::length(gpu.positions[v] - (cpu.positions[v] + 0.2f * n)));
            turned = std::max(turned, glm::length(n - mesh.normals[v]));
        }
        EXPECT_LT(worst, 1e-4f) << "at " << t << " s: displaced positions differ from the reference by up to " << worst;
        EXPECT_GT(0.2f * turned, 100.0f * 1e-4f) << "at " << t << " s the pose must turn the normals";
        // Undisplaced, the same capture is the posed arm itself: the 0.2 comes from the height map.
        const Captured plain = run_on_gpu(scene, arm);
        for (std::size_t v = 0; v < mesh.vertex_count(); v += 7)
            EXPECT_NEAR(glm::length(gpu.positions[v] - plain.positions[v]), 0.2f, 1e-4f) << "vertex " << v << " at " << t << " s";
    }
}

// The morphed flap with a height map: the morphed vertex moves by 0.2 along its displacement
// normal, which morph deltas leave as it is (phong.vert: they belong to each vertex's own
// normal), while the shading normal is the morphed one ((-0.4 w, 0, 1) normalised).
TEST(AnimatedDisplacement, MorphedFlapDisplacesTheMorphedSurface) {
    Scene scene = scene_from_gltf(asset("posed_casters.gltf"));
    const Entity flap = first_mesh(scene, false);
    ASSERT_TRUE(flap);
    add_white_height_map(scene, flap);
    const MeshData& mesh = scene.meshes[scene.world.get<MeshRenderer>(flap).mesh];
    for (float t : {0.25f, 0.75f}) {
        choose_animation(scene.world, AnimationChoice{"pose", t});
        pose_scene(scene);
        const float w = scene.world.get<MorphWeights>(flap).weights[0];
        EXPECT_NEAR(w, t, 1e-6f) << "LINEAR weights 0 → 1 over 1 s";
        const Captured cpu = run_on_cpu(scene, flap);
        const Captured gpu = run_on_gpu(scene, flap, true);
        ASSERT_EQ(gpu.positions.size(), mesh.vertex_count());
        float worst = 0.0f, worst_normal = 0.0f;
        for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
            worst = std::max(worst, glm::length(gpu.positions[v] - (cpu.positions[v] + glm::vec3(0.0f, 0.0f, 0.2f))));
            worst_normal = std::max(worst_normal, glm::length(gpu.normals[v] - glm::normalize(glm::vec3(-0.4f * w, 0.0f, 1.0f))));
        }
        EXPECT_LT(worst, 1e-4f) << "at " << t << " s: displaced positions differ from the reference by up to " << worst;
        EXPECT_LT(worst_normal, 1e-4f) << "at " << t << " s: the shading normal is the morphed one";
        // The morph moved the far edge (x = 1.6) by w × (0, -1, 0.4).
        const std::size_t far_corner = 4;  // column 4 of row 0
        EXPECT_NEAR(gpu.positions[far_corner].y, 0.6f - w, 1e-5f);
        EXPECT_NEAR(gpu.positions[far_corner].z, 0.8f + 0.4f * w + 0.2f, 1e-5f);
    }
}

// Tessellated displacement of the posed arm (phong.tesc/tese refine each triangle, then move the
// refined points along the interpolated skinned displacement normal). Phong tessellation rounds
// the bend at the elbow (its ring's normals are blended between the two bones) where the vertex
// mode keeps a sharp crease, so the two silhouettes from above are compared away from the elbow
// (outside 0.7 of it): there each bone's tube is straight and equal in both modes (IoU ≥ 0.97;
// the refined tube is rounder than the 16-sided one). The displaced arm is much wider than the
// undisplaced one, and the pose at 0.8 s differs from the rest pose.
TEST(AnimatedDisplacement, TessellatedArmFollowsThePose) {
    constexpr glm::ivec2 kSize{256, 256};
    CameraSettings camera;
    camera.position = {0.0f, 0.0f, 7.0f};
    auto silhouette = [&](float t, std::optional<Displacement> mode) {
        Scene scene = scene_from_gltf(asset("posed_casters.gltf"));
        const Entity arm = first_mesh(scene, true);
        add_white_height_map(scene, arm);
        scene.camera_automatic = false;
        scene.camera = camera;
        scene.displacement = mode;
        // The flap draws no height map, so only the arm's pixels differ between the modes.
        scene.world.remove<MeshRenderer>(first_mesh(scene, false));
        choose_animation(scene.world, AnimationChoice{"pose", t});
        pose_scene(scene);
        const RenderedImage image = draw(scene, kSize).image;
        std::vector<bool> mask(image.rgba8.size() / 4);
        for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = covered(image, i);
        return mask;
    };
    // Pixels within 0.7 of the elbow at 0.8 s (at the arm's depth, z = 1) are left out.
    const glm::mat4 view_projection = camera_projection(camera, kSize) * camera_view(camera);
    auto to_pixel = [&](glm::vec3 p) {
        const glm::vec4 clip = view_projection * glm::vec4(p, 1.0f);
        const glm::vec2 ndc = glm::vec2(clip) / clip.w;
        return glm::vec2((ndc.x + 1.0f) * 0.5f * kSize.x, (1.0f - ndc.y) * 0.5f * kSize.y);
    };
    const glm::vec3 elbow = arm::tip_at(0.8f) - glm::vec3(1.0f, 0.0f, 0.0f);
    const glm::vec2 elbow_pixel = to_pixel(elbow);
    const float radius = glm::length(to_pixel(elbow + glm::vec3(0.7f, 0.0f, 0.0f)) - elbow_pixel);
    auto iou = [&](const std::vector<bool>& a, const std::vector<bool>& b, bool skip_elbow) {
        std::size_t both = 0, either = 0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            const glm::vec2 centre(static_cast<float>(i % kSize.x) + 0.5f, static_cast<float>(i / kSize.x) + 0.5f);
            if (skip_elbow && glm::length(centre - elbow_pixel) < radius) continue;
            both += a[i] && b[i];
            either += a[i] || b[i];
        }
        return either ? double(both) / double(either) : 0.0;
    };
    auto area = [](const std::vector<bool>& m) { return static_cast<double>(std::count(m.begin(), m.end(), true)); };
    const std::vector<bool> tessellated = silhouette(0.8f, Displacement::tessellated);
    const std::vector<bool> vertex = silhouette(0.8f, Displacement::vertex);
    const std::vector<bool> off = silhouette(0.8f, Displacement::off);
    const std::vector<bool> rest = silhouette(0.0f, Displacement::tessellated);
    const double same = iou(tessellated, vertex, true), whole = iou(tessellated, vertex, false);
    const double posed = iou(tessellated, rest, false);
    RecordProperty("iou_tessellated_vertex_away_from_elbow_permille", static_cast<int>(1000 * same));
    RecordProperty("iou_tessellated_vertex_whole_permille", static_cast<int>(1000 * whole));
    RecordProperty("iou_posed_rest_permille", static_cast<int>(1000 * posed));
    EXPECT_GE(same, 0.97) << "tessellated and vertex displacement of the posed arm, away from the elbow";
    // The tube's radius grows from 0.15 to 0.35: its silhouette's width more than doubles.
    EXPECT_GT(area(tessellated), 1.8 * area(off));
    EXPECT_LT(posed, 0.8) << "the pose at 0.8 s must differ from the rest pose";
}

}  // namespace
}  // namespace eclat::test
