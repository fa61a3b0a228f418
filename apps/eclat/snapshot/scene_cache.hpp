#pragma once
// Scenes a worker has loaded, so cases that draw the same file (several views, cameras or
// sizes of one model) decode it once: keyed by the file's path, size and mtime plus what the
// case options change in the scene itself, bounded by an estimate of the bytes held (images,
// mesh arrays), least recently used first out. Each entry has an id unique in the process,
// which OffscreenRequest::scene_id uses to skip the upload when the GPU already holds it.
// release() drops a file's scenes as soon as no case left needs them: without it a suite of
// distinct files kept every scene until the bound (issue 16: +150 MB over 100 cases of a
// 1.5 MB scene each; docs/snapshots.md).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <list>
#include <memory>
#include <string>

#include "scene/scene.hpp"

namespace eclat::cli {

class SceneCache {
public:
    explicit SceneCache(std::size_t max_bytes) : max_bytes_(max_bytes) {}

    struct Entry {
        std::string key;
        std::filesystem::path file;  // absolute, normalised: what release() matches
        std::uint64_t id = 0;
        std::size_t bytes = 0;
        std::shared_ptr<const Scene> scene;
    };
    // The scene of `file` with `prepare` applied, loading it on a miss. `variant` names what
    // `prepare` does (two different preparations need two variants). A file that fails to load
    // throws and leaves nothing cached. `load`, when given, makes the scene on a miss instead of
    // load_any_scene(file) (the worker's prefetch hands over a scene it loaded ahead).
    const Entry& get(const std::filesystem::path& file, const std::string& variant, const std::function<void(Scene&)>& prepare,
                     const std::function<Scene()>& load = {});

    // Whether get() would hit (no load, no count).
    bool contains(const std::filesystem::path& file, const std::string& variant) const;
    // Whether any variant of `file` is cached (the prefetch does not load those again).
    bool contains_file(const std::filesystem::path& file) const;

    // Forgets every cached scene of `file` (all variants); a later get() loads it again.
    void release(const std::filesystem::path& file);

    std::size_t bytes() const { return bytes_; }
    std::size_t entries() const { return entries_.size(); }
    std::size_t hits() const { return hits_; }
    std::size_t misses() const { return misses_; }

private:
    std::size_t max_bytes_;
    std::size_t bytes_ = 0, hits_ = 0, misses_ = 0;
    std::uint64_t next_id_ = 1;
    std::list<Entry> entries_;  // most recently used first
};

// What `scene` holds in CPU memory, roughly: image pixels and mesh arrays.
std::size_t scene_bytes(const Scene& scene);

}  // namespace eclat::cli
