#include "snapshot/progress.hpp"

#include <unistd.h>

namespace eclat::cli {

Progress::Progress(std::FILE* stream, std::size_t total)
    : stream_(stream), tty_(::isatty(::fileno(stream)) != 0), total_(total) {}

void Progress::report(const CaseResult& r) {
    ++count_;
    const std::string status = status_name(r.status);
    if (!tty_) {
        std::fprintf(stream_, "%s %s (%.0f ms): %s\n", status.c_str(), r.name.c_str(), r.ms, r.message.c_str());
        std::fflush(stream_);
        return;
    }
    std::fprintf(stream_, "\r\033[K");
    if (r.status != CaseStatus::pass) std::fprintf(stream_, "%s %s: %s\n", status.c_str(), r.name.c_str(), r.message.c_str());
    std::fprintf(stream_, "[%zu/%zu] %s %.0f ms", count_, total_, r.name.c_str(), r.ms);
    std::fflush(stream_);
}

void Progress::done() {
    if (tty_ && count_ > 0) std::fprintf(stream_, "\r\033[K");
    std::fflush(stream_);
}

}  // namespace eclat::cli
