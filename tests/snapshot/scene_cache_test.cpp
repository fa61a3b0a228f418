// The snapshot worker's scene cache (apps/eclat/snapshot/scene_cache): hits, the memory bound,
// and release(), which drops a file's scenes once no case left draws it (issue 16: without it a
// run over distinct files kept every scene up to --cache-mib, +80 % peak RSS over 100 cases).
#include "snapshot/scene_cache.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using eclat::cli::SceneCache;

namespace {

// A project (its own .git, so path confinement roots here) with two scene files, each one
// procedural sphere: no texture, so each scene's bytes are its mesh arrays.
struct Project {
    fs::path dir;
    fs::path a, b;
    Project() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = fs::path(::testing::TempDir()) / (std::string("eclat_scene_cache_") + info->name());
        fs::remove_all(dir);
        fs::create_directories(dir / ".git");
        a = dir / "a.json";
        b = dir / "b.json";
        for (const fs::path& p : {a, b})
            std::ofstream(p) << R"({"entities": [{"name": "s", "mesh": {"shape": "uvsphere", "segments": 16, "rings": 8}}]})";
    }
};

void nothing(eclat::Scene&) {}

}  // namespace

TEST(SceneCache, SecondGetOfAFileIsAHitWithTheSameScene) {
    Project p;
    SceneCache cache(std::size_t{1} << 30);
    const auto first = cache.get(p.a, "", nothing).scene;
    const auto second = cache.get(p.a, "", nothing).scene;
    EXPECT_EQ(first, second);
    EXPECT_EQ(cache.hits(), 1u);
    EXPECT_EQ(cache.misses(), 1u);
    EXPECT_GT(cache.bytes(), 0u);
}

TEST(SceneCache, ReleaseDropsEveryVariantOfThatFileOnly) {
    Project p;
    SceneCache cache(std::size_t{1} << 30);
    cache.get(p.a, "one", nothing);
    cache.get(p.a, "two", nothing);
    const std::size_t a_bytes = cache.bytes();
    cache.get(p.b, "", nothing);
    const std::size_t b_bytes = cache.bytes() - a_bytes;
    ASSERT_EQ(cache.entries(), 3u);

    // A relative spelling of the same file matches the absolute key.
    const fs::path before = fs::current_path();
    fs::current_path(p.dir);
    cache.release("./a.json");
    fs::current_path(before);

    EXPECT_EQ(cache.entries(), 1u);
    EXPECT_EQ(cache.bytes(), b_bytes);
    cache.get(p.b, "", nothing);
    EXPECT_EQ(cache.hits(), 1u) << "b stays cached";
    cache.get(p.a, "one", nothing);
    EXPECT_EQ(cache.misses(), 4u) << "a is loaded again after its release";
}

TEST(SceneCache, ReleaseOfAFileNeverCachedChangesNothing) {
    Project p;
    SceneCache cache(std::size_t{1} << 30);
    cache.get(p.a, "", nothing);
    const std::size_t bytes = cache.bytes();
    cache.release(p.b);
    EXPECT_EQ(cache.entries(), 1u);
    EXPECT_EQ(cache.bytes(), bytes);
}

TEST(SceneCache, BoundEvictsTheLeastRecentlyUsed) {
    Project p;
    SceneCache probe(std::size_t{1} << 30);
    const std::size_t one = probe.get(p.a, "", nothing).bytes;
    SceneCache cache(one + one / 2);  // room for one scene, not two
    cache.get(p.a, "", nothing);
    cache.get(p.b, "", nothing);
    EXPECT_EQ(cache.entries(), 1u);
    EXPECT_EQ(cache.bytes(), one);
    cache.get(p.b, "", nothing);
    EXPECT_EQ(cache.hits(), 1u);
}

// contains() answers what get() would do, without loading or counting: the worker asks it to
// decide whether a subject's last case may draw a scene of its own and free its CPU copies.
TEST(SceneCache, ContainsMatchesWhatGetWouldHitAndCountsNothing) {
    Project p;
    SceneCache cache(std::size_t{1} << 30);
    EXPECT_FALSE(cache.contains(p.a, ""));
    cache.get(p.a, "", nothing);
    EXPECT_TRUE(cache.contains(p.a, ""));
    EXPECT_FALSE(cache.contains(p.a, "other variant"));
    EXPECT_FALSE(cache.contains(p.b, ""));
    EXPECT_EQ(cache.hits(), 0u);
    EXPECT_EQ(cache.misses(), 1u);
    // An edited file is another key: contains() and get() both miss it.
    std::ofstream(p.a, std::ios::app) << " ";
    EXPECT_FALSE(cache.contains(p.a, ""));
    cache.release(p.a);
    EXPECT_FALSE(cache.contains(p.a, ""));
}
