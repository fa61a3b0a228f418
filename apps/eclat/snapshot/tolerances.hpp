#pragma once
// GOLDENS/tolerance.json: a default, then per folder of case names ("folders": {"lab": ...},
// the longest matching folder wins), then per case ("scenes": {"lab/phong": ...}). A case's
// own options (--metric, --threshold, --max-failing-fraction, or the same suite keys) win last.
#include <filesystem>
#include <map>
#include <string>

#include "assets/image_compare.hpp"
#include "snapshot/case_options.hpp"

namespace eclat::cli {

struct Tolerances {
    CompareTolerance fallback;
    std::map<std::string, CompareTolerance> per_folder;  // "lab" → for "lab/..." cases
    std::map<std::string, CompareTolerance> per_case;

    CompareTolerance for_case(const std::string& name, const CaseOptions& options) const;
};

// A missing file means the built-in defaults; a malformed one throws Error at its place.
Tolerances load_tolerances(const std::filesystem::path& file);

}  // namespace eclat::cli
