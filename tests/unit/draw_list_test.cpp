// build_draw_list's culling, automatic instancing and state sorting (render/frame/draw_list.hpp),
// on scenes built in code: which entities a view draws, which merge into one instanced draw,
// and in what order.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include <glm/gtc/matrix_transform.hpp>

#include "assets/shapes.hpp"
#include "core/transform.hpp"
#include "render/frame/draw_list.hpp"
#include "scene/animation.hpp"
#include "scene/bounds.hpp"

namespace eclat {
namespace {

// Camera at the origin looking down -Z, 90° vertical field, square, near 0.1, far 100: a point
// (x, y, z) with z < 0 is inside where |x|, |y| <= -z.
const glm::mat4 kProjection = glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 100.0f);
const glm::mat4 kView(1.0f);

std::uint32_t add_material(Scene& scene, AlphaMode alpha = AlphaMode::opaque) {
    Material m;
    m.alpha_mode = alpha;
    scene.materials.push_back(m);
    return static_cast<std::uint32_t>(scene.materials.size() - 1);
}

Entity add_entity(Scene& scene, std::uint32_t mesh, std::uint32_t material, glm::vec3 at) {
    Entity e = scene.world.create();
    scene.world.emplace<Transform>(e).translation = at;
    scene.world.emplace<WorldTransform>(e);
    scene.world.emplace<MeshRenderer>(e, MeshRenderer{mesh, material});
    return e;
}

Scene cube_scene() {
    Scene scene;
    scene.meshes.push_back(make_cube(1.0f));  // box ±0.5
    return scene;
}

std::set<std::uint32_t> drawn(const DrawList& list) {
    std::set<std::uint32_t> bits;
    for (const DrawItem& d : list.items) bits.insert(d.entity.bits());
    return bits;
}

DrawList build(const Scene& scene, const DrawListOptions& options) {
    DrawList list;
    build_draw_list(scene, DrawFilter::all, kView, scene.meshes.size(), options, list);
    return list;
}

DrawListOptions culling() {
    DrawListOptions o;
    o.projection = &kProjection;
    return o;
}

TEST(DrawListCulling, DrawsExactlyTheEntitiesWhoseBoxMeetsTheFrustum) {
    Scene scene = cube_scene();
    const auto m = add_material(scene);
    Entity inside = add_entity(scene, 0, m, {0, 0, -5});
    // The left plane is x = z; the box spans x, z ± 0.5. Its corner (x + 0.5, z - 0.5) is the one
    // nearest the inside.
    Entity straddling = add_entity(scene, 0, m, {-5.7f, 0, -5});  // corner (-5.2, -5.5): in by 0.3 along x
    Entity just_out = add_entity(scene, 0, m, {-6.3f, 0, -5});    // corner (-5.8, -5.5): out by 0.3 along x
    Entity far_left = add_entity(scene, 0, m, {-40, 0, -5});
    Entity behind = add_entity(scene, 0, m, {0, 0, 5});
    Entity past_far = add_entity(scene, 0, m, {0, 0, -101});
    Entity above = add_entity(scene, 0, m, {0, 9, -5});
    update_world_transforms(scene.world);

    const DrawList list = build(scene, culling());
    EXPECT_EQ(drawn(list), (std::set<std::uint32_t>{inside.bits(), straddling.bits()}));
    EXPECT_EQ(list.considered, 7u);
    EXPECT_EQ(list.culled, 5u);
    (void)just_out, (void)far_left, (void)behind, (void)past_far, (void)above;

    // No projection: no culling.
    EXPECT_EQ(build(scene, {}).items.size(), 7u);
}

TEST(DrawListCulling, UsesTheWorldTransformThroughTheHierarchy) {
    Scene scene = cube_scene();
    const auto m = add_material(scene);
    Entity parent = scene.world.create();
    scene.world.emplace<Transform>(parent).translation = {0, 0, -50};
    scene.world.emplace<WorldTransform>(parent);
    Entity child = add_entity(scene, 0, m, {0, 0, 60});  // world z = +10: behind the camera
    set_parent(scene.world, child, parent);
    Entity in_view = add_entity(scene, 0, m, {0, 0, 40});  // world z = -10
    set_parent(scene.world, in_view, parent);
    update_world_transforms(scene.world);
    EXPECT_EQ(drawn(build(scene, culling())), (std::set<std::uint32_t>{in_view.bits()}));
    (void)child;
}

TEST(DrawListCulling, ScaledAndRotatedBoxesKeepTheirCorners) {
    Scene scene = cube_scene();
    const auto m = add_material(scene);
    // A long thin bar far to the left, turned so its end reaches into the view: its centre's box
    // alone would be out, its rotated box is in.
    Entity bar = add_entity(scene, 0, m, {-12, 0, -5});
    Transform& t = scene.world.get<Transform>(bar);
    t.scale = {20.0f, 0.2f, 0.2f};
    t.rotation = glm::angleAxis(glm::radians(20.0f), glm::vec3(0, 1, 0));
    update_world_transforms(scene.world);
    // The bar's end nearest the view (local x = +0.5) lies at world x = -12 + 10 cos 20° ≈ -2.6,
    // z = -5 - 10 sin 20° ≈ -8.4: inside.
    EXPECT_EQ(build(scene, culling()).items.size(), 1u);
    t.scale = {2.0f, 0.2f, 0.2f};
    update_world_transforms(scene.world);
    EXPECT_EQ(build(scene, culling()).items.size(), 0u);
}

TEST(DrawListCulling, HeightDisplacementAndMarginGrowTheBox) {
    Scene scene = cube_scene();
    const auto m = add_material(scene);
    // Nearest corner (-6.1, -5.5): 0.6 / √2 ≈ 0.42 outside the left plane x = z. The reach is
    // added to every half extent, so it moves that corner out by reach × 2 / √2 ≈ 1.41 × reach.
    add_entity(scene, 0, m, {-6.6f, 0, -5});
    update_world_transforms(scene.world);
    EXPECT_EQ(build(scene, culling()).items.size(), 0u);

    // A height map moves the surface up to |scale| × max(|offset|, |1 - offset|) along the normal.
    scene.materials[m].maps[static_cast<int>(MapKind::height)].image = 0;
    scene.materials[m].height_scale = 0.2f;
    scene.materials[m].height_offset = 0.0f;
    EXPECT_EQ(build(scene, culling()).items.size(), 0u);  // 0.2 (0.28 along the normal) is not enough
    scene.materials[m].height_scale = 0.5f;
    EXPECT_EQ(build(scene, culling()).items.size(), 1u);
    scene.materials[m].height_offset = 0.5f;  // reach 0.25 (0.35 along the normal)
    EXPECT_EQ(build(scene, culling()).items.size(), 0u);
    scene.materials[m].maps[static_cast<int>(MapKind::height)].image = -1;

    DrawListOptions with_margin = culling();
    with_margin.margin = 0.5f;
    EXPECT_EQ(build(scene, with_margin).items.size(), 1u);
}

TEST(DrawListCulling, SkinnedMeshesAreCulledByTheirPose) {
    Scene scene = cube_scene();
    const auto m = add_material(scene);
    Entity e = add_entity(scene, 0, m, {0, 0, 5});  // rest pose behind the camera
    Skin& skin = scene.world.emplace<Skin>(e);
    skin.joint_lo = {glm::vec3(-0.5f)};
    skin.joint_hi = {glm::vec3(0.5f)};
    skin.joint_matrices = {glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -10))};  // posed: world z = -5
    update_world_transforms(scene.world);
    EXPECT_EQ(build(scene, culling()).items.size(), 1u);
    skin.joint_matrices[0] = glm::mat4(1.0f);
    EXPECT_EQ(build(scene, culling()).items.size(), 0u);
}

TEST(DrawListCulling, MorphWeightsGrowTheBox) {
    Scene scene = cube_scene();
    const auto m = add_material(scene);
    Entity e = add_entity(scene, 0, m, {0, 0, 1});  // box z 0.5 .. 1.5: behind the near plane
    MorphWeights& morph = scene.world.emplace<MorphWeights>(e);
    morph.weights = {0.0f};
    morph.extent = {glm::vec3(0, 0, 2)};
    update_world_transforms(scene.world);
    EXPECT_EQ(build(scene, culling()).items.size(), 0u);
    morph.weights[0] = 1.0f;  // may reach z = -1.5
    EXPECT_EQ(build(scene, culling()).items.size(), 1u);
}

TEST(DrawListCulling, OwnInstanceMatricesCountEachInstance) {
    Scene scene = cube_scene();
    const auto m = add_material(scene);
    Entity e = add_entity(scene, 0, m, {0, 0, 5});
    scene.world.emplace<Instances>(e).matrices = {glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -10))};
    update_world_transforms(scene.world);
    EXPECT_EQ(build(scene, culling()).items.size(), 1u);
    scene.world.get<Instances>(e).matrices.pop_back();
    EXPECT_EQ(build(scene, culling()).items.size(), 0u);
}

TEST(DrawListInstancing, RepeatedPairsBecomeOneDrawBlendedStayApart) {
    Scene scene = cube_scene();
    scene.meshes.push_back(make_uv_sphere(8, 4));
    const auto a = add_material(scene), b = add_material(scene), glass = add_material(scene, AlphaMode::blend);
    std::vector<Entity> cubes_a, spheres_a, cubes_b;
    for (int i = 0; i < 3; ++i) cubes_a.push_back(add_entity(scene, 0, a, {float(i), 0, -5}));
    for (int i = 0; i < 2; ++i) cubes_b.push_back(add_entity(scene, 0, b, {float(i), 1, -5}));
    spheres_a.push_back(add_entity(scene, 1, a, {0, 2, -5}));  // a pair of its own, one entity: a plain draw
    Entity near_glass = add_entity(scene, 0, glass, {0, 0, -3});
    Entity far_glass = add_entity(scene, 0, glass, {0, 0, -9});
    Entity own = add_entity(scene, 0, a, {0, -1, -5});  // EXT_mesh_gpu_instancing: keeps its own draw
    scene.world.emplace<Instances>(own).matrices = {glm::mat4(1.0f)};
    update_world_transforms(scene.world);

    DrawListOptions options = culling();
    options.instance = true;
    const DrawList list = build(scene, options);
    // Two batches (3 × cube/a, 2 × cube/b), the sphere, the own-instanced cube, two blended.
    ASSERT_EQ(list.items.size(), 6u);
    EXPECT_EQ(list.instances.size(), 5u);
    std::size_t batches = 0;
    for (const DrawItem& d : list.items) {
        if (d.instance_count == 0) continue;
        ++batches;
        const std::vector<Entity>& members = d.renderer->material == a ? cubes_a : cubes_b;
        ASSERT_EQ(d.instance_count, members.size());
        // Each instance's matrix is one member's model-view; together they are the members.
        std::set<std::uint32_t> got, want;
        for (std::uint32_t i = 0; i < d.instance_count; ++i) {
            const glm::mat4& mv = list.instances[d.first_instance + i];
            for (Entity e : members)
                if (mv == kView * scene.world.get<WorldTransform>(e).matrix) got.insert(e.bits());
        }
        for (Entity e : members) want.insert(e.bits());
        EXPECT_EQ(got, want);
    }
    EXPECT_EQ(batches, 2u);
    // Blended last, farthest first, never merged (one material, one mesh: they would be a pair).
    EXPECT_EQ(list.items[4].entity, far_glass);
    EXPECT_EQ(list.items[5].entity, near_glass);
    EXPECT_EQ(list.items[4].instance_count, 0u);
    // The own-instanced one is its own draw.
    EXPECT_EQ(std::count_if(list.items.begin(), list.items.end(), [&](const DrawItem& d) { return d.entity == own; }), 1);

    // Off: one item per entity, in world order.
    DrawListOptions plain = culling();
    EXPECT_EQ(build(scene, plain).items.size(), 9u);
    EXPECT_TRUE(build(scene, plain).instances.empty());
}

TEST(DrawListInstancing, CulledEntitiesLeaveTheBatch) {
    Scene scene = cube_scene();
    const auto a = add_material(scene);
    for (int i = 0; i < 10; ++i) add_entity(scene, 0, a, {0, 0, i < 4 ? -5.0f - float(i) : 5.0f + float(i)});
    update_world_transforms(scene.world);
    DrawListOptions options = culling();
    options.instance = true;
    const DrawList list = build(scene, options);
    ASSERT_EQ(list.items.size(), 1u);
    EXPECT_EQ(list.items[0].instance_count, 4u);
    EXPECT_EQ(list.culled, 6u);
}

TEST(DrawListSorting, OpaqueByFeatureSetThenMaterialThenMesh) {
    Scene scene = cube_scene();
    scene.meshes.push_back(make_uv_sphere(8, 4));
    const auto plain_b = add_material(scene), mapped = add_material(scene), plain_a = add_material(scene),
               masked = add_material(scene, AlphaMode::mask);
    scene.materials[mapped].maps[static_cast<int>(MapKind::normal)].image = 0;
    ASSERT_LT(material_feature_key(scene.materials[plain_a]), material_feature_key(scene.materials[mapped]));
    ASSERT_NE(material_feature_key(scene.materials[mapped]), material_feature_key(scene.materials[masked]));
    // World order (the view visits the newest first) mixes them up.
    add_entity(scene, 1, plain_a, {0, 0, -5});
    add_entity(scene, 0, mapped, {0, 0, -5});
    add_entity(scene, 0, plain_b, {0, 0, -5});
    add_entity(scene, 0, masked, {0, 0, -5});
    add_entity(scene, 0, plain_a, {0, 0, -5});
    add_entity(scene, 1, mapped, {0, 0, -5});
    update_world_transforms(scene.world);

    DrawListOptions options = culling();
    options.sort = true;
    const DrawList list = build(scene, options);
    ASSERT_EQ(list.items.size(), 6u);
    auto key = [&](const DrawItem& d) {
        return std::make_tuple(material_feature_key(scene.materials[d.renderer->material]), d.renderer->material,
                               d.renderer->mesh);
    };
    for (std::size_t i = 1; i < list.items.size(); ++i) EXPECT_LE(key(list.items[i - 1]), key(list.items[i])) << i;
    // Plain materials first: plain_b (index 0) before plain_a (index 2), cube before sphere.
    EXPECT_EQ(list.items[0].renderer->material, plain_b);
    EXPECT_EQ(list.items[1].renderer->material, plain_a);
    EXPECT_EQ(list.items[1].renderer->mesh, 0u);
    EXPECT_EQ(list.items[2].renderer->mesh, 1u);
}

TEST(DrawListSorting, ReusedListGivesTheSameResult) {
    Scene scene = cube_scene();
    const auto a = add_material(scene), b = add_material(scene);
    for (int i = 0; i < 50; ++i) add_entity(scene, 0, i % 3 ? a : b, {float(i % 7) - 3.0f, 0, -5.0f - float(i)});
    update_world_transforms(scene.world);
    DrawListOptions options = culling();
    options.instance = options.sort = true;
    DrawList reused;
    build_draw_list(scene, DrawFilter::all, kView, 1, options, reused);
    const std::vector<glm::mat4> first = reused.instances;
    build_draw_list(scene, DrawFilter::all, kView, 1, options, reused);
    EXPECT_EQ(reused.instances, first);
    EXPECT_EQ(reused.items.size(), 2u);
}

}  // namespace
}  // namespace eclat
