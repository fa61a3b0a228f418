#include "screenshot_signal.hpp"

#include <csignal>

namespace eclat::cli {

namespace {
volatile std::sig_atomic_t g_requests = 0;
extern "C" void on_screenshot_signal(int) { g_requests = 1; }
}  // namespace

ScreenshotOnSignal::ScreenshotOnSignal(std::filesystem::path file) : file_(std::move(file)) {
    g_requests = 0;
    std::signal(SIGUSR1, on_screenshot_signal);
}

ScreenshotOnSignal::~ScreenshotOnSignal() { std::signal(SIGUSR1, SIG_DFL); }

bool ScreenshotOnSignal::requested() {
    if (!g_requests) return false;
    g_requests = 0;
    return true;
}

}  // namespace eclat::cli
