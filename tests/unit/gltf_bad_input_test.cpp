// Broken glTF files are refused cleanly: every file in tests/data/gltf-bad (written by its
// make_corpus.py) must make load_gltf throw eclat::Error whose one-line message starts with the
// file (and line:col for .gltf) and contains the substrings expected.tsv lists for it: the JSON
// pointer and a key phrase. No crash, no hang, no other exception type, no huge allocation.
#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "assets/gltf_asset.hpp"
#include "core/error.hpp"

namespace eclat {
namespace {

namespace fs = std::filesystem;
const fs::path kCorpus = fs::path(ECLAT_SOURCE_DIR) / "tests/data/gltf-bad";

struct BadCase {
    std::string file;
    std::vector<std::string> expected;  // all must appear in what()
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.file; }

std::vector<BadCase> read_expected() {
    std::vector<BadCase> cases;
    std::ifstream in(kCorpus / "expected.tsv");
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> fields;
        std::stringstream ss(line);
        for (std::string f; std::getline(ss, f, '\t');) fields.push_back(f);
        if (fields.size() < 2) continue;  // ListsEveryCorpusFile reports the malformed line
        cases.push_back({fields[0], {fields.begin() + 1, fields.end()}});
    }
    return cases;
}

// What load_gltf threw: "" if it returned normally; a note if the exception was not ours.
std::string load_error(const fs::path& file, bool* was_eclat_error = nullptr) {
    if (was_eclat_error) *was_eclat_error = false;
    try {
        load_gltf(file);
    } catch (const Error& e) {
        if (was_eclat_error) *was_eclat_error = true;
        return e.what();
    } catch (const std::exception& e) {
        return std::string("(not an eclat::Error) ") + e.what();
    }
    return {};
}

std::string escape_regex(const std::string& s) {
    static const std::regex special(R"([.^$|()\[\]{}*+?\\])");
    return std::regex_replace(s, special, R"(\$&)");
}

class GltfBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(GltfBadInput, RefusedWithFileAndPointer) {
    const BadCase& c = GetParam();
    const fs::path file = kCorpus / c.file;
    ASSERT_TRUE(fs::exists(file)) << file;

    const auto start = std::chrono::steady_clock::now();
    bool ours = false;
    const std::string what = load_error(file, &ours);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    ASSERT_FALSE(what.empty()) << c.file << " loaded without an error";
    EXPECT_TRUE(ours) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "not one line: " << what;
    EXPECT_EQ(what.rfind(file.string(), 0), 0u) << "does not start with the file: " << what;
    if (file.extension() == ".gltf") {
        const std::regex located("^" + escape_regex(file.string()) + R"(:\d+:\d+: )");
        EXPECT_TRUE(std::regex_search(what, located)) << "no line:col after the file: " << what;
    }
    for (const auto& e : c.expected) EXPECT_NE(what.find(e), std::string::npos) << "missing \"" << e << "\" in: " << what;
    EXPECT_LT(seconds, 5.0) << "refusing " << c.file << " took " << seconds << " s";
}

std::string case_name(const ::testing::TestParamInfo<BadCase>& info) {
    std::string name;
    for (char ch : info.param.file) name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(GltfBadInputFiles, GltfBadInput, ::testing::ValuesIn(read_expected()), case_name);

// The corpus and expected.tsv agree: every case file has an entry, every entry a file, and
// the support files (the valid bases, a short .bin) are the only extra files.
TEST(GltfBadInputCorpus, ListsEveryCorpusFile) {
    const auto cases = read_expected();
    ASSERT_GE(cases.size(), 30u) << "expected.tsv is missing or nearly empty";
    std::set<std::string> listed;
    for (const auto& c : cases) {
        EXPECT_TRUE(listed.insert(c.file).second) << "listed twice: " << c.file;
        EXPECT_FALSE(c.expected.empty()) << c.file;
        for (const auto& e : c.expected) EXPECT_FALSE(e.empty()) << "empty substring for " << c.file;
    }
    const std::set<std::string> support = {"make_corpus.py", "expected.tsv", "base.gltf", "base.glb", "buffer-short-bin.bin"};
    for (const auto& entry : fs::directory_iterator(kCorpus)) {
        const std::string name = entry.path().filename().string();
        if (!support.count(name)) {
            EXPECT_TRUE(listed.count(name)) << name << " has no line in expected.tsv";
        }
    }
    for (const auto& name : listed) EXPECT_TRUE(fs::exists(kCorpus / name)) << name << " is listed but missing";
}

// Each case is one edit of these: they load, so the edit is what the loader refuses.
TEST(GltfBadInputCorpus, BaseAssetsLoad) {
    for (const char* name : {"base.gltf", "base.glb"}) {
        SCOPED_TRACE(name);
        GltfAsset asset;
        ASSERT_NO_THROW(asset = load_gltf(kCorpus / name));
        EXPECT_EQ(asset.mesh_data.size(), 1u);
        EXPECT_EQ(asset.triangle_count, 2u);
        EXPECT_EQ(asset.images.size(), 1u);
        EXPECT_EQ(asset.lights.size(), 1u);
        ASSERT_EQ(asset.nodes.size(), 2u);
        EXPECT_EQ(asset.nodes[1].light, 0);
        EXPECT_EQ(asset.roots, std::vector<int>{0});
    }
}

// A count of 2^31 is refused before anything is sized by it: with the address space capped
// at what the process uses now plus 256 MiB, the refusal is still our Error, not bad_alloc.
TEST(GltfBadInputCorpus, HugeCountRefusedWithoutAllocating) {
    std::size_t vm_kib = 0;
    {
        std::ifstream status("/proc/self/status");
        for (std::string line; std::getline(status, line);)
            if (line.rfind("VmSize:", 0) == 0) vm_kib = std::stoull(line.substr(7));
    }
    if (vm_kib == 0) GTEST_SKIP() << "no /proc/self/status";
    if (vm_kib > (std::size_t{64} << 20)) GTEST_SKIP() << "address space reserved (a sanitizer?): cap not meaningful";
    rlimit old{};
    ASSERT_EQ(getrlimit(RLIMIT_AS, &old), 0);
    rlimit capped = old;
    capped.rlim_cur = static_cast<rlim_t>((vm_kib << 10) + (std::size_t{256} << 20));
    if (old.rlim_cur != RLIM_INFINITY && old.rlim_cur < capped.rlim_cur) capped.rlim_cur = old.rlim_cur;
    ASSERT_EQ(setrlimit(RLIMIT_AS, &capped), 0);
    bool ours = false;
    const std::string what = load_error(kCorpus / "accessor-count-huge.gltf", &ours);
    setrlimit(RLIMIT_AS, &old);
    EXPECT_TRUE(ours) << what;
    EXPECT_NE(what.find("more than the limit accessor_elements"), std::string::npos) << what;
}

}  // namespace
}  // namespace eclat
