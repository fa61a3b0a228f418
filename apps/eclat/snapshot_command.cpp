// `eclat snapshot`: collects cases (scenes, glTF files, suites), selects them (--filter,
// --shard), runs them on worker processes, and reports (console, --json, --junit, --report).
// The pieces live in snapshot/: case_options (the flags a case takes), cases + suite (what to
// run), selection, case_runner + scene_cache (one case in a worker), workers, tolerances,
// reports.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>

#include "cli_common.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "snapshot/case_options.hpp"
#include "snapshot/cases.hpp"
#include "snapshot/progress.hpp"
#include "snapshot/reports.hpp"
#include "snapshot/selection.hpp"
#include "snapshot/workers.hpp"

namespace eclat::cli {

namespace {

// An exit code of its own for a run stopped by SIGINT/SIGTERM (128 + SIGINT, as shells do).
constexpr int kExitInterrupted = 130;

struct SnapshotOptions {
    std::vector<std::string> inputs;
    std::string goldens;
    std::string out = "snapshot-out";
    std::string tolerance;
    CaseOptions case_options;
    std::string update;  // "", or all / new / failed
    bool strict = false;
    std::string junit, report;
    bool json = false;
    int jobs = 1;
    std::string shard;
    std::string filter;
    std::size_t cache_mib = 1024;
    bool no_prefetch = false;
};

UpdateMode update_mode(const std::string& text) {
    if (text.empty()) return UpdateMode::none;
    if (text == "new") return UpdateMode::new_only;
    if (text == "failed") return UpdateMode::failed;
    return UpdateMode::all;
}

// --strict: goldens no case claims, among those this run is responsible for (the same
// --filter and --shard apply to golden names).
std::vector<CaseResult> missing_goldens(const std::filesystem::path& goldens, const std::set<std::string>& case_names,
                                        const std::string& filter, const Shard& shard) {
    std::vector<CaseResult> missing;
    std::error_code ec;
    if (!std::filesystem::is_directory(goldens, ec)) return missing;
    std::vector<std::string> names;
    for (auto it = std::filesystem::recursive_directory_iterator(goldens); it != std::filesystem::recursive_directory_iterator();
         ++it) {
        const std::string leaf = it->path().filename().string();
        if (leaf.front() == '.') {
            if (it->is_directory()) it.disable_recursion_pending();
            continue;
        }
        if (!it->is_regular_file() || it->path().extension() != ".png") continue;
        std::filesystem::path rel = std::filesystem::relative(it->path(), goldens);
        names.push_back(rel.replace_extension().generic_string());
    }
    std::sort(names.begin(), names.end());
    for (const auto& name : names) {
        if (case_names.count(name) || !matches_filter(name, filter) || !in_shard(name, shard)) continue;
        CaseResult r;
        r.name = name;
        r.status = CaseStatus::missing;
        r.golden = (goldens / (name + ".png")).string();
        r.message = "golden without a case: " + r.golden + " (remove it, or restore its case)";
        missing.push_back(std::move(r));
    }
    return missing;
}

int run_snapshot(const SnapshotOptions& o) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    std::FILE* log = o.json ? stderr : stdout;
    const Shard shard = o.shard.empty() ? Shard{} : parse_shard(o.shard);
    if (o.jobs < 1) throw Error("-j: expected a worker count of at least 1, got " + std::to_string(o.jobs));

    RunSettings settings;
    settings.goldens = o.goldens;
    settings.out = o.out;
    settings.update = update_mode(o.update);
    settings.cache_bytes = o.cache_mib << 20;
    settings.prefetch = !o.no_prefetch;
    settings.tolerances = load_tolerances(o.tolerance.empty() ? settings.goldens / "tolerance.json"
                                                              : std::filesystem::path(o.tolerance));

    check_case_options(o.case_options);
    std::vector<SnapshotCase> all = collect_cases(o.inputs, o.case_options);
    if (all.empty())
        throw Error({o.inputs.front()}, "no snapshot subjects found (scenes .json, glTF .gltf/.glb, suites .snapshots.json)");
    std::set<std::string> all_names;
    std::vector<SnapshotCase> cases;
    for (auto& c : all) {
        all_names.insert(c.name);
        if (matches_filter(c.name, o.filter) && in_shard(c.name, shard)) cases.push_back(std::move(c));
    }

    install_interrupt_handlers();
    Progress progress(log, cases.size());
    bool interrupted = false;
    std::vector<CaseResult> results;
    if (!cases.empty())
        results = run_in_workers(
            cases, settings, o.jobs, [&](const CaseResult& r) { progress.report(r); }, interrupted);
    progress.done();
    if (interrupted) {
        std::fprintf(stderr, "eclat: snapshot interrupted: %zu of %zu cases did not run; no report written\n",
                     static_cast<std::size_t>(
                         std::count_if(results.begin(), results.end(),
                                       [](const CaseResult& r) { return r.message == "not run (interrupted)"; })),
                     results.size());
        return kExitInterrupted;
    }
    if (o.strict)
        for (CaseResult& r : missing_goldens(settings.goldens, all_names, o.filter, shard)) {
            progress.report(r);
            results.push_back(std::move(r));
        }

    const RunSummary summary = summarise(results, std::chrono::duration<double>(Clock::now() - start).count());
    const int exit_code = summary.ok() ? kExitOk : kExitTestFailure;
    if (!o.junit.empty()) write_junit(o.junit, results, summary);
    if (!o.report.empty()) write_html_report(o.report, results, summary);
    std::fprintf(log,
                 "snapshots: %d passed, %d failed, %d new, %d errors, %d missing, %d updated (%d of %zu cases%s) in %.1f s\n",
                 summary.passed, summary.failed, summary.new_goldens, summary.errors, summary.missing, summary.updated,
                 static_cast<int>(cases.size()), all.size(), o.shard.empty() ? "" : (", shard " + o.shard).c_str(),
                 summary.seconds);
    if (o.json) std::printf("%s\n", summary_json(results, summary, exit_code).dump(2).c_str());
    return exit_code;
}

}  // namespace

Action add_snapshot_command(CLI::App& app) {
    auto o = std::make_shared<SnapshotOptions>();
    CLI::App* cmd = app.add_subcommand("snapshot", "Render cases headless and compare them with reviewed golden images");
    cmd->add_option("subjects", o->inputs,
                    "Scenes (.json), glTF files (.gltf, .glb), suites (.snapshots.json) or folders of them (searched "
                    "recursively; pipelines/ and schema/ skipped)")
        ->required();
    cmd->add_option("--goldens", o->goldens, "Folder of golden PNGs: GOLDENS/<case name>.png")->required();
    cmd->add_option("--out", o->out, "Where renders and diffs of failing and new cases go")->capture_default_str();
    cmd->add_option("--tolerance", o->tolerance, "Tolerance JSON (default: GOLDENS/tolerance.json)");
    add_case_options(*cmd, o->case_options);
    cmd->add_flag("--update{all}", o->update,
                  "Write renders as goldens: --update or --update=all every case, --update=new where none exists, "
                  "--update=failed where the comparison failed (and new ones); review them before committing")
        ->check(CLI::IsMember({"all", "new", "failed"}));
    cmd->add_flag("--strict", o->strict, "A golden without a case is a failure (MISSING)");
    cmd->add_option("--junit", o->junit, "Write a JUnit XML report to FILE");
    cmd->add_option("--report", o->report, "Write an HTML report to DIR/index.html (images under DIR; opens offline)");
    cmd->add_flag("--json", o->json, "Print the summary as JSON alone on stdout (everything else goes to stderr)");
    cmd->add_option("-j,--jobs", o->jobs, "Worker processes, each with its own GL context")->capture_default_str();
    cmd->add_option("--shard", o->shard, "Run the K-th of N parts (K from 1), split by a hash of the case name after --filter");
    cmd->add_option("--filter", o->filter, "Only cases whose name matches GLOB ('*' also matches '/')");
    cmd->add_option("--cache-mib", o->cache_mib, "Bound of each worker's scene cache, in MiB")->capture_default_str();
    cmd->add_flag("--no-prefetch", o->no_prefetch,
                  "Load each scene when its case comes, not ahead on a thread of the worker (to compare)");
    return [o] { return run_snapshot(*o); };
}

}  // namespace eclat::cli
