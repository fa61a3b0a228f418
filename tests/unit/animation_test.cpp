// glTF animation: the loader's clips and the ECS systems that pose a scene. Expected values are
// worked out by hand from the key values in each file (listed next to each check) with the glTF
// 2.0 spec's formulas, not taken from the code under test.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include "assets/animation_clip.hpp"
#include "assets/gltf_asset.hpp"
#include "core/error.hpp"
#include "core/path_policy.hpp"
#include "scene/animation.hpp"
#include "scene/bounds.hpp"
#include "scene/gltf_scene.hpp"
#include "scene/scene_loader.hpp"
#include "core/file_io.hpp"

namespace eclat {
namespace {

namespace fs = std::filesystem;
const fs::path kData = fs::path(ECLAT_SOURCE_DIR) / "tests/data/animation";
const fs::path kSamples = fs::path(ECLAT_SOURCE_DIR) / ".." / "shared" / "gltf-samples";

constexpr float kTol = 1e-5f;

void expect_vec3(const glm::vec3& got, const glm::vec3& want, const char* what) {
    EXPECT_NEAR(got.x, want.x, kTol) << what;
    EXPECT_NEAR(got.y, want.y, kTol) << what;
    EXPECT_NEAR(got.z, want.z, kTol) << what;
}

// Same rotation: q and −q are one rotation.
void expect_rotation(const glm::quat& got, const glm::quat& want, const char* what) {
    float d = std::abs(glm::dot(glm::normalize(got), glm::normalize(want)));
    EXPECT_NEAR(d, 1.0f, kTol) << what << ": got (" << got.x << ", " << got.y << ", " << got.z << ", " << got.w << ")";
}

struct Posed {
    Scene scene;
    AnimationPlayer* player = nullptr;
    Entity node(int i) { return player->nodes[static_cast<std::size_t>(i)]; }
    const Transform& local(int i) { return scene.world.get<Transform>(node(i)); }
    void at(const std::string& clip, float time) {
        choose_animation(*player, AnimationChoice{clip, time});
        pose_scene(scene);
    }
};

Posed load(const fs::path& file) {
    Posed p{scene_from_gltf(file)};
    p.scene.world.view<AnimationPlayer>().each([&](Entity, AnimationPlayer& a) { p.player = &a; });
    return p;
}

TEST(AnimationClip, LoadsClipsWithDurationsAndChannels) {
    GltfAsset a = load_gltf(kData / "interpolation.gltf");
    ASSERT_EQ(a.animations->size(), 3u);
    const auto& clips = *a.animations;
    EXPECT_EQ(clips[0].name, "step");
    EXPECT_FLOAT_EQ(clips[0].duration, 2.0f);
    EXPECT_EQ(clips[1].channels.size(), 2u);
    EXPECT_EQ(clips[1].samplers[0].interpolation, Interpolation::cubic_spline);
    EXPECT_EQ(clips[1].samplers[1].width, 1);  // one morph target
    EXPECT_FLOAT_EQ(clips[1].duration, 2.0f);
    EXPECT_EQ(find_clip(clips, "turn"), 2);
    EXPECT_EQ(find_clip(clips, "1"), 1);
    EXPECT_EQ(find_clip(clips, "3"), -1);
    for (const auto& w : a.warnings) EXPECT_EQ(w.find("not played"), std::string::npos) << w;
}

// STEP: the value of the last key at or before t (keys 0, 1, 2 s: (0,0,0), (1,2,3), (4,5,6)).
TEST(AnimationClip, StepHoldsEachKeyUntilTheNext) {
    Posed p = load(kData / "interpolation.gltf");
    p.at("step", 0.0f);
    expect_vec3(p.local(0).translation, {0, 0, 0}, "t=0");
    p.at("step", 0.999f);
    expect_vec3(p.local(0).translation, {0, 0, 0}, "t=0.999");
    p.at("step", 1.0f);
    expect_vec3(p.local(0).translation, {1, 2, 3}, "t=1");
    p.at("step", 1.5f);
    expect_vec3(p.local(0).translation, {1, 2, 3}, "t=1.5");
    p.player->loop = false;
    p.at("step", 7.0f);  // clamped: the last key
    expect_vec3(p.local(0).translation, {4, 5, 6}, "t=7 (no loop)");
}

// CUBICSPLINE (spec appendix C): with td = t1 − t0, s = (t − t0) / td,
//   p = (2s³−3s²+1) v0 + td (s³−2s²+s) b0 + (−2s³+3s²) v1 + td (s³−s²) a1.
// Translation keys 0 s and 2 s: v0 = (0,0,0), b0 = (1,0,−1); a1 = (0.5,2,0), v1 = (2,1,0); the
// in-tangent of the first key and out-tangent of the last (9s, 7s) must not matter.
TEST(AnimationClip, CubicSplineFollowsTheSpecFormula) {
    Posed p = load(kData / "interpolation.gltf");
    // t = 0.5: s = 0.25, td = 2 → h00 = 0.84375, h10 = 2 × 0.140625 = 0.28125,
    // h01 = 0.15625, h11 = 2 × (−0.046875) = −0.09375.
    p.at("cubic", 0.5f);
    expect_vec3(p.local(0).translation,
                {0.28125f * 1 + 0.15625f * 2 + -0.09375f * 0.5f, 0.15625f * 1 + -0.09375f * 2, 0.28125f * -1}, "t=0.5");
    // t = 1: s = 0.5 → h00 = h01 = 0.5, h10 = 2 × 0.125 = 0.25, h11 = 2 × (−0.125) = −0.25.
    p.at("cubic", 1.0f);
    expect_vec3(p.local(0).translation, {0.25f + 1.0f - 0.125f, 0.5f - 0.5f, -0.25f}, "t=1");
    p.at("cubic", 2.0f);  // looping: the clip's end is its start again
    expect_vec3(p.local(0).translation, {0, 0, 0}, "t=2, looping");
    p.player->loop = false;
    p.at("cubic", 2.0f);
    expect_vec3(p.local(0).translation, {2, 1, 0}, "t=2 (last key, no loop)");
    p.player->loop = true;
    // Weights keys 0 s, 1 s: v0 = 0, b0 = 2; a1 = 0.5, v1 = 1. At t = 0.5 (clip time; the
    // weights sampler ends at 1 s): s = 0.5, td = 1 → 0.125 × 2 + 0.5 × 1 − 0.125 × 0.5.
    p.at("cubic", 0.5f);
    const MorphWeights& w = p.scene.world.get<MorphWeights>(p.node(0));
    ASSERT_EQ(w.weights.size(), 1u);
    EXPECT_NEAR(w.weights[0], 0.25f + 0.5f - 0.0625f, kTol);
}

// LINEAR rotation is spherical: halfway from identity to 90° about +Y is 45° about +Y (a
// component-wise lerp, renormalised, happens to agree halfway, so check a quarter too: 22.5°).
TEST(AnimationClip, LinearRotationSlerps) {
    Posed p = load(kData / "interpolation.gltf");
    p.at("turn", 0.5f);
    expect_rotation(p.local(0).rotation, glm::angleAxis(glm::radians(45.0f), glm::vec3(0, 1, 0)), "t=0.5");
    p.at("turn", 0.25f);
    expect_rotation(p.local(0).rotation, glm::angleAxis(glm::radians(22.5f), glm::vec3(0, 1, 0)), "t=0.25");
    expect_vec3(p.local(0).scale, {1, 1, 1}, "scale STEP before key 1");
    // Switching clips restores what the previous one animated: "turn" leaves translation alone,
    // so after "step" it is the node's own again (0.5, 0.25, 0.125).
    p.at("step", 1.5f);
    p.at("turn", 0.25f);
    expect_vec3(p.local(0).translation, {0.5f, 0.25f, 0.125f}, "rest translation back");
}

TEST(AnimationClip, LoopingWrapsTime) {
    EXPECT_FLOAT_EQ(clip_time(2.5f, 2.0f, true), 0.5f);
    EXPECT_FLOAT_EQ(clip_time(-0.5f, 2.0f, true), 1.5f);
    EXPECT_FLOAT_EQ(clip_time(2.5f, 2.0f, false), 2.0f);
    EXPECT_FLOAT_EQ(clip_time(1.0f, 0.0f, true), 0.0f);
}

TEST(AnimationClip, UnknownClipIsAnError) {
    Posed p = load(kData / "interpolation.gltf");
    try {
        choose_animation(p.scene.world, AnimationChoice{"walk", std::nullopt});
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no animation 'walk'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("'step'"), std::string::npos) << e.what();
    }
}

// Eight influences, JOINTS_0 u8 + JOINTS_1 u16, weights summing to 0.8 → 0.125 each. Joint k
// sits at (k, 0, 0) with an identity inverse bind, so every vertex moves by the mean of
// 0..7 = 3.5 along x; the skinned node's own transform (100, 100, 100) is ignored (spec).
TEST(Skin, EightInfluencesNormalisedAndTheMeshNodeIgnored) {
    Scene scene = scene_from_gltf(kData / "eight_influences.gltf");
    pose_scene(scene);
    Entity skinned;
    scene.world.view<Skin>().each([&](Entity e, Skin&) { skinned = e; });
    ASSERT_TRUE(skinned);
    const Skin& skin = scene.world.get<Skin>(skinned);
    ASSERT_EQ(skin.joint_matrices.size(), 8u);
    const MeshData& mesh = scene.meshes[scene.world.get<MeshRenderer>(skinned).mesh];
    ASSERT_EQ(mesh.joints1.size(), 4u);
    EXPECT_EQ(mesh.joints1[0], glm::u16vec4(4, 5, 6, 7));
    EXPECT_NEAR(mesh.weights0[2].y, 0.125f, 1e-6f);
    EXPECT_NEAR(mesh.weights1[2].w, 0.125f, 1e-6f);
    const glm::mat4 world = scene.world.get<WorldTransform>(skinned).matrix;
    glm::vec4 p(0.0f);
    for (int k = 0; k < 4; ++k) {
        p += mesh.weights0[1][k] * (skin.joint_matrices[mesh.joints0[1][k]] * glm::vec4(mesh.positions[1], 1));
        p += mesh.weights1[1][k] * (skin.joint_matrices[mesh.joints1[1][k]] * glm::vec4(mesh.positions[1], 1));
    }
    expect_vec3(glm::vec3(world * p), {1.0f + 3.5f, 0, 0}, "vertex 1 skinned, in world space");
    // The bounds follow the pose: the quad spans x 0..1, moved by joints 0..7 → 0..8 (a
    // conservative box), never the mesh node's (100, 100, 100).
    Bounds b = world_bounds(scene);
    EXPECT_NEAR(b.lo.x, 0.0f, kTol);
    EXPECT_NEAR(b.hi.x, 8.0f, kTol);
    EXPECT_NEAR(b.hi.y, 1.0f, kTol);
}

// BoxAnimated (Khronos sample): node 0 translation LINEAR, keys 0, 1.25, 2.5, 3.708329916 s with
// y = 0, 2.52, 2.52, 0; node 2 rotation LINEAR, keys 1.25, 2.5 s from (0,0,0,−1) (identity) to
// (1,0,0,4.49e-11) (180° about x), the shorter arc.
TEST(BoxAnimated, NodeAnimationMatchesHandInterpolation) {
    const fs::path file = kSamples / "BoxAnimated/glTF-Binary/BoxAnimated.glb";
    if (!fs::exists(file)) GTEST_SKIP() << "no glTF samples at " << kSamples;
    Posed p = load(file);
    ASSERT_NE(p.player, nullptr);
    ASSERT_EQ(p.player->clips->size(), 1u);
    EXPECT_NEAR((*p.player->clips)[0].duration, 3.708329916f, 1e-6f);
    p.at("0", 0.625f);  // halfway up: 2.52 / 2
    expect_vec3(p.local(0).translation, {0, 1.26f, 0}, "t=0.625");
    expect_rotation(p.local(2).rotation, glm::quat(1, 0, 0, 0), "t=0.625 (before the rotation's first key)");
    p.at("0", 1.875f);  // the plateau; rotation halfway: 90° about x
    expect_vec3(p.local(0).translation, {0, 2.52f, 0}, "t=1.875");
    expect_rotation(p.local(2).rotation, glm::angleAxis(glm::radians(90.0f), glm::vec3(1, 0, 0)), "t=1.875");
    p.at("0", 3.0f);  // falling: u = 0.5 / 1.208329916
    expect_vec3(p.local(0).translation, {0, 2.52f * (1.0f - 0.5f / 1.208329916f), 0}, "t=3");
    expect_rotation(p.local(2).rotation, glm::angleAxis(glm::radians(180.0f), glm::vec3(1, 0, 0)), "t=3 (after the last key)");
    // The propagation ran: node 2's world matrix carries node 0's translation.
    const glm::mat4& w = p.scene.world.get<WorldTransform>(p.node(2)).matrix;
    EXPECT_NEAR(w[3][1], 2.52f * (1.0f - 0.5f / 1.208329916f), kTol);
    // Looping: 3.708329916 + 0.625 shows the t = 0.625 pose again.
    p.at("0", 3.708329916f + 0.625f);
    EXPECT_NEAR(p.local(0).translation.y, 1.26f, 1e-4f);
}

// A scene file's "animation" key on a glTF placement poses it at load.
Scene scene_with_animation(const std::string& animation_json) {
    const fs::path file = fs::temp_directory_path() /
                          ("eclat-animation-scene-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                           ".json");
    // The scene names the repository's asset relative to its temporary folder, which confinement
    // (core/path_policy.hpp) lets in only with the repository as an --allow-path root.
    const std::string gltf = fs::relative(kData / "interpolation.gltf", file.parent_path()).generic_string();
    write_text_file_atomically(file, R"({"entities": [{"name": "placed", "gltf": ")" + gltf + R"(", "animation": )" +
                                         animation_json + "}]}");
    set_allowed_paths({ECLAT_SOURCE_DIR});
    struct Remove {
        fs::path f;
        ~Remove() {
            fs::remove(f);
            set_allowed_paths({});
        }
    } remove{file};
    return load_scene(file);
}

TEST(AnimationSceneFile, ClipByNameOrIndexAndTime) {
    for (const char* clip : {R"("step")", "0"}) {
        Scene scene = scene_with_animation(std::string(R"({"clip": )") + clip + R"(, "time": 1.5})");
        Entity mover;
        scene.world.view<Name>().each([&](Entity e, const Name& n) {
            if (n.value == "mover") mover = e;
        });
        ASSERT_TRUE(mover);
        expect_vec3(scene.world.get<Transform>(mover).translation, {1, 2, 3}, clip);
    }
}

TEST(AnimationSceneFile, UnknownClipNamesThePointerAndTheClips) {
    try {
        scene_with_animation(R"({"clip": "walk"})");
        FAIL() << "no error";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("/entities/0/animation/clip"), std::string::npos) << what;
        EXPECT_NE(what.find("no animation 'walk'"), std::string::npos) << what;
        EXPECT_NE(what.find("0 'step', 1 'cubic', 2 'turn'"), std::string::npos) << what;
    }
}

}  // namespace
}  // namespace eclat
