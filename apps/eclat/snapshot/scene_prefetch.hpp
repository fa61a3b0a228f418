#pragma once
// One scene loading ahead of its case on a thread of its own, so a worker decodes the next
// file's images while the current file's cases draw (and the first file's while the GL context
// comes up). One slot: a worker holds at most one scene beyond its cache, so memory stays
// bounded by one scene per worker whatever the suite. A load that fails keeps its exception
// for the case that takes it, which reports it as ERROR like a load of its own would.
#include <cstdint>
#include <filesystem>
#include <future>
#include <optional>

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
    // disk since the load started.
    std::optional<Scene> take(const std::filesystem::path& file);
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
    std::future<Scene> loading_;
    std::size_t started_ = 0, taken_ = 0;
};

}  // namespace eclat::cli
