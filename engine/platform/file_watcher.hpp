#pragma once
// Tells which of a set of files changed on disk (Linux inotify). It watches the files'
// directories, not the files: editors that save by writing a temporary and renaming it over the
// original (vim, sed -i, most IDEs) replace the inode, and a watch on the old inode would go
// quiet after the first save. A burst of events (truncate + write + close, or delete + rename)
// is reported once, after the directory has been quiet for the debounce interval.
#include <chrono>
#include <filesystem>
#include <map>
#include <set>
#include <vector>

namespace eclat {

class FileWatcher {
public:
    using Clock = std::chrono::steady_clock;

    // Throws Error if inotify is unavailable (no Linux, or the per-user instance limit).
    explicit FileWatcher(std::chrono::milliseconds debounce = std::chrono::milliseconds(15));
    ~FileWatcher();
    FileWatcher(const FileWatcher&) = delete;
    FileWatcher& operator=(const FileWatcher&) = delete;

    // Replaces the watched set. Paths are made absolute and normal; a file that does not exist
    // (yet) is still watched, through its directory, so creating it counts as a change. A
    // directory that cannot be watched (missing, no permission) is skipped: its files report
    // nothing, which the caller learns from unwatched().
    void watch(const std::vector<std::filesystem::path>& files);
    const std::set<std::filesystem::path>& files() const { return files_; }
    // Files whose directory could not be watched at the last watch().
    const std::vector<std::filesystem::path>& unwatched() const { return unwatched_; }

    // Reads pending events without blocking. Returns the watched files that changed, sorted,
    // once no event has arrived for the debounce interval; an empty vector while nothing has
    // changed or a burst is still going on.
    std::vector<std::filesystem::path> poll();
    // Like poll(), but blocks up to `timeout` for a burst to start and go quiet; a burst still
    // going on at the timeout stays pending for the next call.
    std::vector<std::filesystem::path> wait(std::chrono::milliseconds timeout);

    // The inotify descriptor, readable when events are pending (for a caller's own poll loop).
    int descriptor() const { return fd_; }

private:
    void read_events();
    std::vector<std::filesystem::path> take_if_quiet(Clock::time_point now);

    int fd_ = -1;
    std::chrono::milliseconds debounce_;
    std::set<std::filesystem::path> files_;
    std::map<int, std::filesystem::path> directories_;  // watch descriptor → directory
    std::vector<std::filesystem::path> unwatched_;
    std::set<std::filesystem::path> changed_;  // of files_, since the last report
    Clock::time_point last_event_{};
};

}  // namespace eclat
