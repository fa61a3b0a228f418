// Test-only LD_PRELOAD library (never linked into eclat): a process that opens a file whose path
// contains "crash-segv" dies of SIGSEGV, "crash-abort" of SIGABRT, right there. cli.snapshot_crash
// preloads it so that a snapshot worker drawing such a case crashes deterministically, as a
// driver crash would, while the product carries no crash switch of its own. The default
// disposition is restored first so that no handler (ASan's SEGV handler among them) turns the
// death into an exit status. Every other open goes through to libc unchanged.
#include <dlfcn.h>
#include <fcntl.h>

#include <csignal>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {
void crash_if_marked(const char* path) {
    if (!path) return;
    int sig = 0;
    if (std::strstr(path, "crash-segv")) sig = SIGSEGV;
    if (std::strstr(path, "crash-abort")) sig = SIGABRT;
    if (!sig) return;
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    std::_Exit(99);  // unreachable: the default action of both signals ends the process
}

template <typename Fn>
Fn next(const char* name) {
    return reinterpret_cast<Fn>(dlsym(RTLD_NEXT, name));
}

mode_t mode_of(int flags, va_list args) { return (flags & (O_CREAT | O_TMPFILE)) ? static_cast<mode_t>(va_arg(args, int)) : 0; }
}  // namespace

extern "C" {
// NOLINTBEGIN: these names and signatures are libc's.
FILE* fopen(const char* path, const char* mode) {
    crash_if_marked(path);
    return next<FILE* (*)(const char*, const char*)>("fopen")(path, mode);
}
FILE* fopen64(const char* path, const char* mode) {
    crash_if_marked(path);
    return next<FILE* (*)(const char*, const char*)>("fopen64")(path, mode);
}
int open(const char* path, int flags, ...) {
    crash_if_marked(path);
    va_list args;
    va_start(args, flags);
    const mode_t mode = mode_of(flags, args);
    va_end(args);
    return next<int (*)(const char*, int, ...)>("open")(path, flags, mode);
}
int open64(const char* path, int flags, ...) {
    crash_if_marked(path);
    va_list args;
    va_start(args, flags);
    const mode_t mode = mode_of(flags, args);
    va_end(args);
    return next<int (*)(const char*, int, ...)>("open64")(path, flags, mode);
}
int openat(int dir, const char* path, int flags, ...) {
    crash_if_marked(path);
    va_list args;
    va_start(args, flags);
    const mode_t mode = mode_of(flags, args);
    va_end(args);
    return next<int (*)(int, const char*, int, ...)>("openat")(dir, path, flags, mode);
}
// NOLINTEND
}
