// Fuzz harness for the scene loader (eclat_scene, no GL): load_scene(bytes), once stopping at
// the first error and once in check mode (every error collected, texture headers only). The
// input is named input.json in a per-process scratch folder (under /dev/shm when it exists)
// holding files it may name, so includes, prefabs and overrides are fuzzed too: a valid include
// (lib.json: a material, a camera, a light), a prefab (rock.json: named nested entities), one
// that includes itself (cycle.json), one with a syntax error (broken.json).
//
// Expected: a Scene or an eclat::Error. Every other exception escapes and crashes (a finding).
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "fuzz_targets.hpp"
#include "scene/scene_loader.hpp"

namespace eclat::fuzz {

namespace {

namespace fs = std::filesystem;

class SceneScratch {
public:
    SceneScratch() {
        std::error_code ec;
        fs::path base = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
        dir_ = base / ("eclat-fuzz-scene-" + std::to_string(::getpid()));
        fs::create_directories(dir_, ec);
        if (ec) {
            std::fprintf(stderr, "eclat fuzz: cannot create %s: %s\n", dir_.c_str(), ec.message().c_str());
            std::exit(1);
        }
        write("lib.json", R"({"materials": {"stone": {"baseColor": [0.5, 0.5, 0.5, 1]}},
          "cameras": {"top": {"position": [0, 5, 0.1]}},
          "entities": [{"name": "sun", "light": {"type": "directional"}}]})");
        write("rock.json", R"({"materials": {"stone": {"phong": {"ks": 0.2}}},
          "entities": [{"name": "slab", "mesh": {"shape": "cube"}, "material": "stone",
                        "children": [{"name": "a/b", "mesh": {"shape": "cube", "size": 0.2}}]}]})");
        write("cycle.json", R"({"include": ["cycle.json"]})");
        write("broken.json", R"({"entities": [)");
        input_ = dir_ / "input.json";
    }
    ~SceneScratch() {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    SceneScratch(const SceneScratch&) = delete;
    SceneScratch& operator=(const SceneScratch&) = delete;

    // The input written where its relative paths find the helper files.
    const fs::path& put(const std::uint8_t* data, std::size_t size) const {
        std::ofstream out(input_, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
        return input_;
    }

private:
    void write(const char* name, const std::string& text) const {
        std::ofstream out(dir_ / name, std::ios::binary | std::ios::trunc);
        out << text;
        if (!out) {
            std::fprintf(stderr, "eclat fuzz: cannot write %s\n", (dir_ / name).c_str());
            std::exit(1);
        }
    }

    fs::path dir_;
    fs::path input_;
};

const SceneScratch& scene_scratch() {
    static SceneScratch s;
    return s;
}

}  // namespace

Outcome scene_one_input(const std::uint8_t* data, std::size_t size) {
    const fs::path& file = scene_scratch().put(data, size);
    std::vector<Error> errors;
    SceneLoadOptions check;
    check.errors = &errors;
    check.decode_images = false;
    try {
        (void)load_scene(file, check);  // throws only for the top file's syntax
    } catch (const Error&) {}
    try {
        (void)load_scene(file);
        return Outcome::loaded;
    } catch (const Error&) {
        return Outcome::refused;
    }
}

}  // namespace eclat::fuzz

#ifdef ECLAT_LIBFUZZER
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    eclat::fuzz::scene_one_input(data, size);
    return 0;
}
#endif
