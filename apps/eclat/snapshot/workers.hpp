#pragma once
// Worker processes: each forked before any GL or thread exists, each with its own context and
// caches, fed case indices over a pipe and answering with one JSON result per line. A worker
// that dies (a driver crash) costs the case it was on an ERROR, never the run: the others go on
// in a fresh worker.
#include <csignal>
#include <functional>
#include <vector>

#include "snapshot/case_runner.hpp"

namespace eclat::cli {

// Set by SIGINT/SIGTERM: workers finish the case in hand, nothing new starts.
extern volatile std::sig_atomic_t g_snapshot_interrupted;
void install_interrupt_handlers();

// Runs every case on `jobs` workers; results come back in case order. `on_result` sees each
// as it arrives (for the progress line). With `interrupted` set on return, some results are
// missing (status ERROR, message "not run").
std::vector<CaseResult> run_in_workers(const std::vector<SnapshotCase>& cases, const RunSettings& settings, int jobs,
                                       const std::function<void(const CaseResult&)>& on_result, bool& interrupted);

}  // namespace eclat::cli
