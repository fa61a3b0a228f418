// FileWatcher against real files in a temporary directory: the save styles editors use, bursts,
// and files that are not watched.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "platform/file_watcher.hpp"

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using eclat::FileWatcher;

namespace {
class FileWatcherTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() / ("eclat-watch-" + std::to_string(::getpid()) + "-" +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir / "sub");
        write(dir / "scene.json", "{}");
        write(dir / "sub" / "tex.png", "png");
        write(dir / "other.txt", "x");
    }
    void TearDown() override { fs::remove_all(dir); }
    static void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }
    fs::path dir;
};
}  // namespace

TEST_F(FileWatcherTest, ReportsAnInPlaceWriteOnce) {
    FileWatcher w(20ms);
    w.watch({dir / "scene.json", dir / "sub" / "tex.png"});
    EXPECT_TRUE(w.poll().empty());
    write(dir / "scene.json", "{\"a\": 1}");
    std::vector<fs::path> changed = w.wait(2000ms);
    ASSERT_EQ(changed.size(), 1u);
    EXPECT_EQ(changed[0], (dir / "scene.json").lexically_normal());
    EXPECT_TRUE(w.wait(100ms).empty()) << "one save is reported once";
}

TEST_F(FileWatcherTest, ReportsASaveByRenameAndKeepsWatchingAfterIt) {
    FileWatcher w(20ms);
    w.watch({dir / "scene.json"});
    for (int i = 0; i < 3; ++i) {  // a watch on the file itself would go quiet after the first
        write(dir / "scene.json.swp", "{\"v\": " + std::to_string(i) + "}");
        fs::rename(dir / "scene.json.swp", dir / "scene.json");
        std::vector<fs::path> changed = w.wait(2000ms);
        ASSERT_EQ(changed.size(), 1u) << "save " << i;
        EXPECT_EQ(changed[0].filename(), "scene.json");
    }
}

TEST_F(FileWatcherTest, IgnoresOtherFilesInTheSameDirectory) {
    FileWatcher w(20ms);
    w.watch({dir / "scene.json"});
    write(dir / "other.txt", "changed");
    write(dir / "scene.json.swp", "temporary");
    EXPECT_TRUE(w.wait(150ms).empty());
}

TEST_F(FileWatcherTest, CoalescesABurstIntoOneReport) {
    FileWatcher w(60ms);
    w.watch({dir / "scene.json", dir / "sub" / "tex.png"});
    for (int i = 0; i < 5; ++i) write(dir / "scene.json", std::string(static_cast<std::size_t>(i) + 1, ' ') + "{}");
    write(dir / "sub" / "tex.png", "new png");
    std::vector<fs::path> changed = w.wait(2000ms);
    ASSERT_EQ(changed.size(), 2u) << "six writes in two files: one report naming both";
    EXPECT_EQ(changed[0].filename(), "scene.json");
    EXPECT_EQ(changed[1].filename(), "tex.png");
}

TEST_F(FileWatcherTest, WaitsForTheBurstToGoQuiet) {
    FileWatcher w(80ms);
    w.watch({dir / "scene.json"});
    write(dir / "scene.json", "1");
    // Inside the debounce interval nothing is reported yet.
    EXPECT_TRUE(w.wait(10ms).empty());
    EXPECT_EQ(w.wait(2000ms).size(), 1u);
}

TEST_F(FileWatcherTest, ReportsDeletionAndCreationOfAWatchedFile) {
    FileWatcher w(20ms);
    w.watch({dir / "scene.json", dir / "later.json"});
    fs::remove(dir / "scene.json");
    ASSERT_EQ(w.wait(2000ms).size(), 1u);
    write(dir / "later.json", "{}");
    std::vector<fs::path> changed = w.wait(2000ms);
    ASSERT_EQ(changed.size(), 1u);
    EXPECT_EQ(changed[0].filename(), "later.json");
}

TEST_F(FileWatcherTest, AWatchedSetReplacedStopsReportingTheOldFiles) {
    FileWatcher w(20ms);
    w.watch({dir / "sub" / "tex.png"});
    w.watch({dir / "scene.json"});
    write(dir / "sub" / "tex.png", "changed");
    EXPECT_TRUE(w.wait(150ms).empty());
    write(dir / "scene.json", "changed");
    EXPECT_EQ(w.wait(2000ms).size(), 1u);
}

TEST_F(FileWatcherTest, RelativeAndUnnormalPathsMatch) {
    FileWatcher w(20ms);
    fs::path cwd = fs::current_path();
    fs::current_path(dir);
    w.watch({"sub/../scene.json"});
    fs::current_path(cwd);
    write(dir / "scene.json", "changed");
    std::vector<fs::path> changed = w.wait(2000ms);
    ASSERT_EQ(changed.size(), 1u);
    EXPECT_EQ(changed[0], (dir / "scene.json").lexically_normal());
}

TEST_F(FileWatcherTest, AMissingDirectoryIsListedAsUnwatched) {
    FileWatcher w(20ms);
    w.watch({dir / "scene.json", dir / "nowhere" / "x.json"});
    ASSERT_EQ(w.unwatched().size(), 1u);
    EXPECT_EQ(w.unwatched()[0].filename(), "x.json");
}
