#pragma once
// `eclat view --screenshot-on-signal FILE`: each SIGUSR1 saves the next frame to FILE (atomically,
// then "eclat view: saved FILE" on stderr), so a script or test can read what the window shows
// while the view keeps running.
#include <filesystem>

namespace eclat::cli {

class ScreenshotOnSignal {
public:
    // Installs the SIGUSR1 handler (for the process: one trigger at a time).
    explicit ScreenshotOnSignal(std::filesystem::path file);
    ~ScreenshotOnSignal();
    ScreenshotOnSignal(const ScreenshotOnSignal&) = delete;
    ScreenshotOnSignal& operator=(const ScreenshotOnSignal&) = delete;

    // True once per signal received since the last call.
    bool requested();
    const std::filesystem::path& file() const { return file_; }

private:
    std::filesystem::path file_;
};

}  // namespace eclat::cli
