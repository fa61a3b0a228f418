// Skinning and morph targets on the GPU against a CPU reference. phong.vert (the program of the
// forward, deferred and shadow passes) runs with transform feedback capturing its view-space
// position and normal per vertex, with model-view = identity, so what comes back is the deformed
// mesh in its own space; the reference applies the glTF formulas to the mesh data here, in the
// test: morph (v + Σ w_k Δ_k), then skin (Σ weight_i × joint_matrix_i), normals through the
// inverse transpose. The joint matrices and weights are the ECS's (scene/animation), posed at
// the given times; what is tested is the shader and the per-draw upload (gpu_scene). The capture
// and the reference are in vertex_capture.hpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "render_fixture.hpp"
#include "scene/animation.hpp"
#include "scene/gltf_scene.hpp"
#include "vertex_capture.hpp"

namespace eclat::test {
namespace {

namespace fs = std::filesystem;
const fs::path kSamples = fs::path(ECLAT_SOURCE_DIR) / ".." / "shared" / "gltf-samples";

Entity first_with_mesh_of(const Scene& scene, bool skinned) {
    Entity found;
    scene.world.view<MeshRenderer>().each([&](Entity e, const MeshRenderer&) {
        if (found) return;
        if (skinned ? scene.world.has<Skin>(e) : scene.world.has<MorphWeights>(e)) found = e;
    });
    return found;
}

class SkinnedSample : public ::testing::TestWithParam<std::string> {};

TEST_P(SkinnedSample, GpuSkinningEqualsCpuReference) {
    const fs::path file = kSamples / GetParam();
    if (!fs::exists(file)) GTEST_SKIP() << "no glTF samples at " << kSamples;
    Scene scene = scene_from_gltf(file);
    const Entity e = first_with_mesh_of(scene, true);
    ASSERT_TRUE(e);
    const MeshData& m = scene.meshes[scene.world.get<MeshRenderer>(e).mesh];
    const float size = glm::length(m.bounds_max - m.bounds_min);
    float duration = 0.0f;
    scene.world.view<AnimationPlayer>().each([&](Entity, const AnimationPlayer& p) { duration = (*p.clips)[0].duration; });
    ASSERT_GT(duration, 0.0f);
    Captured rest;
    for (float fraction : {0.0f, 0.3f, 0.7f}) {
        const float t = fraction * duration;
        choose_animation(scene.world, AnimationChoice{"0", t});
        pose_scene(scene);
        const Captured gpu = run_on_gpu(scene, e);
        expect_same(gpu, run_on_cpu(scene, e), size, GetParam() + " at " + std::to_string(t) + " s");
        if (fraction == 0.0f) rest = gpu;
    }
    // The pose moved the mesh: the test would catch a shader that ignored the joints.
    float moved = 0.0f;
    const Captured last = run_on_gpu(scene, e);
    for (std::size_t i = 0; i < last.positions.size(); ++i)
        moved = std::max(moved, glm::length(last.positions[i] - rest.positions[i]));
    EXPECT_GT(moved, 0.01f * size);
}

INSTANTIATE_TEST_SUITE_P(Samples, SkinnedSample,
                         ::testing::Values("RiggedSimple/glTF-Binary/RiggedSimple.glb", "CesiumMan/glTF-Binary/CesiumMan.glb"),
                         [](const auto& param_info) { return fs::path(param_info.param).stem().string(); });

// AnimatedMorphCube at weights 0, 0.5 and 1 on each target (set directly, no animation).
TEST(MorphTargets, AnimatedMorphCubeEqualsCpuReference) {
    const fs::path file = kSamples / "AnimatedMorphCube/glTF-Binary/AnimatedMorphCube.glb";
    if (!fs::exists(file)) GTEST_SKIP() << "no glTF samples at " << kSamples;
    Scene scene = scene_from_gltf(file);
    const Entity e = first_with_mesh_of(scene, false);
    ASSERT_TRUE(e);
    MorphWeights& w = scene.world.get<MorphWeights>(e);
    ASSERT_GE(w.weights.size(), 2u);
    const MeshData& m = scene.meshes[scene.world.get<MeshRenderer>(e).mesh];
    const float size = glm::length(m.bounds_max - m.bounds_min);
    std::vector<glm::vec3> at_zero;
    for (float weight : {0.0f, 0.5f, 1.0f}) {
        for (float& x : w.weights) x = 0.0f;
        w.weights[0] = weight;
        w.weights[1] = 1.0f - weight;
        const Captured gpu = run_on_gpu(scene, e);
        expect_same(gpu, run_on_cpu(scene, e), size, "weights " + std::to_string(weight) + ", " + std::to_string(1.0f - weight));
        if (weight == 0.0f) at_zero = gpu.positions;
        else {
            float moved = 0.0f;
            for (std::size_t i = 0; i < at_zero.size(); ++i) moved = std::max(moved, glm::length(gpu.positions[i] - at_zero[i]));
            EXPECT_GT(moved, 0.01f * size) << "the weights must move the cube";
        }
    }
}

// Our own asset's morph target carries NORMAL deltas too (AnimatedMorphCube's are all zero).
TEST(MorphTargets, NormalDeltasEqualCpuReference) {
    Scene scene = scene_from_gltf(source_path("tests/data/animation/interpolation.gltf"));
    const Entity e = first_with_mesh_of(scene, false);
    ASSERT_TRUE(e);
    MorphWeights& w = scene.world.get<MorphWeights>(e);
    ASSERT_EQ(w.weights.size(), 1u);
    EXPECT_FLOAT_EQ(w.weights[0], 0.25f);  // the mesh's default weights
    for (float weight : {0.0f, 0.5f, 1.0f}) {
        w.weights[0] = weight;
        const Captured gpu = run_on_gpu(scene, e);
        expect_same(gpu, run_on_cpu(scene, e), 1.0f, "weight " + std::to_string(weight));
        // vertex 0: normal (0,0,1) + w (1,0,0), normalised
        EXPECT_NEAR(gpu.normals[0].x, weight / std::sqrt(1.0f + weight * weight), 1e-4f);
        EXPECT_NEAR(gpu.positions[2].z, 3.0f * weight, 1e-5f);
    }
}

// The eight-influence asset (JOINTS_1/WEIGHTS_1 used, u8 + u16 joints) on the GPU.
TEST(Skinning, EightInfluencesOnTheGpu) {
    Scene scene = scene_from_gltf(source_path("tests/data/animation/eight_influences.gltf"));
    const Entity e = first_with_mesh_of(scene, true);
    ASSERT_TRUE(e);
    const Captured gpu = run_on_gpu(scene, e);
    expect_same(gpu, run_on_cpu(scene, e), 1.0f, "eight influences");
    // Joint k at x = k, equal weights: +3.5 along x, in the skinned entity's space (its world is
    // (100, 100, 100), undone by the joint matrices).
    const glm::mat4 world = scene.world.get<WorldTransform>(e).matrix;
    EXPECT_NEAR((world * glm::vec4(gpu.positions[1], 1.0f)).x, 4.5f, 1e-4f);
}

// tests/data/animation/long_skin.gltf (make_long_skin.py): one skin of 300 joints, a chain along
// +x (joint k child of k - 1, translated by 1; inverse bind = translate(-k, 0, 0)), every joint
// rotated by the clip "curl" from identity at 0 s to 1.2° about (0.2, 0.1, 1) at 1 s; eight
// influences per vertex, JOINTS_0 and JOINTS_1 unsigned short, indices up to 299.
namespace long_skin {
constexpr int kJoints = 300;
constexpr double kCurlRadians = 1.2 * 3.14159265358979323846 / 180.0;
const glm::dvec3 kCurlAxis = glm::normalize(glm::dvec3(0.2, 0.1, 1.0));

// Joint k's matrix by hand, in double: the ribbon entity's inverse world (translate(0, 0, -5))
// × joint k's world (R, then k × (translate(1, 0, 0) R)) × its inverse bind matrix. LINEAR
// slerp from identity to R(θ) at fraction t is R(tθ) about the same axis.
std::vector<glm::dmat4> joint_matrices(double t) {
    const glm::dmat4 rotation = glm::mat4_cast(glm::angleAxis(t * kCurlRadians, kCurlAxis));
    const glm::dmat4 step = glm::translate(glm::dmat4(1.0), glm::dvec3(1.0, 0.0, 0.0));
    const glm::dmat4 to_ribbon = glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.0, -5.0));
    std::vector<glm::dmat4> out;
    glm::dmat4 world = rotation;
    for (int k = 0; k < kJoints; ++k) {
        if (k > 0) world = world * step * rotation;
        out.push_back(to_ribbon * world * glm::translate(glm::dmat4(1.0), glm::dvec3(-k, 0.0, 0.0)));
    }
    return out;
}
}  // namespace long_skin

// The ECS's joint matrices of the 300-joint chain equal the chain composed by hand, at two times
// (the GPU test below trusts them as its CPU reference).
TEST(Skinning, LongChainJointMatricesEqualTheChainByHand) {
    Scene scene = scene_from_gltf(source_path("tests/data/animation/long_skin.gltf"));
    const Entity e = first_with_mesh_of(scene, true);
    ASSERT_TRUE(e);
    for (float t : {0.35f, 0.9f}) {
        choose_animation(scene.world, AnimationChoice{"curl", t});
        pose_scene(scene);
        const Skin& skin = scene.world.get<Skin>(e);
        ASSERT_EQ(skin.joint_matrices.size(), static_cast<std::size_t>(long_skin::kJoints));
        const std::vector<glm::dmat4> expected = long_skin::joint_matrices(t);
        double worst_linear = 0.0, worst_translation = 0.0;
        for (int k = 0; k < long_skin::kJoints; ++k)
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 3; ++r) {
                    const double d = std::abs(static_cast<double>(skin.joint_matrices[static_cast<std::size_t>(k)][c][r]) -
                                              expected[static_cast<std::size_t>(k)][c][r]);
                    double& worst = c < 3 ? worst_linear : worst_translation;
                    worst = std::max(worst, d);
                }
        // Float composition of 300 joints against double: 1e-4 of a rotation's unit entries and
        // of the 300-unit chain's extent.
        EXPECT_LT(worst_linear, 1e-4) << "at " << t << " s";
        EXPECT_LT(worst_translation, 1e-4 * long_skin::kJoints) << "at " << t << " s";
    }
}

// 300 joints and eight influences on the GPU (phong.vert through transform feedback) against the
// CPU formula, at two times; vertices near the end hang on joints past 255 only.
TEST(Skinning, LongChainOnTheGpuEqualsCpuReference) {
    Scene scene = scene_from_gltf(source_path("tests/data/animation/long_skin.gltf"));
    const Entity e = first_with_mesh_of(scene, true);
    ASSERT_TRUE(e);
    const MeshData& m = scene.meshes[scene.world.get<MeshRenderer>(e).mesh];
    ASSERT_FALSE(m.joints1.empty());
    EXPECT_EQ(m.joints1.back(), glm::u16vec4(long_skin::kJoints - 1));  // the tip: joint 299 on all four
    const float size = glm::length(m.bounds_max - m.bounds_min);
    for (float t : {0.35f, 0.9f}) {
        choose_animation(scene.world, AnimationChoice{"curl", t});
        pose_scene(scene);
        const Captured gpu = run_on_gpu(scene, e);
        expect_same(gpu, run_on_cpu(scene, e), size, "long_skin.gltf at " + std::to_string(t) + " s");
        // The tip really moved: at 0.9 s the chain has curled through 0.9 × 360°, so the tip
        // (x = 300 at rest) lies within the helix's few tens of units of the root.
        const glm::vec3 tip = gpu.positions.back();
        EXPECT_GT(glm::length(tip - m.positions.back()), 0.1f * size) << "at " << t << " s";
    }
}

}  // namespace
}  // namespace eclat::test
