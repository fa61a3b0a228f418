// eclat_fuzz_replay: runs one fuzz harness over every file under the given folders (or files),
// so the corpora and the repository's bad-input files are a CTest regression test with any
// compiler, sanitizers or not (fuzz/README.md).
//
//   eclat_fuzz_replay gltf|pipeline|scene PATH...
//
// Each input's name is printed before it runs, so a crash names its input. Exits 0 when every
// input loaded or was refused with an eclat::Error, 1 on a usage error or when no input was
// found; anything else the harness does not expect ends the process (abort, sanitizer report).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_targets.hpp"

namespace fs = std::filesystem;

namespace {

int usage() {
    std::fprintf(stderr,
                 "usage: eclat_fuzz_replay gltf|pipeline|scene PATH...\n"
                 "  runs the harness over every file under each PATH (a folder, recursively, or a file)\n");
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) return usage();
    using Harness = eclat::fuzz::Outcome (*)(const std::uint8_t*, std::size_t);
    Harness harness = nullptr;
    if (std::strcmp(argv[1], "gltf") == 0) harness = eclat::fuzz::gltf_one_input;
    else if (std::strcmp(argv[1], "pipeline") == 0) harness = eclat::fuzz::pipeline_one_input;
    else if (std::strcmp(argv[1], "scene") == 0) harness = eclat::fuzz::scene_one_input;
    else return usage();

    std::vector<fs::path> inputs;
    for (int i = 2; i < argc; ++i) {
        fs::path root = argv[i];
        std::error_code ec;
        if (fs::is_regular_file(root, ec)) {
            inputs.push_back(root);
            continue;
        }
        if (!fs::is_directory(root, ec)) {
            std::fprintf(stderr, "eclat_fuzz_replay: %s: no such file or folder\n", argv[i]);
            return 1;
        }
        for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator();
             it.increment(ec))
            if (it->is_regular_file(ec)) inputs.push_back(it->path());
        if (ec) {
            std::fprintf(stderr, "eclat_fuzz_replay: %s: %s\n", argv[i], ec.message().c_str());
            return 1;
        }
    }
    std::sort(inputs.begin(), inputs.end());
    if (inputs.empty()) {
        std::fprintf(stderr, "eclat_fuzz_replay: no input files found\n");
        return 1;
    }

    std::size_t loaded = 0;
    double slowest = 0.0;
    fs::path slowest_input;
    for (const fs::path& input : inputs) {
        std::ifstream in(input, std::ios::binary);
        std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (in.bad()) {
            std::fprintf(stderr, "eclat_fuzz_replay: cannot read %s\n", input.c_str());
            return 1;
        }
        std::fprintf(stderr, "%s\n", input.c_str());
        auto start = std::chrono::steady_clock::now();
        eclat::fuzz::Outcome outcome = harness(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (outcome == eclat::fuzz::Outcome::loaded) ++loaded;
        if (seconds > slowest) {
            slowest = seconds;
            slowest_input = input;
        }
    }
    std::printf("%s: %zu inputs: %zu loaded, %zu refused with an eclat::Error; slowest %.3f s (%s)\n", argv[1], inputs.size(),
                loaded, inputs.size() - loaded, slowest, slowest_input.c_str());
    return 0;
}
