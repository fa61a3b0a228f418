// read_text_file and write_atomically: errors name the file; a save either replaces the target
// completely or leaves it as it was, and never leaves a temporary file behind.
#include "core/file_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/error.hpp"

namespace fs = std::filesystem;

namespace {

// An empty directory of this test's own under the gtest temp dir.
fs::path fresh_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    fs::path dir = fs::path(::testing::TempDir()) / (std::string("eclat_") + info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::vector<std::string> names_in(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

void write_plain(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

TEST(FileIoRead, ReturnsTheExactBytes) {
    fs::path file = fresh_dir() / "a.txt";
    const char raw[] = "line 1\r\nline 2\n\0binary\xff";
    const std::string text(raw, sizeof raw - 1);
    write_plain(file, text);
    EXPECT_EQ(eclat::read_text_file(file), text);
}

TEST(FileIoRead, MissingFileErrorNamesTheFile) {
    fs::path file = fresh_dir() / "missing.json";
    try {
        eclat::read_text_file(file);
        FAIL() << "no error";
    } catch (const eclat::Error& e) {
        EXPECT_EQ(e.where().file, file.string());
        EXPECT_EQ(std::string(e.what()), file.string() + ": file not found");
    }
}

TEST(FileIoRead, DirectoryIsRefusedByName) {
    fs::path dir = fresh_dir();
    try {
        eclat::read_text_file(dir);
        FAIL() << "no error";
    } catch (const eclat::Error& e) {
        EXPECT_EQ(e.where().file, dir.string());
        EXPECT_NE(std::string(e.what()).find("directory"), std::string::npos) << e.what();
    }
}

TEST(FileIoTemporarySibling, IsHiddenInTheSameDirectoryAndKeepsTheExtension) {
    fs::path target = fs::path("/some/dir") / "frame.png";
    fs::path a = eclat::temporary_sibling(target);
    fs::path b = eclat::temporary_sibling(target);
    EXPECT_EQ(a.parent_path(), target.parent_path());
    EXPECT_EQ(a.extension(), ".png");
    EXPECT_EQ(a.filename().string().front(), '.');
    EXPECT_NE(a, target);
    EXPECT_NE(a, b);  // two saves in flight never share a temporary
}

TEST(FileIoWriteAtomically, CreatesANewFile) {
    fs::path dir = fresh_dir();
    eclat::write_text_file_atomically(dir / "new.txt", "hello");
    EXPECT_EQ(eclat::read_text_file(dir / "new.txt"), "hello");
    EXPECT_EQ(names_in(dir), std::vector<std::string>{"new.txt"});
}

TEST(FileIoWriteAtomically, ReplacesContentAndLeavesNoTemporary) {
    fs::path dir = fresh_dir();
    fs::path target = dir / "out.txt";
    write_plain(target, "a much longer original content that must not survive in part");
    eclat::write_text_file_atomically(target, "short");
    EXPECT_EQ(eclat::read_text_file(target), "short");
    EXPECT_EQ(names_in(dir), std::vector<std::string>{"out.txt"});
}

TEST(FileIoWriteAtomically, WriterGetsATemporaryPathNotTheTarget) {
    fs::path dir = fresh_dir();
    fs::path target = dir / "out.txt";
    write_plain(target, "old");
    fs::path seen;
    eclat::write_atomically(target, [&](const fs::path& tmp) {
        seen = tmp;
        EXPECT_NE(tmp, target);
        EXPECT_EQ(tmp.parent_path(), dir);  // same file system, so the rename is atomic
        EXPECT_EQ(eclat::read_text_file(target), "old");  // untouched while writing
        write_plain(tmp, "new");
    });
    EXPECT_EQ(eclat::read_text_file(target), "new");
    EXPECT_FALSE(fs::exists(seen));
}

TEST(FileIoWriteAtomically, ThrowingWriterLeavesTheOriginalAndNoTemporary) {
    fs::path dir = fresh_dir();
    fs::path target = dir / "keep.txt";
    write_plain(target, "original");
    fs::path seen;
    EXPECT_THROW(eclat::write_atomically(target,
                                         [&](const fs::path& tmp) {
                                             seen = tmp;
                                             write_plain(tmp, "half writ");  // a partial file exists
                                             throw std::runtime_error("disk full");
                                         }),
                 std::runtime_error);
    EXPECT_EQ(eclat::read_text_file(target), "original");
    EXPECT_FALSE(fs::exists(seen));
    EXPECT_EQ(names_in(dir), std::vector<std::string>{"keep.txt"});
}

TEST(FileIoWriteAtomically, ThrowingWriterCreatesNoTargetWhenThereWasNone) {
    fs::path dir = fresh_dir();
    EXPECT_THROW(eclat::write_atomically(dir / "never.txt",
                                         [](const fs::path& tmp) {
                                             write_plain(tmp, "x");
                                             throw eclat::Error("encoder failed");
                                         }),
                 eclat::Error);
    EXPECT_TRUE(names_in(dir).empty());
}

TEST(FileIoWriteAtomically, MissingDirectoryThrowsNamingIt) {
    fs::path dir = fresh_dir() / "no" / "such";
    bool called = false;
    try {
        eclat::write_atomically(dir / "x.txt", [&](const fs::path&) { called = true; });
        FAIL() << "no error";
    } catch (const eclat::Error& e) {
        EXPECT_NE(std::string(e.what()).find(dir.string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("directory"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(called);
    EXPECT_FALSE(fs::exists(dir));
}

TEST(FileIoWriteAtomically, WriterThatWritesNothingIsAnErrorNamingTheTarget) {
    fs::path dir = fresh_dir();
    fs::path target = dir / "out.txt";
    write_plain(target, "original");
    try {
        eclat::write_atomically(target, [](const fs::path&) {});
        FAIL() << "no error";
    } catch (const eclat::Error& e) {
        EXPECT_EQ(e.where().file, target.string());
    }
    EXPECT_EQ(eclat::read_text_file(target), "original");
    EXPECT_EQ(names_in(dir), std::vector<std::string>{"out.txt"});
}

}  // namespace
