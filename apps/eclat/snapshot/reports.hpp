#pragma once
// What a run leaves for people and CI: JUnit XML, an offline HTML report, the JSON summary.
// Each is written atomically, after every case has run.
#include <filesystem>
#include <string>
#include <vector>

#include "core/json.hpp"
#include "snapshot/result.hpp"

namespace eclat::cli {

struct RunSummary {
    int passed = 0, failed = 0, new_goldens = 0, errors = 0, missing = 0, updated = 0;
    double seconds = 0;
    int total() const { return passed + failed + new_goldens + errors + missing + updated; }
    bool ok() const { return failed + new_goldens + errors + missing == 0; }
};
RunSummary summarise(const std::vector<CaseResult>& results, double seconds);

// JUnit XML as CI systems read it: one <testcase> per case named by the case name; FAIL,
// NEW and MISSING are <failure>s, ERROR an <error>; render and diff paths relative to `file`.
void write_junit(const std::filesystem::path& file, const std::vector<CaseResult>& results, const RunSummary& summary);

// `dir`/index.html plus the images it shows under `dir`/images (relative links, no network):
// failures first, golden | render | diff heat map side by side, a slider between golden and
// render, a filter box.
void write_html_report(const std::filesystem::path& dir, const std::vector<CaseResult>& results, const RunSummary& summary);

// The summary object `--json` prints: counts and every case.
Json summary_json(const std::vector<CaseResult>& results, const RunSummary& summary, int exit_code);

// Status order of reports: what needs a reviewer first.
int report_rank(CaseStatus status);

}  // namespace eclat::cli
