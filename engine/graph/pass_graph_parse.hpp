#pragma once
// Pipeline JSON (scenes/pipelines/*.json) → PassGraph, with schema checks: unknown keys get a
// "did you mean", wrong types name the expected and the found type, and every error names
// file:line:col and the JSON pointer. Cross-references (does this pass's resource exist?) are the
// graph compiler's job, so code-built descriptions get the same checks.
#include <filesystem>
#include <string>

#include "graph/pass_graph.hpp"

namespace eclat {

// Reads `path` and the files it names in "include" (relative to the including file; each file
// merged once, before the including file's own entries; include cycles are errors).
PassGraph load_pass_graph(const std::filesystem::path& path);

// The same for text in memory; `file_name` names it in errors and anchors relative includes.
PassGraph parse_pass_graph(std::string text, std::string file_name);

}  // namespace eclat
