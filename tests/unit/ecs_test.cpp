#include "core/ecs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <unordered_set>

using eclat::Entity;
using eclat::World;

namespace {

struct Position {
    float x = 0, y = 0;
};
struct Velocity {
    float dx = 0, dy = 0;
};
struct Tag {};
struct Owned {
    std::unique_ptr<int> value;  // move-only on purpose
};

// Runs f and returns the eclat::Error message it throws (fails the test if it doesn't).
template <class F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const eclat::Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected eclat::Error";
    return {};
}

template <class View>
std::multiset<std::uint32_t> visited_bits(const View& view) {
    std::multiset<std::uint32_t> out;
    for (Entity e : view) out.insert(e.bits());
    return out;
}

}  // namespace

TEST(EcsEntity, PacksIndexAndGeneration) {
    const Entity e = Entity::from_parts(12345, 678);
    EXPECT_EQ(e.index(), 12345u);
    EXPECT_EQ(e.generation(), 678u);
    EXPECT_EQ(Entity::from_bits(e.bits()), e);
    EXPECT_NE(Entity::from_parts(12345, 679), e);
    const Entity top = Entity::from_parts(Entity::max_index, Entity::generation_mask);
    EXPECT_EQ(top.index(), Entity::max_index);
    EXPECT_EQ(top.generation(), Entity::generation_mask);
    EXPECT_TRUE(top);
}

TEST(EcsEntity, NullIsFalseAndDefault) {
    EXPECT_FALSE(Entity::null());
    EXPECT_FALSE(Entity{});
    EXPECT_EQ(Entity{}, Entity::null());
    EXPECT_TRUE(Entity::from_parts(0, 0));
    EXPECT_EQ(eclat::to_string(Entity::null()), "null entity");
    EXPECT_EQ(eclat::to_string(Entity::from_parts(5, 2)), "entity 5v2");
}

TEST(EcsEntity, IsHashable) {
    std::unordered_set<Entity> set{Entity::from_parts(1, 0), Entity::from_parts(1, 1)};
    set.insert(Entity::from_parts(1, 0));
    EXPECT_EQ(set.size(), 2u);
    EXPECT_TRUE(set.contains(Entity::from_parts(1, 1)));
}

TEST(EcsWorld, CreateGivesDistinctValidEntities) {
    World world;
    std::unordered_set<Entity> seen;
    for (int i = 0; i < 100; ++i) {
        const Entity e = world.create();
        EXPECT_TRUE(world.valid(e));
        EXPECT_TRUE(seen.insert(e).second);
    }
    EXPECT_EQ(world.alive(), 100u);
    EXPECT_FALSE(world.valid(Entity::null()));
}

TEST(EcsWorld, DestroyRecyclesIndexWithBumpedGeneration) {
    World world;
    const Entity a = world.create();
    const Entity b = world.create();
    world.destroy(a);
    EXPECT_FALSE(world.valid(a));
    EXPECT_TRUE(world.valid(b));
    EXPECT_EQ(world.alive(), 1u);

    const Entity c = world.create();
    EXPECT_EQ(c.index(), a.index());
    EXPECT_EQ(c.generation(), a.generation() + 1);
    EXPECT_NE(c, a);
    EXPECT_TRUE(world.valid(c));
    EXPECT_FALSE(world.valid(a));
    EXPECT_EQ(world.alive(), 2u);
}

TEST(EcsWorld, DestroyRemovesAllComponents) {
    World world;
    const Entity a = world.create();
    const Entity keep = world.create();
    world.emplace<Position>(a, 1.0f, 2.0f);
    world.emplace<Velocity>(a);
    world.emplace<Position>(keep, 7.0f, 8.0f);
    world.destroy(a);
    EXPECT_EQ(world.size<Position>(), 1u);
    EXPECT_EQ(world.size<Velocity>(), 0u);
    EXPECT_EQ(world.get<Position>(keep).x, 7.0f);

    const Entity recycled = world.create();  // same slot: must start empty
    ASSERT_EQ(recycled.index(), a.index());
    EXPECT_FALSE(world.has<Position>(recycled));
    EXPECT_FALSE(world.has<Velocity>(recycled));
}

TEST(EcsWorld, SlotIsRetiredWhenGenerationWouldWrap) {
    World world;
    Entity e = world.create();
    const auto index = e.index();
    for (std::uint32_t g = 0; g < Entity::generation_mask; ++g) {
        ASSERT_EQ(e.index(), index);
        ASSERT_EQ(e.generation(), g);
        world.destroy(e);
        e = world.create();
    }
    EXPECT_EQ(e.generation(), Entity::generation_mask);
    world.destroy(e);
    const Entity fresh = world.create();
    EXPECT_NE(fresh.index(), index);  // recycling would have wrapped to generation 0
    EXPECT_FALSE(world.valid(Entity::from_parts(index, 0)));
}

TEST(EcsStale, EveryApiDetectsStaleHandle) {
    World world;
    const Entity old = world.create();
    world.emplace<Position>(old, 1.0f, 1.0f);
    world.destroy(old);
    const Entity now = world.create();  // recycles old's slot
    ASSERT_EQ(now.index(), old.index());
    world.emplace<Position>(now, 2.0f, 2.0f);
    const World& cworld = world;

    EXPECT_FALSE(world.valid(old));
    EXPECT_NE(error_of([&] { world.get<Position>(old); }).find("stale"), std::string::npos);
    EXPECT_NE(error_of([&] { cworld.get<Position>(old); }).find("Position"), std::string::npos);
    EXPECT_EQ(world.try_get<Position>(old), nullptr);
    EXPECT_EQ(cworld.try_get<Position>(old), nullptr);
    EXPECT_FALSE(world.has<Position>(old));
    EXPECT_FALSE(world.remove<Position>(old));
    EXPECT_THROW(world.emplace<Velocity>(old), eclat::Error);
    EXPECT_THROW(world.emplace_or_replace<Position>(old, 3.0f, 3.0f), eclat::Error);
    EXPECT_THROW(world.destroy(old), eclat::Error);
    EXPECT_FALSE(world.view<Position>().contains(old));
    EXPECT_EQ(visited_bits(world.view<Position>()), std::multiset<std::uint32_t>{now.bits()});

    // None of that touched the live entity on the same slot.
    EXPECT_TRUE(world.valid(now));
    EXPECT_EQ(world.get<Position>(now).x, 2.0f);
    EXPECT_FALSE(world.has<Velocity>(now));
    EXPECT_EQ(world.alive(), 1u);
}

TEST(EcsStale, NullAndForgedHandlesAreRejected) {
    World world;
    const Entity e = world.create();
    world.emplace<Tag>(e);
    const Entity forged = Entity::from_parts(e.index(), e.generation() + 1);  // a future one
    for (Entity bad : {Entity::null(), forged, Entity::from_parts(999, 0)}) {
        EXPECT_FALSE(world.valid(bad));
        EXPECT_FALSE(world.has<Tag>(bad));
        EXPECT_EQ(world.try_get<Tag>(bad), nullptr);
        EXPECT_THROW(world.get<Tag>(bad), eclat::Error);
        EXPECT_THROW(world.emplace<Tag>(bad), eclat::Error);
        EXPECT_THROW(world.destroy(bad), eclat::Error);
    }
    EXPECT_TRUE(world.valid(e));
}

TEST(EcsComponents, EmplaceGetTryGetHasRemove) {
    World world;
    const Entity e = world.create();
    Position& p = world.emplace<Position>(e, 3.0f, 4.0f);
    EXPECT_EQ(p.y, 4.0f);
    EXPECT_TRUE(world.has<Position>(e));
    EXPECT_FALSE(world.has<Velocity>(e));
    world.get<Position>(e).x = 9.0f;
    EXPECT_EQ(world.try_get<Position>(e)->x, 9.0f);
    EXPECT_EQ(world.try_get<Velocity>(e), nullptr);
    EXPECT_TRUE(world.remove<Position>(e));
    EXPECT_FALSE(world.remove<Position>(e));
    EXPECT_FALSE(world.has<Position>(e));
    EXPECT_TRUE(world.valid(e));  // removing components never destroys the entity
}

TEST(EcsComponents, EmplaceTwiceThrowsAndKeepsValue) {
    World world;
    const Entity e = world.create();
    world.emplace<Position>(e, 1.0f, 1.0f);
    const auto message = error_of([&] { world.emplace<Position>(e, 2.0f, 2.0f); });
    EXPECT_NE(message.find("Position"), std::string::npos) << message;
    EXPECT_EQ(world.get<Position>(e).x, 1.0f);
    EXPECT_EQ(world.size<Position>(), 1u);
}

TEST(EcsComponents, EmplaceOrReplace) {
    World world;
    const Entity e = world.create();
    world.emplace_or_replace<Position>(e, 1.0f, 1.0f);
    world.emplace_or_replace<Position>(e, 5.0f, 6.0f);
    EXPECT_EQ(world.get<Position>(e).x, 5.0f);
    EXPECT_EQ(world.size<Position>(), 1u);
}

TEST(EcsComponents, GetMissingNamesTypeAndEntity) {
    World world;
    const Entity e = world.create();
    world.emplace<Position>(e);  // the pool exists, e just lacks Velocity
    const auto message = error_of([&] { world.get<Velocity>(e); });
    EXPECT_NE(message.find("Velocity"), std::string::npos) << message;
    EXPECT_NE(message.find(eclat::to_string(e)), std::string::npos) << message;
    EXPECT_THROW(world.get<Tag>(e), eclat::Error);  // no pool at all
}

TEST(EcsComponents, MoveOnlyComponentsSurviveSwapRemoval) {
    World world;
    const Entity a = world.create();
    const Entity b = world.create();
    world.emplace<Owned>(a, std::make_unique<int>(1));
    world.emplace<Owned>(b, std::make_unique<int>(2));
    world.remove<Owned>(a);  // b's component moves into a's old place
    ASSERT_NE(world.get<Owned>(b).value, nullptr);
    EXPECT_EQ(*world.get<Owned>(b).value, 2);
}

// Random add/remove/destroy against a std::map model; checks every entity after every step.
TEST(EcsSparseSet, RandomOperationsMatchMapModel) {
    World world;
    std::map<std::uint32_t, float> model_pos, model_vel;  // by entity bits
    std::vector<Entity> live, dead;
    std::mt19937 rng(1234);
    auto pick = [&](const std::vector<Entity>& v) { return v[std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng)]; };
    for (int i = 0; i < 32; ++i) live.push_back(world.create());

    for (int step = 0; step < 5000; ++step) {
        const int op = std::uniform_int_distribution<int>(0, 9)(rng);
        const float value = static_cast<float>(step);
        if (op == 9 || live.empty()) {
            live.push_back(world.create());
        } else if (op == 8) {
            const Entity e = pick(live);
            world.destroy(e);
            model_pos.erase(e.bits());
            model_vel.erase(e.bits());
            live.erase(std::find(live.begin(), live.end(), e));
            dead.push_back(e);
        } else {
            const Entity e = pick(live);
            auto& model = op % 2 ? model_pos : model_vel;
            if (op < 4) {  // emplace_or_replace
                if (op % 2) world.emplace_or_replace<Position>(e, value, 0.0f);
                else world.emplace_or_replace<Velocity>(e, value, 0.0f);
                model[e.bits()] = value;
            } else {  // remove
                const bool removed = op % 2 ? world.remove<Position>(e) : world.remove<Velocity>(e);
                ASSERT_EQ(removed, model.erase(e.bits()) == 1) << "step " << step;
            }
        }

        ASSERT_EQ(world.alive(), live.size());
        ASSERT_EQ(world.size<Position>(), model_pos.size()) << "step " << step;
        ASSERT_EQ(world.size<Velocity>(), model_vel.size()) << "step " << step;
        for (Entity e : live) {
            const auto p = model_pos.find(e.bits());
            const auto* got = world.try_get<Position>(e);
            ASSERT_EQ(got != nullptr, p != model_pos.end()) << "step " << step;
            if (got) {
                ASSERT_EQ(got->x, p->second) << "step " << step;
            }
            const auto v = model_vel.find(e.bits());
            ASSERT_EQ(world.has<Velocity>(e), v != model_vel.end()) << "step " << step;
            if (v != model_vel.end()) {
                ASSERT_EQ(world.get<Velocity>(e).dx, v->second);
            }
        }
        for (Entity e : dead) ASSERT_FALSE(world.has<Position>(e) || world.has<Velocity>(e));
    }

    std::multiset<std::uint32_t> both;
    for (const auto& [bits, x] : model_pos)
        if (model_vel.contains(bits)) both.insert(bits);
    EXPECT_EQ(visited_bits(world.view<Position, Velocity>()), both);
}

TEST(EcsView, VisitsExactlyEntitiesWithAllComponents) {
    World world;
    std::multiset<std::uint32_t> expected;
    for (int i = 0; i < 30; ++i) {
        const Entity e = world.create();
        if (i % 2) world.emplace<Position>(e);
        if (i % 3) world.emplace<Velocity>(e);
        if (i % 2 && i % 3) expected.insert(e.bits());
    }
    EXPECT_EQ(visited_bits(world.view<Position, Velocity>()), expected);
    EXPECT_EQ(visited_bits(world.view<Velocity, Position>()), expected);
    EXPECT_EQ(world.view<Position>().size_hint(), 15u);
}

TEST(EcsView, DrivenBySmallestSet) {
    World world;
    for (int i = 0; i < 10; ++i) {
        const Entity e = world.create();
        world.emplace<Position>(e);
        if (i < 3) world.emplace<Velocity>(e);
    }
    EXPECT_EQ((world.view<Position, Velocity>().size_hint()), 3u);
    EXPECT_EQ((world.view<Velocity, Position>().size_hint()), 3u);
    EXPECT_EQ((world.view<Position, Velocity, Tag>().size_hint()), 0u);
}

TEST(EcsView, EachGivesMutableReferences) {
    World world;
    for (int i = 0; i < 5; ++i) {
        const Entity e = world.create();
        world.emplace<Position>(e, static_cast<float>(i), 0.0f);
        world.emplace<Velocity>(e, 1.0f, 2.0f);
    }
    world.view<Position, Velocity>().each([](Entity, Position& p, const Velocity& v) {
        p.x += v.dx;
        p.y += v.dy;
    });
    world.view<Position>().each([](Position& p) { p.y *= 10.0f; });  // entity-less form
    float sum_x = 0;
    for (auto [e, p, v] : world.view<Position, Velocity>().each()) {
        EXPECT_EQ(&p, &world.get<Position>(e));  // references, not copies
        EXPECT_EQ(p.y, 20.0f);
        sum_x += p.x;
        v.dx = 0;
    }
    EXPECT_EQ(sum_x, 0 + 1 + 2 + 3 + 4 + 5.0f);
    for (Entity e : world.view<Velocity>()) EXPECT_EQ(world.get<Velocity>(e).dx, 0.0f);
}

TEST(EcsView, WorksOnConstWorld) {
    World world;
    const Entity e = world.create();
    world.emplace<Position>(e, 4.0f, 0.0f);
    const World& cworld = world;
    auto view = cworld.view<Position>();
    float seen = 0;
    view.each([&](Entity, const Position& p) { seen += p.x; });
    EXPECT_EQ(seen, 4.0f);
    EXPECT_EQ(view.get<const Position>(e).x, 4.0f);
    EXPECT_EQ(visited_bits(cworld.view<Position, Tag>()).size(), 0u);  // Tag never stored
}

TEST(EcsView, GetOutsideViewThrows) {
    World world;
    const Entity e = world.create();
    world.emplace<Position>(e);
    EXPECT_THROW((world.view<Position, Velocity>().get<Position>(e)), eclat::Error);
}

// Rule: dense arrays are walked back to front.
TEST(EcsIteration, WalksDriverBackToFront) {
    World world;
    std::vector<Entity> made;
    for (int i = 0; i < 5; ++i) {
        made.push_back(world.create());
        world.emplace<Position>(made.back());
    }
    std::vector<Entity> order(world.view<Position>().begin(), world.view<Position>().end());
    std::reverse(order.begin(), order.end());
    EXPECT_EQ(order, made);
}

namespace {
// 40 entities with Position and Velocity; returns them in creation order.
std::vector<Entity> populate(World& world) {
    std::vector<Entity> made;
    for (int i = 0; i < 40; ++i) {
        made.push_back(world.create());
        world.emplace<Position>(made.back(), static_cast<float>(i), 0.0f);
        world.emplace<Velocity>(made.back());
    }
    return made;
}
std::multiset<std::uint32_t> bits_of(const std::vector<Entity>& v) {
    std::multiset<std::uint32_t> out;
    for (Entity e : v) out.insert(e.bits());
    return out;
}
}  // namespace

TEST(EcsIteration, RemovingCurrentComponentSkipsNothing) {
    for (int which = 0; which < 2; ++which) {  // remove from the driver, then from the other set
        World world;
        const auto made = populate(world);
        std::multiset<std::uint32_t> visited;
        int n = 0;
        for (Entity e : world.view<Position, Velocity>()) {
            visited.insert(e.bits());
            if (n++ % 2 == 0) which ? world.remove<Velocity>(e) : world.remove<Position>(e);
        }
        EXPECT_EQ(visited, bits_of(made)) << "which " << which;
        EXPECT_EQ(visited_bits(world.view<Position, Velocity>()).size(), 20u);
    }
}

TEST(EcsIteration, DestroyingCurrentEntitySkipsNothing) {
    World world;
    const auto made = populate(world);
    std::multiset<std::uint32_t> visited;
    world.view<Position, Velocity>().each([&](Entity e, Position& p, Velocity&) {
        visited.insert(e.bits());
        if (static_cast<int>(p.x) % 3 != 0) world.destroy(e);
    });
    EXPECT_EQ(visited, bits_of(made));
    EXPECT_EQ(world.alive(), 14u);  // 0, 3, ..., 39
    for (Entity e : world.view<Position>()) EXPECT_EQ(static_cast<int>(world.get<Position>(e).x) % 3, 0);
}

TEST(EcsIteration, EntitiesAddedDuringIterationAreNotVisited) {
    World world;
    const auto made = populate(world);
    std::multiset<std::uint32_t> visited;
    for (Entity e : world.view<Position, Velocity>()) {
        visited.insert(e.bits());
        const Entity spawn = world.create();  // appended behind the cursor
        world.emplace<Position>(spawn);
        world.emplace<Velocity>(spawn);
    }
    EXPECT_EQ(visited, bits_of(made));
    EXPECT_EQ(visited_bits(world.view<Position, Velocity>()).size(), 80u);
}

// Rule: the other sets are checked when the cursor reaches an entity, not when iteration starts.
TEST(EcsIteration, ChangesAheadOfTheCursorAreSeen) {
    World world;
    const Entity a = world.create();
    const Entity b = world.create();
    const Entity c = world.create();
    const Entity d = world.create();
    world.emplace<Position>(a);
    world.emplace<Position>(b);  // Position = [a, b]: the smallest set, walked b then a
    for (Entity e : {b, c, d}) world.emplace<Velocity>(e);
    auto view = world.view<Position, Velocity>();
    ASSERT_EQ(view.size_hint(), 2u);

    std::vector<Entity> visited;
    for (Entity e : view) {
        visited.push_back(e);
        if (e == b) world.emplace<Velocity>(a);  // a gains the missing component before its turn
    }
    EXPECT_EQ(visited, (std::vector<Entity>{b, a}));

    visited.clear();
    for (Entity e : view) {
        visited.push_back(e);
        if (e == b) world.remove<Velocity>(a);  // a loses it before its turn
    }
    EXPECT_EQ(visited, (std::vector<Entity>{b}));
}
