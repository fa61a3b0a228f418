#pragma once
// Runs cases inside one worker process: its own GL context (OffscreenRenderer, one Renderer
// per pass graph, so programs compile once per graph), its own scene cache. A case runs in two
// halves so the second overlaps the next case's render: render() loads and draws (GL, this
// thread), finish() encodes PNGs and compares with the golden (no GL, any thread).
#include <filesystem>
#include <optional>
#include <vector>

#include "render/offscreen_renderer.hpp"
#include "snapshot/cases.hpp"
#include "snapshot/result.hpp"
#include "snapshot/scene_cache.hpp"
#include "snapshot/scene_prefetch.hpp"
#include "snapshot/tolerances.hpp"

namespace eclat::cli {

// --update: none, all (every render becomes the golden), new (only where none exists), failed
// (only where the comparison failed, and new ones).
enum class UpdateMode { none, all, new_only, failed };

struct RunSettings {
    std::filesystem::path goldens;
    std::filesystem::path out;
    UpdateMode update = UpdateMode::none;
    Tolerances tolerances;
    std::size_t cache_bytes = std::size_t{1} << 30;
    // Load a scene not cached on a thread of its own ahead of its draw (ScenePrefetch):
    // `--no-prefetch` turns it off, to compare.
    bool prefetch = true;
};

// A case halfway: drawn (or failed, then `result` is final).
struct RenderedCase {
    CaseResult result;
    bool rendered = false;
    glm::ivec2 size{0};
    std::vector<std::uint8_t> rgba8;
    CompareTolerance tolerance;
    double render_ms = 0;
};

class CaseRunner {
public:
    explicit CaseRunner(const RunSettings& settings);
    // `last_of_subject`: no case after this one draws c.subject (the runner knows; it says so
    // with each case), so a scene not already cached is drawn once and its CPU copies freed.
    // `next_subject`: the file the runner means to hand this worker after c.subject's cases
    // (empty if none): it starts loading before this case draws.
    RenderedCase render(const SnapshotCase& c, bool last_of_subject = false, const std::filesystem::path& next_subject = {});
    // Never throws: a failure to write or compare becomes ERROR.
    CaseResult finish(RenderedCase rendered) const;
    // No case left will draw `subject` in this run: its cached scenes go now, not at the bound.
    void release_subject(const std::filesystem::path& subject) { cache_.release(subject); }
    const SceneCache& cache() const { return cache_; }

private:
    const RunSettings& settings_;
    std::optional<OffscreenRenderer> renderer_;  // created on the first case, in the worker
    SceneCache cache_;
    ScenePrefetch prefetch_;  // declared last: a load still running ends before the cache goes
};

}  // namespace eclat::cli
