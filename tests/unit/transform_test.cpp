#include "core/transform.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <random>

using eclat::Entity;
using eclat::Hierarchy;
using eclat::Transform;
using eclat::World;
using eclat::WorldTransform;

namespace {

::testing::AssertionResult near(const glm::mat4& got, const glm::mat4& want, float eps = 1e-5f) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (std::abs(got[c][r] - want[c][r]) > eps)
                return ::testing::AssertionFailure()
                       << "column " << c << " row " << r << ": got " << got[c][r] << ", want " << want[c][r];
    return ::testing::AssertionSuccess();
}

glm::mat4 columns(glm::vec3 x, glm::vec3 y, glm::vec3 z, glm::vec3 t = glm::vec3(0.0f)) {
    return glm::mat4(glm::vec4(x, 0), glm::vec4(y, 0), glm::vec4(z, 0), glm::vec4(t, 1));
}
glm::mat4 diag(glm::vec3 s) { return columns({s.x, 0, 0}, {0, s.y, 0}, {0, 0, s.z}); }

glm::quat quarter_turn(glm::vec3 axis) { return glm::angleAxis(glm::radians(90.0f), axis); }

// The three levels of the reference chain, with their matrices written out by hand.
const Transform level1{{1, 2, 3}, quarter_turn({0, 0, 1}), {2, 2, 2}, {}};
const Transform level2{{0, 1, 0}, quarter_turn({1, 0, 0}), {1, 3, 1}, {}};
const Transform level3{{4, 0, 0}, quarter_turn({0, 1, 0}), {0.5f, 0.5f, 0.5f}, {}};
const glm::mat4 hand1 = columns({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 2, 3}) * columns({0, 1, 0}, {-1, 0, 0}, {0, 0, 1}) *
                        diag({2, 2, 2});
const glm::mat4 hand2 = columns({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 1, 0}) * columns({1, 0, 0}, {0, 0, 1}, {0, -1, 0}) *
                        diag({1, 3, 1});
const glm::mat4 hand3 = columns({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {4, 0, 0}) * columns({0, 0, -1}, {0, 1, 0}, {1, 0, 0}) *
                        diag({0.5f, 0.5f, 0.5f});

glm::mat4 world_of(World& world, Entity e) { return world.get<WorldTransform>(e).matrix; }

// World matrix by walking up the parents, the slow obvious way.
glm::mat4 naive_world(const World& world, Entity e) {
    glm::mat4 m(1.0f);
    for (Entity a = e; a; a = eclat::parent_of(world, a))
        if (const auto* t = world.try_get<Transform>(a)) m = eclat::local_matrix(*t) * m;
    return m;
}

}  // namespace

TEST(TransformLocalMatrix, IsTranslateRotateScale) {
    EXPECT_TRUE(near(eclat::local_matrix(Transform{}), glm::mat4(1.0f)));
    EXPECT_TRUE(near(eclat::local_matrix(level1), hand1));
    EXPECT_TRUE(near(eclat::local_matrix(level2), hand2));
    EXPECT_TRUE(near(eclat::local_matrix(level3), hand3));
}

TEST(TransformLocalMatrix, GivenMatrixOverridesTrs) {
    Transform t = level1;
    t.matrix = hand2;
    EXPECT_TRUE(near(eclat::local_matrix(t), hand2));
}

TEST(TransformHierarchy, ThreeLevelChainWorldMatrices) {
    World world;
    const Entity a = world.create(), b = world.create(), c = world.create();
    world.emplace<Transform>(a, level1);
    world.emplace<Transform>(b, level2);
    world.emplace<Transform>(c, level3);
    eclat::set_parent(world, b, a);
    eclat::set_parent(world, c, b);
    eclat::update_world_transforms(world);

    EXPECT_TRUE(near(world_of(world, a), hand1));
    EXPECT_TRUE(near(world_of(world, b), hand1 * hand2));
    EXPECT_TRUE(near(world_of(world, c), hand1 * hand2 * hand3));
    // (1,1,1) in c's space, pushed through S, R, T of each level on paper: (-2, 11, 6).
    const glm::vec4 p = world_of(world, c) * glm::vec4(1, 1, 1, 1);
    EXPECT_NEAR(p.x, -2.0f, 1e-5f);
    EXPECT_NEAR(p.y, 11.0f, 1e-5f);
    EXPECT_NEAR(p.z, 6.0f, 1e-5f);
}

TEST(TransformHierarchy, ChildCreatedBeforeParent) {
    World world;
    const Entity c = world.create(), b = world.create(), a = world.create();  // leaf first
    world.emplace<Transform>(c, level3);
    world.emplace<Transform>(b, level2);
    world.emplace<Transform>(a, level1);
    eclat::set_parent(world, c, b);  // linked bottom-up too
    eclat::set_parent(world, b, a);
    eclat::update_world_transforms(world);
    EXPECT_TRUE(near(world_of(world, c), hand1 * hand2 * hand3));
    EXPECT_TRUE(near(world_of(world, b), hand1 * hand2));
}

TEST(TransformHierarchy, ReparentingMovesTheSubtree) {
    World world;
    const Entity a = world.create(), b = world.create(), c = world.create(), d = world.create();
    world.emplace<Transform>(a, level1);
    world.emplace<Transform>(b, level2);
    world.emplace<Transform>(c, level3);
    world.emplace<Transform>(d, Transform{{0, 0, 7}, {1, 0, 0, 0}, {1, 1, 1}, {}});
    eclat::set_parent(world, c, a);
    eclat::set_parent(world, d, c);
    eclat::update_world_transforms(world);
    EXPECT_TRUE(near(world_of(world, d), hand1 * hand3 * glm::translate(glm::mat4(1), {0, 0, 7})));

    eclat::set_parent(world, c, b);
    EXPECT_EQ(eclat::parent_of(world, c), b);
    EXPECT_TRUE(eclat::children_of(world, a).empty());
    EXPECT_EQ(eclat::children_of(world, b), std::vector<Entity>{c});
    eclat::update_world_transforms(world);
    EXPECT_TRUE(near(world_of(world, c), hand2 * hand3));
    EXPECT_TRUE(near(world_of(world, d), hand2 * hand3 * glm::translate(glm::mat4(1), {0, 0, 7})));

    eclat::set_parent(world, c, Entity::null());  // detach: c becomes a root
    EXPECT_FALSE(eclat::parent_of(world, c));
    EXPECT_TRUE(eclat::children_of(world, b).empty());
    eclat::update_world_transforms(world);
    EXPECT_TRUE(near(world_of(world, c), hand3));
}

TEST(TransformHierarchy, CycleIsRefusedAndChangesNothing) {
    World world;
    const Entity a = world.create(), b = world.create(), c = world.create();
    eclat::set_parent(world, b, a);
    eclat::set_parent(world, c, b);
    // ASSERT: after a missed refusal the hierarchy has a loop and walking it would never end.
    ASSERT_THROW(eclat::set_parent(world, a, a), eclat::Error);
    ASSERT_THROW(eclat::set_parent(world, a, b), eclat::Error);
    ASSERT_THROW(eclat::set_parent(world, a, c), eclat::Error);
    EXPECT_FALSE(eclat::parent_of(world, a));
    EXPECT_EQ(eclat::parent_of(world, b), a);
    EXPECT_EQ(eclat::parent_of(world, c), b);
    EXPECT_EQ(eclat::children_of(world, a), std::vector<Entity>{b});
    eclat::set_parent(world, c, a);  // moving down the other way is fine
    EXPECT_EQ(eclat::children_of(world, a), (std::vector<Entity>{b, c}));
}

TEST(TransformHierarchy, ChildrenKeepOrderWhenOneLeavesTheMiddle) {
    World world;
    const Entity p = world.create(), other = world.create();
    std::vector<Entity> kids;
    for (int i = 0; i < 4; ++i) {
        kids.push_back(world.create());
        eclat::set_parent(world, kids.back(), p);
    }
    EXPECT_EQ(eclat::children_of(world, p), kids);
    eclat::set_parent(world, kids[1], other);
    EXPECT_EQ(eclat::children_of(world, p), (std::vector<Entity>{kids[0], kids[2], kids[3]}));
    eclat::set_parent(world, kids[0], other);
    eclat::set_parent(world, kids[3], other);
    EXPECT_EQ(eclat::children_of(world, p), std::vector<Entity>{kids[2]});
    EXPECT_EQ(eclat::children_of(world, other), (std::vector<Entity>{kids[1], kids[0], kids[3]}));
    eclat::set_parent(world, kids[2], p);  // same parent again: no-op, no duplicate
    EXPECT_EQ(eclat::children_of(world, p), std::vector<Entity>{kids[2]});
}

// Rule: destroying a parent orphans its children.
TEST(TransformHierarchy, DestroyingParentOrphansChildren) {
    World world;
    const Entity root = world.create(), parent = world.create(), sibling = world.create();
    const Entity k1 = world.create(), k2 = world.create();
    world.emplace<Transform>(root, level1);
    world.emplace<Transform>(parent, level2);
    world.emplace<Transform>(k1, level3);
    world.emplace<Transform>(k2, level3);
    eclat::set_parent(world, parent, root);
    eclat::set_parent(world, sibling, root);
    eclat::set_parent(world, k1, parent);
    eclat::set_parent(world, k2, parent);

    world.destroy(parent);
    EXPECT_TRUE(world.valid(k1));
    EXPECT_TRUE(world.valid(k2));
    EXPECT_FALSE(eclat::parent_of(world, k1));
    EXPECT_FALSE(eclat::parent_of(world, k2));
    EXPECT_EQ(world.get<Hierarchy>(k1).next_sibling, Entity::null());
    EXPECT_EQ(world.get<Hierarchy>(k2).prev_sibling, Entity::null());
    EXPECT_EQ(eclat::children_of(world, root), std::vector<Entity>{sibling});
    EXPECT_EQ(world.get<Hierarchy>(sibling).prev_sibling, Entity::null());

    eclat::update_world_transforms(world);  // must not touch the dead parent
    EXPECT_TRUE(near(world_of(world, k1), hand3));
    EXPECT_TRUE(near(world_of(world, root), hand1));

    // The recycled slot must not inherit any links.
    const Entity fresh = world.create();
    EXPECT_TRUE(eclat::children_of(world, fresh).empty());
    EXPECT_FALSE(eclat::parent_of(world, fresh));
}

TEST(TransformHierarchy, RemovingHierarchyComponentUnlinks) {
    World world;
    const Entity a = world.create(), b = world.create(), c = world.create();
    eclat::set_parent(world, b, a);
    eclat::set_parent(world, c, b);
    EXPECT_TRUE(world.remove<Hierarchy>(b));
    EXPECT_TRUE(eclat::children_of(world, a).empty());
    EXPECT_FALSE(eclat::parent_of(world, c));
}

TEST(TransformHierarchy, DestroySubtreeTakesDescendants) {
    World world;
    const Entity root = world.create(), a = world.create(), b = world.create();
    const Entity a1 = world.create(), a1x = world.create(), keep = world.create();
    eclat::set_parent(world, a, root);
    eclat::set_parent(world, b, root);
    eclat::set_parent(world, a1, a);
    eclat::set_parent(world, a1x, a1);
    eclat::set_parent(world, keep, b);
    eclat::destroy_subtree(world, a);
    EXPECT_FALSE(world.valid(a));
    EXPECT_FALSE(world.valid(a1));
    EXPECT_FALSE(world.valid(a1x));
    EXPECT_EQ(eclat::children_of(world, root), std::vector<Entity>{b});
    EXPECT_EQ(eclat::parent_of(world, keep), b);
    EXPECT_EQ(world.alive(), 3u);
}

TEST(TransformHierarchy, NodeWithoutTransformPassesParentMatrixThrough) {
    World world;
    const Entity a = world.create(), group = world.create(), leaf = world.create();
    const Entity top_group = world.create(), top_leaf = world.create();
    world.emplace<Transform>(a, level1);
    world.emplace<Transform>(leaf, level3);
    world.emplace<Transform>(top_leaf, level2);
    eclat::set_parent(world, group, a);
    eclat::set_parent(world, leaf, group);
    eclat::set_parent(world, top_leaf, top_group);  // a root without a Transform
    eclat::update_world_transforms(world);
    EXPECT_TRUE(near(world_of(world, leaf), hand1 * hand3));
    EXPECT_TRUE(near(world_of(world, top_leaf), hand2));
    EXPECT_FALSE(world.has<WorldTransform>(group));
}

TEST(TransformHierarchy, StaleHandlesThrow) {
    World world;
    const Entity alive = world.create(), dead = world.create();
    world.destroy(dead);
    EXPECT_THROW(eclat::set_parent(world, dead, alive), eclat::Error);
    EXPECT_THROW(eclat::set_parent(world, alive, dead), eclat::Error);
    EXPECT_THROW(eclat::parent_of(world, dead), eclat::Error);
    EXPECT_THROW(eclat::children_of(world, dead), eclat::Error);
    EXPECT_THROW(eclat::destroy_subtree(world, dead), eclat::Error);
    EXPECT_TRUE(eclat::children_of(world, alive).empty());
}

// Random re-parenting (cycles refused), destruction and updates against a naive walk up.
TEST(TransformHierarchy, RandomEditsMatchNaiveWorldMatrices) {
    World world;
    std::mt19937 rng(99);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    std::vector<Entity> nodes;
    auto add_node = [&] {
        const Entity e = world.create();
        const glm::vec3 axis = glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)) + 1e-3f);
        world.emplace<Transform>(e, Transform{{unit(rng), unit(rng), unit(rng)},
                                              glm::angleAxis(unit(rng) * 3.0f, axis),
                                              glm::vec3(1.0f + 0.5f * unit(rng)),
                                              {}});
        nodes.push_back(e);
    };
    for (int i = 0; i < 40; ++i) add_node();
    auto pick = [&] { return nodes[std::uniform_int_distribution<std::size_t>(0, nodes.size() - 1)(rng)]; };

    int refused = 0;
    for (int step = 0; step < 400; ++step) {
        const int op = std::uniform_int_distribution<int>(0, 19)(rng);
        if (op == 0) {
            const Entity e = pick();
            world.destroy(e);
            nodes.erase(std::find(nodes.begin(), nodes.end(), e));
            add_node();
        } else {
            const Entity child = pick();
            const Entity parent = op == 1 ? Entity::null() : pick();
            bool is_ancestor_or_self = false;
            for (Entity a = parent; a; a = eclat::parent_of(world, a)) is_ancestor_or_self |= a == child;
            try {
                eclat::set_parent(world, child, parent);
                ASSERT_FALSE(is_ancestor_or_self) << "step " << step;
                ASSERT_EQ(eclat::parent_of(world, child), parent);
            } catch (const eclat::Error&) {
                ASSERT_TRUE(is_ancestor_or_self) << "step " << step;
                ++refused;
            }
        }
        if (step % 20 == 0) {
            eclat::update_world_transforms(world);
            for (Entity e : nodes) ASSERT_TRUE(near(world_of(world, e), naive_world(world, e), 1e-4f)) << "step " << step;
        }
    }
    EXPECT_GT(refused, 0);  // the cycle path was exercised
    // Every parent link is mirrored by exactly one entry in the parent's child list.
    for (Entity e : nodes) {
        const Entity p = eclat::parent_of(world, e);
        if (!p) continue;
        const auto kids = eclat::children_of(world, p);
        EXPECT_EQ(std::count(kids.begin(), kids.end(), e), 1);
    }
}
