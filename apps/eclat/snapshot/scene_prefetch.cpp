#include "snapshot/scene_prefetch.hpp"

#include <chrono>
#include <exception>

#include "scene/gltf_scene.hpp"

namespace eclat::cli {

ScenePrefetch::~ScenePrefetch() { drop(); }

ScenePrefetch::Stamp ScenePrefetch::stamp(const std::filesystem::path& file) {
    std::error_code ec;
    Stamp s;
    s.file = std::filesystem::absolute(file, ec).lexically_normal();
    const auto size = std::filesystem::file_size(s.file, ec);
    s.size = ec ? 0 : size;
    const auto mtime = std::filesystem::last_write_time(s.file, ec);
    s.mtime = ec ? 0 : static_cast<long long>(mtime.time_since_epoch().count());
    return s;
}

void ScenePrefetch::drop() {
    if (loading_.valid()) {
        try {
            (void)loading_.get();
        } catch (...) {
            // A hint's failed load: the case that draws the file loads it again and reports it.
        }
    }
    handoff_.reset();
    stamp_.reset();
}

bool ScenePrefetch::holds(const std::filesystem::path& file) const { return stamp_ && stamp_->file == stamp(file).file; }

void ScenePrefetch::start(const std::filesystem::path& file) {
    const Stamp s = stamp(file);
    if (stamp_ && *stamp_ == s) return;
    if (stamp_ && loading_.valid() && loading_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
    drop();
    stamp_ = s;
    ++started_;
    // Offers wait only once a case serves it (ImageHandoff::accept); until then every image goes
    // into the scene as without it. The cache may draw the scene again: its copies stay.
    handoff_ = std::make_unique<ImageHandoff>(/*free_taken=*/false);
    ImageHandoff* handoff = handoff_.get();
    // The path as the case names it: load errors then read as they do without the prefetch.
    loading_ = std::async(std::launch::async, [file, handoff] {
        struct Finish {
            ImageHandoff& handoff;
            ~Finish() { handoff.finish(); }  // loaded or failed: no more images come
        } finish{*handoff};
        SceneLoadOptions options = load_options_for_upload();
        options.handoff = handoff;
        return load_any_scene(file, options);
    });
}

std::optional<Scene> ScenePrefetch::take(const std::filesystem::path& file, const std::function<void(ImageHandoff&)>& serve) {
    if (!stamp_) return std::nullopt;
    const Stamp s = stamp(file);
    if (stamp_->file != s.file) return std::nullopt;
    if (!(*stamp_ == s)) {  // edited since: the load may have read either version
        drop();
        return std::nullopt;
    }
    stamp_.reset();
    ++taken_;
    const std::unique_ptr<ImageHandoff> handoff = std::move(handoff_);  // freed once the load ended
    std::exception_ptr serve_error;
    if (serve && loading_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
        try {
            serve(*handoff);  // returns when the load finished (or it closed the handoff, throwing)
        } catch (...) {
            handoff->close();  // images still on offer go back to their decode threads untaken
            serve_error = std::current_exception();
        }
    }
    Scene scene = loading_.get();  // rethrows the load's error for this case
    if (serve_error) std::rethrow_exception(serve_error);
    return scene;
}

}  // namespace eclat::cli
