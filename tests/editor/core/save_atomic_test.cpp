// Saves are atomic and notice other writers: a save killed (SIGKILL) between writing the
// temporary file and renaming it leaves the old file byte for byte, and the next save clears its
// temporary; a file changed on disk since it was read is not overwritten unless asked.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include <csignal>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/file_io.hpp"
#include "editor/core/scene_document.hpp"
#include "test_support.hpp"

namespace eclat::editor {
namespace {

using test::fresh_dir;
using test::read_file;
using test::write_file;
namespace fs = std::filesystem;

const char* const kScene = "{\n  \"ambient\": {\"intensity\": 1.0},\n  \"entities\": []\n}\n";
const DocJson kEdit = DocJson::parse(R"([{"op": "replace", "path": "/ambient/intensity", "value": 0.5}])");

std::vector<std::string> temporaries_in(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.path().filename().string().find(".tmp") != std::string::npos) names.push_back(entry.path().filename().string());
    return names;
}

TEST(EditorSaveAtomic, SigkillBetweenWriteAndRenameLeavesTheOldFile) {
    const fs::path dir = fresh_dir();
    const fs::path file = dir / "scene.json", marker = dir / "held";
    write_file(file, kScene);
    SceneDocument doc = SceneDocument::load(file);
    doc.apply(kEdit);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        ::setenv("ECLAT_EDITOR_SAVE_HOLD", marker.c_str(), 1);
        try {
            doc.save();  // holds after the temporary is written and synced, until killed
        } catch (...) {}
        ::_exit(3);
    }
    bool held = false;
    for (int i = 0; i < 1000 && !held; ++i) {
        held = fs::exists(marker);
        if (!held) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(held) << "the save never reached the hold";
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    // The old file is intact; the killed save's complete temporary is what it left.
    EXPECT_EQ(read_file(file), kScene);
    std::string tmp = read_file(marker);
    tmp.pop_back();  // newline
    ASSERT_TRUE(fs::exists(tmp));
    EXPECT_EQ(read_file(tmp), doc.text());
    fs::remove(marker);
    // The next save replaces the file and clears the dead save's temporary.
    doc.save();
    EXPECT_EQ(read_file(file), doc.text());
    EXPECT_TRUE(temporaries_in(dir).empty());
    EXPECT_FALSE(doc.changed_on_disk());
}

TEST(EditorSaveAtomic, StaleTemporariesOfLiveProcessesAreKept) {
    const fs::path dir = fresh_dir();
    const fs::path file = dir / "scene.json";
    write_file(file, kScene);
    // One of a process that is running (this one's parent), one of a pid that is not.
    const std::string live = ".scene.tmp" + std::to_string(::getppid()) + "-0.json";
    write_file(dir / live, "partial");
    pid_t dead = ::fork();
    if (dead == 0) ::_exit(0);
    ::waitpid(dead, nullptr, 0);
    write_file(dir / (".scene.tmp" + std::to_string(dead) + "-3.json"), "partial");
    write_file(dir / ".other.tmp1-0.json", "not ours");
    EXPECT_EQ(remove_stale_temporaries(file), 1u);
    EXPECT_TRUE(fs::exists(dir / live));
    EXPECT_TRUE(fs::exists(dir / ".other.tmp1-0.json"));
}

TEST(EditorSaveAtomic, AnExternalChangeIsDetectedAndOnlyOverwrittenWhenAsked) {
    const fs::path dir = fresh_dir();
    const fs::path file = dir / "scene.json";
    write_file(file, kScene);
    SceneDocument doc = SceneDocument::load(file);
    doc.apply(kEdit);
    EXPECT_FALSE(doc.changed_on_disk());
    const std::string theirs = "{\n  \"ambient\": {\"intensity\": 2.0},\n  \"entities\": []\n}\n";
    write_file(file, theirs);
    EXPECT_TRUE(doc.changed_on_disk());
    try {
        doc.save();
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), file.string() + ": changed on disk (" + std::to_string(theirs.size()) + " bytes now, " +
                                             std::to_string(std::string(kScene).size()) +
                                             " when loaded or last saved) since the editor read it; reload it, or save again "
                                             "choosing to keep this version");
    }
    EXPECT_EQ(read_file(file), theirs);
    doc.save({}, /*overwrite_external=*/true);
    EXPECT_EQ(read_file(file), doc.text());
    EXPECT_FALSE(doc.changed_on_disk());
    // Rewriting the same bytes is no change.
    write_file(file, doc.text());
    EXPECT_FALSE(doc.changed_on_disk());
}

TEST(EditorSaveAtomic, ReloadTakesTheDiskVersion) {
    const fs::path dir = fresh_dir();
    const fs::path file = dir / "scene.json";
    write_file(file, kScene);
    SceneDocument doc = SceneDocument::load(file);
    doc.apply(kEdit);
    write_file(file, "{\"entities\": [{\"name\": \"new\"}]}\n");
    doc.reload_from_disk();
    EXPECT_EQ(doc.text(), "{\"entities\": [{\"name\": \"new\"}]}\n");
    EXPECT_EQ(doc.value()["entities"][0]["name"], "new");
    EXPECT_FALSE(doc.changed_on_disk());
}

TEST(EditorSaveAtomic, ADeletedFileIsAChangeToo) {
    const fs::path dir = fresh_dir();
    const fs::path file = dir / "scene.json";
    write_file(file, kScene);
    SceneDocument doc = SceneDocument::load(file);
    fs::remove(file);
    EXPECT_TRUE(doc.changed_on_disk());
    EXPECT_THROW(doc.save(), Error);
    doc.save({}, true);
    EXPECT_EQ(read_file(file), kScene);
}

TEST(EditorSaveAtomic, KeepsPermissionsAndSymbolicLinks) {
    const fs::path dir = fresh_dir();
    const fs::path real = dir / "real.json", link = dir / "link.json";
    write_file(real, kScene);
    ::chmod(real.c_str(), 0640);
    fs::create_symlink("real.json", link);
    SceneDocument doc = SceneDocument::load(link);
    doc.apply(kEdit);
    doc.save();
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_EQ(read_file(real), doc.text());
    struct stat st {};
    ::stat(real.c_str(), &st);
    EXPECT_EQ(st.st_mode & 0777, 0640u);
}

TEST(EditorSaveAtomic, ACopyElsewhereLeavesTheSceneFileAlone) {
    const fs::path dir = fresh_dir();
    const fs::path file = dir / "scene.json";
    write_file(file, kScene);
    SceneDocument doc = SceneDocument::load(file);
    doc.apply(kEdit);
    write_file(file, "{}\n");  // changed by someone else: a copy elsewhere is still fine
    doc.save(dir / "copy.json");
    EXPECT_EQ(read_file(dir / "copy.json"), doc.text());
    EXPECT_EQ(read_file(file), "{}\n");
    EXPECT_TRUE(doc.changed_on_disk());
}

TEST(EditorSaveAtomic, LoadErrorsNameTheFileAndPlace) {
    const fs::path dir = fresh_dir();
    write_file(dir / "bad.json", "{\n  \"a\": [1, 2,]\n}\n");
    try {
        SceneDocument::load(dir / "bad.json");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.where().file, (dir / "bad.json").string());
        EXPECT_EQ(e.where().line, 2);
        EXPECT_EQ(e.where().column, 14);
    }
    write_file(dir / "deep.json", std::string(300, '[') + std::string(300, ']'));
    EXPECT_THROW(SceneDocument::load(dir / "deep.json"), Error);
}

}  // namespace
}  // namespace eclat::editor
