#pragma once
// Helpers of the editor-core tests: a fresh folder per test, files, and a line diff.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace eclat::editor::test {

namespace fs = std::filesystem;

// An empty folder of this test's own under the gtest temp dir.
inline fs::path fresh_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string("eclat_editor_") + info->test_suite_name() + "_" + info->name();
    for (auto& c : name)
        if (c == '/') c = '_';
    fs::path dir = fs::path(::testing::TempDir()) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

inline void write_file(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

inline std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

inline std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

// The lines a minimal diff removes from `before` and adds in `after` (longest common subsequence).
struct LineDiff {
    std::vector<std::string> removed, added;
};

inline LineDiff diff_lines(const std::string& before, const std::string& after) {
    const auto a = lines_of(before), b = lines_of(after);
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::vector<std::size_t>> lcs(n + 1, std::vector<std::size_t>(m + 1, 0));
    for (std::size_t i = n; i-- > 0;)
        for (std::size_t j = m; j-- > 0;)
            lcs[i][j] = a[i] == b[j] ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
    LineDiff d;
    std::size_t i = 0, j = 0;
    while (i < n && j < m) {
        if (a[i] == b[j]) {
            ++i;
            ++j;
        } else if (lcs[i + 1][j] >= lcs[i][j + 1]) {
            d.removed.push_back(a[i++]);
        } else {
            d.added.push_back(b[j++]);
        }
    }
    while (i < n) d.removed.push_back(a[i++]);
    while (j < m) d.added.push_back(b[j++]);
    return d;
}

}  // namespace eclat::editor::test
