#pragma once
// The outcome of one case, as workers send it to the runner and reports read it.
#include <string>

#include "core/json.hpp"

namespace eclat::cli {

// PASS, FAIL, NEW (no golden), ERROR (could not load or render), MISSING (--strict: a golden
// without a case), UPDATED (--update wrote the golden).
enum class CaseStatus { pass, fail, new_golden, error, missing, updated };

std::string status_name(CaseStatus status);
// Whether the status makes the run exit 1.
bool is_failure(CaseStatus status);

struct CaseResult {
    std::string name;
    CaseStatus status = CaseStatus::error;
    std::string message;  // the comparison's numbers, or the error (file:line: what)
    double ms = 0;        // load + render + compare, in the worker
    // Where `ms` went (--json's "phases"): context and program set-up, scene load or cache hit,
    // upload, draw, readback, and
    // the finishing half (golden decode and comparison, PNG encodes), which overlaps the next
    // case's render on the worker's second thread.
    struct Phases {
        double setup_ms = 0, load_ms = 0, upload_ms = 0, draw_ms = 0, readback_ms = 0, finish_ms = 0;
        // Textures uploaded while a prefetched load was still decoding (inside load_ms) and
        // adopted by this case's upload (ScenePrefetch::take serving its image handoff).
        int early_textures = 0;
    } phases;
    bool prefetched = false;  // the scene was loaded ahead, while the worker drew (ScenePrefetch)
    std::string subject;      // the file drawn ("" for MISSING)
    std::string golden;   // GOLDENS/<name>.png
    std::string render;   // the render when written (FAIL, NEW), else ""
    std::string diff;     // the diff heat map when written (FAIL), else ""
    // The comparison, when one ran.
    std::string metric;
    long long failing_pixels = 0, total_pixels = 0;
    double max_error = 0, mean_error = 0, threshold = 0, max_failing_fraction = 0;

    Json to_json() const;
    static CaseResult from_json(const Json& json);
};

}  // namespace eclat::cli
