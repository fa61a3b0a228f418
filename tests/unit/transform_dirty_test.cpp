// Incremental transform propagation (issue 15): update_world_transforms recomputes only what a
// changed local Transform (or a structural edit) reaches, and always lands on the same bits as a
// from-scratch propagation, computed here independently, top down, by recursion.
#include "core/transform.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <random>
#include <vector>

using eclat::Entity;
using eclat::Transform;
using eclat::World;
using eclat::WorldTransform;

namespace {

bool same_bits(const glm::mat4& a, const glm::mat4& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// World matrix from scratch: the nearest transformed ancestor's matrix (identity above the
// roots) times the local one, the product update_world_transforms forms.
glm::mat4 reference_world(const World& world, Entity e, std::map<std::uint32_t, glm::mat4>& memo) {
    if (auto it = memo.find(e.bits()); it != memo.end()) return it->second;
    const Entity parent = eclat::parent_of(world, e);
    const glm::mat4 above = parent ? reference_world(world, parent, memo) : glm::mat4(1.0f);
    const Transform* t = world.try_get<Transform>(e);
    const glm::mat4 m = t ? above * eclat::local_matrix(*t) : above;
    memo[e.bits()] = m;
    return m;
}

// Every transformed entity's WorldTransform equals the reference, bit for bit.
::testing::AssertionResult matches_full_propagation(const World& world, const std::vector<Entity>& entities) {
    std::map<std::uint32_t, glm::mat4> memo;
    for (Entity e : entities) {
        if (!world.has<Transform>(e)) continue;
        const auto* w = world.try_get<WorldTransform>(e);
        if (!w) return ::testing::AssertionFailure() << eclat::to_string(e) << " has no WorldTransform";
        if (!same_bits(w->matrix, reference_world(world, e, memo)))
            return ::testing::AssertionFailure() << eclat::to_string(e) << ": world matrix differs from a full propagation";
    }
    return ::testing::AssertionSuccess();
}

Transform random_transform(std::mt19937& rng) {
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    const glm::vec3 axis = glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)) + 1e-3f);
    return Transform{{unit(rng), unit(rng), unit(rng)},
                     glm::angleAxis(3.0f * unit(rng), axis),
                     glm::vec3(1.0f + 0.5f * unit(rng)),
                     {}};
}

// A forest: `roots` roots, each with `per_root` children, each of which has two leaves.
struct Forest {
    World world;
    std::vector<Entity> all, roots, middles;
    explicit Forest(int root_count = 4, int per_root = 5) {
        std::mt19937 rng(3);
        auto add = [&](Entity parent) {
            const Entity e = world.create();
            world.emplace<Transform>(e, random_transform(rng));
            if (parent) eclat::set_parent(world, e, parent);
            all.push_back(e);
            return e;
        };
        for (int r = 0; r < root_count; ++r) {
            const Entity root = add(Entity::null());
            roots.push_back(root);
            for (int m = 0; m < per_root; ++m) {
                const Entity middle = add(root);
                middles.push_back(middle);
                add(middle);
                add(middle);
            }
        }
    }
    std::map<std::uint32_t, glm::mat4> snapshot() const {
        std::map<std::uint32_t, glm::mat4> s;
        for (Entity e : all) s[e.bits()] = world.get<WorldTransform>(e).matrix;
        return s;
    }
};

}  // namespace

TEST(TransformDirty, SettledSceneRecomputesNothing) {
    Forest f;
    EXPECT_EQ(eclat::update_world_transforms(f.world), f.all.size());  // first call: everything
    const auto before = f.snapshot();
    EXPECT_EQ(eclat::update_world_transforms(f.world), 0u);
    // Writing the value a Transform already has is no change either.
    f.world.get<Transform>(f.roots[1]) = Transform(f.world.get<Transform>(f.roots[1]));
    EXPECT_EQ(eclat::update_world_transforms(f.world), 0u);
    EXPECT_EQ(f.snapshot(), before);
}

TEST(TransformDirty, MovingOneParentRecomputesExactlyItsSubtree) {
    Forest f;
    eclat::update_world_transforms(f.world);
    const auto before = f.snapshot();
    const Entity moved = f.middles[7];  // a middle node of the second root: itself and two leaves
    f.world.get<Transform>(moved).translation += glm::vec3(0.5f, -2.0f, 1.0f);
    EXPECT_EQ(eclat::update_world_transforms(f.world), 3u);
    EXPECT_TRUE(matches_full_propagation(f.world, f.all));
    const auto after = f.snapshot();
    std::vector<Entity> subtree = eclat::children_of(f.world, moved);
    subtree.push_back(moved);
    for (Entity e : f.all) {
        const bool inside = std::find(subtree.begin(), subtree.end(), e) != subtree.end();
        EXPECT_EQ(!same_bits(before.at(e.bits()), after.at(e.bits())), inside) << eclat::to_string(e);
    }

    // A root's rotation reaches its 5 middles and 10 leaves; a leaf's scale reaches itself.
    f.world.get<Transform>(f.roots[2]).rotation = glm::angleAxis(0.3f, glm::vec3(0, 1, 0));
    EXPECT_EQ(eclat::update_world_transforms(f.world), 16u);
    f.world.get<Transform>(eclat::children_of(f.world, f.middles[0])[1]).scale = glm::vec3(2.0f);
    EXPECT_EQ(eclat::update_world_transforms(f.world), 1u);
    // A glTF-style matrix override is a change too, and so is dropping it again.
    f.world.get<Transform>(f.middles[3]).matrix = glm::mat4(2.0f);
    EXPECT_EQ(eclat::update_world_transforms(f.world), 3u);
    f.world.get<Transform>(f.middles[3]).matrix.reset();
    EXPECT_EQ(eclat::update_world_transforms(f.world), 3u);
    EXPECT_TRUE(matches_full_propagation(f.world, f.all));
}

TEST(TransformDirty, StructuralEditsAreSeen) {
    Forest f;
    eclat::update_world_transforms(f.world);
    // Re-parenting moves the subtree under its new parent.
    eclat::set_parent(f.world, f.middles[0], f.roots[3]);
    eclat::update_world_transforms(f.world);
    EXPECT_TRUE(matches_full_propagation(f.world, f.all));
    // A middle node that loses its Transform passes its parent's matrix through to its leaves...
    f.world.remove<Transform>(f.middles[4]);
    eclat::update_world_transforms(f.world);
    EXPECT_TRUE(matches_full_propagation(f.world, f.all));
    // ...and one that gains one again moves them.
    f.world.emplace<Transform>(f.middles[4], Transform{{0, 3, 0}, {1, 0, 0, 0}, {1, 1, 1}, {}});
    eclat::update_world_transforms(f.world);
    EXPECT_TRUE(matches_full_propagation(f.world, f.all));
    // A removed WorldTransform comes back.
    f.world.remove<WorldTransform>(f.all[5]);
    eclat::update_world_transforms(f.world);
    EXPECT_TRUE(matches_full_propagation(f.world, f.all));
    // A moved World keeps working (its state moves with it).
    World moved = std::move(f.world);
    moved.get<Transform>(f.roots[0]).translation.x += 1.0f;
    EXPECT_EQ(eclat::update_world_transforms(moved), 13u);  // root 0, the 4 middles it kept, their 8 leaves
    EXPECT_TRUE(matches_full_propagation(moved, f.all));
}

// N random edits (transform writes, re-parenting, detaching, creating, destroying, losing and
// gaining a Transform), an update after every few: always equal to a full propagation.
TEST(TransformDirty, RandomEditsEqualFullPropagation) {
    Forest f(6, 6);
    World& world = f.world;
    std::vector<Entity>& all = f.all;
    std::mt19937 rng(2026);
    auto pick = [&] { return all[std::uniform_int_distribution<std::size_t>(0, all.size() - 1)(rng)]; };
    std::size_t recomputed = 0, updates = 0;
    for (int step = 0; step < 1500; ++step) {
        const int op = std::uniform_int_distribution<int>(0, 99)(rng);
        const Entity e = pick();
        if (op < 88) {
            if (Transform* t = world.try_get<Transform>(e)) *t = random_transform(rng);
        } else if (op < 92) {
            if (Transform* t = world.try_get<Transform>(e)) t->matrix = eclat::local_matrix(random_transform(rng));
        } else if (op < 95) {
            const Entity parent = op < 94 ? pick() : Entity::null();
            try {
                eclat::set_parent(world, e, parent);
            } catch (const eclat::Error&) {  // a cycle: refused, nothing changed
            }
        } else if (op < 96) {
            const Entity fresh = world.create();
            world.emplace<Transform>(fresh, random_transform(rng));
            eclat::set_parent(world, fresh, pick());
            all.push_back(fresh);
        } else if (op < 97) {
            if (all.size() > 8) {
                world.destroy(e);  // orphans its children
                all.erase(std::find(all.begin(), all.end(), e));
            }
        } else {
            if (!world.remove<Transform>(e)) world.emplace<Transform>(e, random_transform(rng));
        }
        if (step % 4 == 0) {
            recomputed += eclat::update_world_transforms(world);
            ++updates;
            ASSERT_TRUE(matches_full_propagation(world, all)) << "step " << step;
        }
    }
    // The incremental path was taken: far fewer recomputations than a full pass at every update.
    EXPECT_LT(recomputed, updates * all.size() / 2);
}
