#include "snapshot/scene_prefetch.hpp"

#include <chrono>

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
    // The path as the case names it: load errors then read as they do without the prefetch.
    loading_ = std::async(std::launch::async, [file] { return load_any_scene(file, load_options_for_upload()); });
}

std::optional<Scene> ScenePrefetch::take(const std::filesystem::path& file) {
    if (!stamp_) return std::nullopt;
    const Stamp s = stamp(file);
    if (stamp_->file != s.file) return std::nullopt;
    if (!(*stamp_ == s)) {  // edited since: the load may have read either version
        drop();
        return std::nullopt;
    }
    stamp_.reset();
    ++taken_;
    return loading_.get();  // rethrows the load's error for this case
}

}  // namespace eclat::cli
