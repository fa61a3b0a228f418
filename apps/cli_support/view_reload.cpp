#include "view_reload.hpp"

#include <cstdio>

#include "assets/text_image.hpp"

namespace eclat::cli {

ViewReload::ViewReload(LiveScene& live, Window& window, std::string title, bool watch)
    : live_(live), window_(window), title_(std::move(title)) {
    if (!watch) return;
    watcher_ = std::make_unique<FileWatcher>();
    watch_dependencies({});
    std::fprintf(stderr, "eclat view: watching %zu files for changes (--no-watch turns this off)\n", watcher_->files().size());
}

void ViewReload::watch_dependencies(const std::string& extra_file) {
    std::vector<std::filesystem::path> files = live_.dependencies();
    // A failed reload may name a file the last good state did not read (a new include, a
    // missing texture): watch it too, so creating or fixing it reloads.
    if (!extra_file.empty()) files.emplace_back(extra_file);
    watcher_->watch(files);
    for (const auto& f : watcher_->unwatched()) std::fprintf(stderr, "eclat view: cannot watch %s\n", f.c_str());
}

bool ViewReload::poll() {
    if (!watcher_) return false;
    std::vector<std::filesystem::path> changed = watcher_->poll();
    if (changed.empty()) return false;
    ReloadResult result = live_.reload(changed);
    report(result);
    watch_dependencies(result.error_file);
    return result.ok && result.scene;
}

bool ViewReload::render() {
    const std::uint64_t drawn = live_.scene_version();
    if (std::optional<ReloadResult> failed = live_.render()) {
        report(*failed);
        if (watcher_) watch_dependencies(failed->error_file);
    }
    return live_.scene_version() != drawn;
}

void ViewReload::report(const ReloadResult& r) {
    if (r.ok) {
        const char* what = r.scene && r.pipeline ? "scene and pipeline" : r.pipeline ? "pipeline" : "scene";
        std::fprintf(stderr, "eclat view: reloaded %s (%.1f ms)\n", what, r.ms);
        if (failing_) {
            window_.set_title(title_);
            overlay_.clear();
            failing_ = false;
        }
        return;
    }
    std::fprintf(stderr, "eclat: error: %s\n", r.error.c_str());
    std::fprintf(stderr, "eclat view: keeping the last good image until the error is fixed\n");
    std::fflush(stderr);
    // A shader log runs over several lines; the title and the overlay have one.
    std::string line = r.error;
    for (std::size_t at; (at = line.find('\n')) != std::string::npos;) line.replace(at, 1, " | ");
    window_.set_title(title_ + " — error: " + line);
    overlay_.set(render_text_band(line, window_.output().size.x).image);
    failing_ = true;
}

}  // namespace eclat::cli
