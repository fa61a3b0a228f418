#pragma once
// One scene loading ahead of its case on a thread of its own, so a worker decodes the next
// file's images while the current file's cases draw (and the first file's while the GL context
// comes up). One slot: a worker holds at most one scene beyond its cache, so memory stays
// bounded by one scene per worker whatever the suite. A load that fails keeps its exception
// for the case that takes it, which reports it as ERROR like a load of its own would.
// A case that takes a load still running serves its image handoff meanwhile: the worker
// uploads each image as it decodes instead of waiting for the whole scene (as `eclat render`).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <future>
#include <memory>
#include <optional>

#include "assets/image_handoff.hpp"
#include "scene/scene.hpp"

namespace eclat::cli {

class ScenePrefetch {
public:
    ScenePrefetch() = default;
    ScenePrefetch(const ScenePrefetch&) = delete;
    ScenePrefetch& operator=(const ScenePrefetch&) = delete;
    ~ScenePrefetch();

    // Starts loading `file` unless the slot already holds it. A finished load of another file
    // (a hint that came to nothing) is dropped for it; one still running is left to finish, and
    // `file` is then not prefetched (its case loads it itself).
    void start(const std::filesystem::path& file);
    // The scene of `file` when the slot holds it (waiting for the load to end; rethrowing its
    // error), emptying the slot; nothing when it holds another file or that file changed on
    // disk since the load started. While the load still runs, `serve` (if given) is called
    // with its image handoff, to take images as they decode until the load ends
    // (OffscreenRenderer::upload_while_loading); images decoded before then were declined and
    // stay in the scene. An error of `serve` is thrown after the load ended, unless the load
    // failed too: its error names the user's file and goes first.
    std::optional<Scene> take(const std::filesystem::path& file, const std::function<void(ImageHandoff&)>& serve = {});
    // Whether the slot holds `file` (loading or loaded).
    bool holds(const std::filesystem::path& file) const;

    std::size_t started() const { return started_; }
    std::size_t taken() const { return taken_; }

private:
    struct Stamp {
        std::filesystem::path file;  // absolute, normalised
        std::uintmax_t size = 0;
        long long mtime = 0;
        bool operator==(const Stamp&) const = default;
    };
    static Stamp stamp(const std::filesystem::path& file);
    void drop();  // waits for the load in the slot (if any) and forgets it

    std::optional<Stamp> stamp_;
    // Lives until its load ended: the load's decode threads offer to it.
    std::unique_ptr<ImageHandoff> handoff_;
    std::future<Scene> loading_;
    std::size_t started_ = 0, taken_ = 0;
};

}  // namespace eclat::cli
