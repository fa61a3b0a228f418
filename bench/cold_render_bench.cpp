// What a user waits for: `eclat render scenes/lab/phong.json -o x.png --size 1280x720` as a
// whole process (exec, dynamic loading, EGL, shaders, one frame, PNG encode, exit). Spawned
// directly (posix_spawn, no shell) so no shell start-up is timed.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <sstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

extern char** environ;

namespace {

namespace fs = std::filesystem;

struct RunResult {
    double wall_ms = 0;
    std::string error;   // empty on success
    std::string stderr_text;
};

fs::path scratch_dir() {
    static const fs::path dir = [] {
        std::string templ = (fs::temp_directory_path() / "eclat-bench-XXXXXX").string();
        if (!mkdtemp(templ.data())) throw std::runtime_error("mkdtemp failed for " + templ);
        return fs::path(templ);
    }();
    return dir;
}

// Spawns eclat with our environment plus `extra_env`; stdout goes to /dev/null, stderr to a file.
RunResult run_eclat(const std::vector<std::string>& extra_env, bool timings) {
    const fs::path png = scratch_dir() / "out.png";
    const fs::path err = scratch_dir() / "stderr.txt";
    fs::remove(png);
    std::vector<std::string> args = {ECLAT_BINARY, "render",  ECLAT_SOURCE_DIR "/scenes/lab/phong.json", "-o", png.string(),
                                     "--size",     "1280x720"};
    if (timings) args.push_back("--timings");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> env_strings(extra_env);
    for (char** e = environ; *e; ++e) {
        std::string entry(*e);
        bool overridden = false;
        for (const auto& x : extra_env) overridden |= entry.compare(0, x.find('=') + 1, x, 0, x.find('=') + 1) == 0;
        if (!overridden) env_strings.push_back(std::move(entry));
    }
    std::vector<char*> envp;
    for (auto& e : env_strings) envp.push_back(e.data());
    envp.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);

    RunResult r;
    const auto start = std::chrono::steady_clock::now();
    pid_t pid = 0;
    int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
    int status = 0;
    if (rc == 0) waitpid(pid, &status, 0);
    r.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    posix_spawn_file_actions_destroy(&actions);

    std::ifstream in(err);
    r.stderr_text.assign(std::istreambuf_iterator<char>(in), {});
    if (rc != 0) r.error = "posix_spawn failed: " + std::to_string(rc);
    else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) r.error = "eclat failed: " + r.stderr_text;
    else if (!fs::exists(png) || fs::file_size(png) == 0) r.error = "eclat exited 0 but wrote no PNG";
    return r;
}

// Mesa reads MESA_SHADER_CACHE_DISABLE; "warm" uses whatever cache the caller's environment
// names (default ~/.cache/mesa_shader_cache) after one untimed run has filled it.
std::vector<std::string> cache_env(bool cache_disabled) {
    if (cache_disabled) return {"MESA_SHADER_CACHE_DISABLE=true"};
    return {};
}

// One untimed run per cache state and process: fills Mesa's cache and the page cache (eclat,
// its ~260 shared libraries, the scene's files), so "warm" means warm from the first repetition.
std::string warm_up_once(bool no_cache) {
    static std::string error[2];
    static bool done[2] = {false, false};
    if (!done[no_cache]) {
        error[no_cache] = run_eclat(cache_env(no_cache), false).error;
        done[no_cache] = true;
    }
    return error[no_cache];
}

void BM_ColdRenderPhong(benchmark::State& state) {
    const bool no_cache = state.range(0) != 0;
    state.SetLabel(no_cache ? "shader cache disabled" : "shader cache warm");
    if (std::string error = warm_up_once(no_cache); !error.empty()) {
        state.SkipWithError(error.c_str());
        return;
    }
    for (auto _ : state) {
        RunResult r = run_eclat(cache_env(no_cache), false);
        if (!r.error.empty()) {
            state.SkipWithError(r.error.c_str());
            break;
        }
    }
}
// One render per repetition, 7 repetitions: the median is the number to quote.
BENCHMARK(BM_ColdRenderPhong)
    ->ArgName("no_cache")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1)
    ->Repetitions(7)
    ->ReportAggregatesOnly(true);

// "eclat: timings (ms): scene load + image decode 12.3 | context 4.5 | ... | total 99.9"
// → {"scene_load_image_decode_ms": 12.3, "context_ms": 4.5, ..., "total_ms": 99.9}
std::map<std::string, double> parse_timings(const std::string& text) {
    std::map<std::string, double> phases;
    const std::string marker = "timings (ms):";
    std::size_t at = text.find(marker);
    if (at == std::string::npos) return phases;
    std::string line = text.substr(at + marker.size(), text.find('\n', at) - at - marker.size());
    std::stringstream fields(line);
    for (std::string field; std::getline(fields, field, '|');) {
        std::size_t value_at = field.find_last_of(' ', field.find_last_not_of(' '));
        if (value_at == std::string::npos) continue;
        std::string key;
        for (char c : field.substr(0, value_at)) {
            if (std::isalnum(static_cast<unsigned char>(c))) key += c;
            else if (!key.empty() && key.back() != '_') key += '_';
        }
        while (!key.empty() && key.back() == '_') key.pop_back();
        phases[key + "_ms"] = std::strtod(field.c_str() + value_at, nullptr);
    }
    return phases;
}

// Where the time of one cold render goes, from eclat's own --timings line; the median over 5
// renders of each counter is the number to quote. process_overhead_ms = our wall time minus eclat's "total": exec, dynamic
// loading, static init, CLI parsing, EGL teardown and exit, which eclat cannot time itself.
void BM_ColdRenderPhases(benchmark::State& state) {
    const bool no_cache = state.range(0) != 0;
    state.SetLabel(no_cache ? "shader cache disabled" : "shader cache warm");
    warm_up_once(no_cache);
    std::map<std::string, double> sum;
    for (auto _ : state) {
        RunResult r = run_eclat(cache_env(no_cache), true);
        std::map<std::string, double> phases = parse_timings(r.stderr_text);
        if (!r.error.empty() || !phases.count("total_ms")) {
            state.SkipWithError(r.error.empty() ? "no timings line on eclat's stderr" : r.error.c_str());
            break;
        }
        phases["process_overhead_ms"] = r.wall_ms - phases["total_ms"];
        for (const auto& [k, v] : phases) sum[k] += v;
    }
    for (const auto& [k, v] : sum) state.counters[k] = benchmark::Counter(v, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_ColdRenderPhases)
    ->ArgName("no_cache")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace

int main(int argc, char** argv) {
    // eclat inherits these; overwrite = 0 so a caller's explicit choice wins.
    setenv("GALLIUM_DRIVER", "llvmpipe", 0);
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    std::error_code ignored;
    fs::remove_all(scratch_dir(), ignored);
    return 0;
}
