#include "snapshot/huge_pages.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace eclat::cli {

namespace {
constexpr const char* kTunable = "glibc.malloc.hugetlb";

std::string read_file(const char* path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
}  // namespace

void reexec_with_huge_page_heap() {
    const char* current = std::getenv("GLIBC_TUNABLES");
    const std::string tunables = current ? current : "";
    if (tunables.find(kTunable) != std::string::npos) return;
    // "always [madvise] never": glibc's advice does nothing under "never" (or without THP).
    const std::string thp = read_file("/sys/kernel/mm/transparent_hugepage/enabled");
    if (thp.empty() || thp.find("[never]") != std::string::npos) return;
    // The arguments as the process got them (NUL-separated).
    const std::string cmdline = read_file("/proc/self/cmdline");
    std::vector<std::string> args;
    for (std::size_t start = 0; start < cmdline.size();) {
        const std::size_t end = cmdline.find('\0', start);
        args.push_back(cmdline.substr(start, end == std::string::npos ? std::string::npos : end - start));
        if (end == std::string::npos) break;
        start = end + 1;
    }
    if (args.empty()) return;
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string added = tunables.empty() ? std::string(kTunable) + "=1" : tunables + ":" + kTunable + "=1";
    ::setenv("GLIBC_TUNABLES", added.c_str(), 1);
    ::execv("/proc/self/exe", argv.data());
    // Still here: the exec failed. Put the environment back and run with 4 KiB pages.
    if (current) ::setenv("GLIBC_TUNABLES", tunables.c_str(), 1);
    else ::unsetenv("GLIBC_TUNABLES");
}

}  // namespace eclat::cli
