#include "platform/file_watcher.hpp"

#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace eclat {

namespace fs = std::filesystem;

namespace {
// A save shows up as one of these on the file's name in its directory: written in place
// (CLOSE_WRITE), renamed over (MOVED_TO), created (CREATE: symlinks and empty files get no
// CLOSE_WRITE), or taken away (DELETE, MOVED_FROM: the reload then reports the missing file).
constexpr std::uint32_t kMask = IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE | IN_DELETE | IN_MOVED_FROM;

fs::path normal_absolute(const fs::path& p) {
    std::error_code ec;
    fs::path a = fs::absolute(p, ec);
    return (ec ? p : a).lexically_normal();
}
}  // namespace

FileWatcher::FileWatcher(std::chrono::milliseconds debounce) : debounce_(debounce) {
    fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (fd_ < 0) throw Error(std::string("cannot watch files (inotify_init1): ") + std::strerror(errno));
}

FileWatcher::~FileWatcher() {
    if (fd_ >= 0) ::close(fd_);
}

void FileWatcher::watch(const std::vector<fs::path>& files) {
    files_.clear();
    changed_.clear();
    unwatched_.clear();
    std::set<fs::path> wanted;
    for (const fs::path& f : files) {
        if (f.empty()) continue;
        fs::path p = normal_absolute(f);
        files_.insert(p);
        wanted.insert(p.parent_path());
    }
    // Drop watches of directories no file needs any more.
    for (auto it = directories_.begin(); it != directories_.end();) {
        if (wanted.count(it->second)) {
            wanted.erase(it->second);
            ++it;
        } else {
            inotify_rm_watch(fd_, it->first);
            it = directories_.erase(it);
        }
    }
    for (const fs::path& dir : wanted) {
        int wd = inotify_add_watch(fd_, dir.c_str(), kMask);
        if (wd < 0) {
            for (const fs::path& f : files_)
                if (f.parent_path() == dir) unwatched_.push_back(f);
            continue;
        }
        directories_[wd] = dir;
    }
}

void FileWatcher::read_events() {
    alignas(inotify_event) char buffer[16 * 1024];
    for (;;) {
        ssize_t n = ::read(fd_, buffer, sizeof buffer);
        if (n <= 0) return;  // EAGAIN: drained
        for (char* p = buffer; p < buffer + n;) {
            const auto* event = reinterpret_cast<const inotify_event*>(p);
            p += sizeof(inotify_event) + event->len;
            if (event->mask & IN_Q_OVERFLOW) {
                // Events were lost: any file may have changed.
                changed_.insert(files_.begin(), files_.end());
                last_event_ = Clock::now();
                continue;
            }
            auto dir = directories_.find(event->wd);
            if (dir == directories_.end() || event->len == 0) continue;
            fs::path file = dir->second / event->name;
            if (!files_.count(file)) continue;  // another file in the same directory
            changed_.insert(file);
            last_event_ = Clock::now();
        }
    }
}

std::vector<fs::path> FileWatcher::take_if_quiet(Clock::time_point now) {
    if (changed_.empty() || now - last_event_ < debounce_) return {};
    std::vector<fs::path> out(changed_.begin(), changed_.end());
    changed_.clear();
    return out;
}

std::vector<fs::path> FileWatcher::poll() {
    read_events();
    return take_if_quiet(Clock::now());
}

std::vector<fs::path> FileWatcher::wait(std::chrono::milliseconds timeout) {
    const Clock::time_point deadline = Clock::now() + timeout;
    for (;;) {
        std::vector<fs::path> out = poll();
        if (!out.empty()) return out;
        Clock::time_point now = Clock::now();
        if (now >= deadline) return {};  // a burst still going on is reported by a later call
        // Sleep until the next event, the end of the current burst's quiet interval, or the deadline.
        Clock::time_point wake = changed_.empty() ? deadline : std::min(deadline, last_event_ + debounce_);
        auto ms = std::chrono::ceil<std::chrono::milliseconds>(std::max(wake - now, Clock::duration::zero())).count();
        pollfd pfd{fd_, POLLIN, 0};
        ::poll(&pfd, 1, static_cast<int>(ms));
    }
}

}  // namespace eclat
