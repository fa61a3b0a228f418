#pragma once
// What `eclat snapshot` runs: cases collected from scene files (.json), glTF files
// (.gltf/.glb) and suite files (*.snapshots.json), given one by one or found in folders.
#include <filesystem>
#include <string>
#include <vector>

#include "snapshot/case_options.hpp"

namespace eclat::cli {

struct SnapshotCase {
    std::string name;              // "lab/phong", "models/a", "suite/case.view-normal"; golden GOLDENS/<name>.png
    std::filesystem::path subject; // the scene or glTF file drawn
    std::string origin;            // where the case comes from, for messages: a file, or suite file:line:col
    CaseOptions options;
};

// Every case of `inputs`, in a stable order: each input in turn, a folder's entries sorted by
// name. `base` holds the command line's case options; suites and their cases override them.
// Throws Error for an input that does not exist, a malformed suite, or two cases with one name
// (naming both).
std::vector<SnapshotCase> collect_cases(const std::vector<std::string>& inputs, const CaseOptions& base);

bool is_suite_file(const std::filesystem::path& path);

}  // namespace eclat::cli
