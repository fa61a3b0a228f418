#pragma once
// Live reload in `eclat view`: watches every file the scene and its pipeline came from, reloads
// what changed (LiveScene), and shows a failed reload on stderr, in the window title and as a
// line over the bottom of the image while the last good image stays on screen.
#include <memory>
#include <string>

#include "live_scene.hpp"
#include "platform/file_watcher.hpp"
#include "platform/window.hpp"
#include "render/text_overlay.hpp"

namespace eclat::cli {

class ViewReload {
public:
    // With `watch` false (--no-watch) nothing is watched and poll() never reloads.
    ViewReload(LiveScene& live, Window& window, std::string title, bool watch);

    // Reloads what changed on disk since the last call. True when the scene was replaced, so
    // the caller can restart an orbit the user has not moved from the new file's camera.
    bool poll();
    // Draws a frame; a failed first frame after a reload is reported like a failed reload. True
    // when that brought the scene before the reload back (what referred to the reloaded scene,
    // such as the view's animation, must be made again for live.scene()).
    bool render();
    // The error line over the image, while the last reload has failed.
    void draw_overlay() const { overlay_.draw(window_.output()); }

private:
    void report(const ReloadResult& result);
    void watch_dependencies(const std::string& extra_file);

    LiveScene& live_;
    Window& window_;
    std::string title_;
    std::unique_ptr<FileWatcher> watcher_;
    TextOverlay overlay_;
    bool failing_ = false;
};

}  // namespace eclat::cli
