#include "huge_pages.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace eclat::cli {

namespace {
constexpr const char* kTunable = "glibc.malloc.hugetlb";
// Set across the exec: the user's GLIBC_TUNABLES behind a "=" (or "-" when it was unset).
constexpr const char* kSaved = "ECLAT_HUGE_PAGES_SAVED_TUNABLES";

bool thp_madvise_mode() {
    std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string line;
    std::getline(in, line);
    return line.find("[madvise]") != std::string::npos;
}
}  // namespace

void reexec_with_huge_pages(char** argv) {
    if (const char* saved = std::getenv(kSaved)) {
        // The second start: give children the environment the user gave us.
        const std::string value(saved);
        if (value.rfind('=', 0) == 0) setenv("GLIBC_TUNABLES", value.c_str() + 1, 1);
        else unsetenv("GLIBC_TUNABLES");
        unsetenv(kSaved);
        return;
    }
    const char* off = std::getenv("ECLAT_HUGE_PAGES");
    if (off && std::string(off) == "0") return;
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    const std::string user = tunables ? tunables : "";
    if (user.find(kTunable) != std::string::npos || !thp_madvise_mode()) return;
    const std::string saved = tunables ? "=" + user : "-";
    const std::string with = (user.empty() ? "" : user + ":") + kTunable + "=1";
    if (setenv(kSaved, saved.c_str(), 1) != 0 || setenv("GLIBC_TUNABLES", with.c_str(), 1) != 0) return;
    // Through the file's own path where it can be read, so the new process keeps its name
    // (ps, top and perf show "eclat", not "exe"); /proc/self/exe where the file has gone.
    std::error_code error;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
    if (!error) execv(self.c_str(), argv);
    execv("/proc/self/exe", argv);
    // Still here: run without them, in the environment we were given.
    if (tunables) setenv("GLIBC_TUNABLES", user.c_str(), 1);
    else unsetenv("GLIBC_TUNABLES");
    unsetenv(kSaved);
}

double anon_huge_pages_mib() {
    std::ifstream in("/proc/self/smaps_rollup");
    const std::string prefix = "AnonHugePages:";
    for (std::string line; std::getline(in, line);)
        if (line.rfind(prefix, 0) == 0) return std::stod(line.substr(prefix.size())) / 1024.0;  // "  2048 kB"
    return 0;
}

}  // namespace eclat::cli
