#pragma once
// Suite files (*.snapshots.json): named cases, each a subject plus options keyed by the CLI
// flag names, with matrix expansion:
//   {"options": {"size": "320x180"},
//    "matrix": {"view": ["lit", "normal"]},
//    "cases": [{"name": "helmet", "subject": "models/helmet.glb", "no-ao": true,
//               "matrix": {"pass": ["fxaa=on", "fxaa=off"]}}]}
// "options" and "matrix" at the top apply to every case; a case's keys override them.
#include <filesystem>
#include <string>
#include <vector>

#include "snapshot/cases.hpp"

namespace eclat::cli {

// The cases of one suite, named `prefix/<case name>[.<key>-<value>...]`. Subjects resolve
// relative to the suite file. Throws Error with file:line:col and the JSON pointer.
std::vector<SnapshotCase> load_suite(const std::filesystem::path& file, const std::string& prefix, const CaseOptions& base);

}  // namespace eclat::cli
