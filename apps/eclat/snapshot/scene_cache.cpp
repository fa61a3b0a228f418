#include "snapshot/scene_cache.hpp"

#include <algorithm>

#include "scene/gltf_scene.hpp"

namespace eclat::cli {

std::size_t scene_bytes(const Scene& scene) {
    std::size_t bytes = 0;
    for (const auto& image : scene.images) {
        bytes += image.pixels.size();
        for (const auto& level : image.mips) bytes += level.pixels.size();  // chains built with the load
    }
    for (const auto& m : scene.meshes)
        bytes += m.positions.size() * sizeof(m.positions[0]) + m.normals.size() * sizeof(m.normals[0]) +
                 m.tangents.size() * sizeof(m.tangents[0]) + m.uv0.size() * sizeof(m.uv0[0]) + m.uv1.size() * sizeof(m.uv1[0]) +
                 m.colors.size() * sizeof(m.colors[0]) + m.indices.size() * sizeof(m.indices[0]);
    return bytes;
}

namespace {
std::filesystem::path normalised(const std::filesystem::path& file) {
    std::error_code ec;
    return std::filesystem::absolute(file, ec).lexically_normal();
}

std::string cache_key(const std::filesystem::path& absolute, const std::string& variant) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(absolute, ec);
    const auto mtime = std::filesystem::last_write_time(absolute, ec).time_since_epoch().count();
    return absolute.string() + "|" + std::to_string(ec ? 0 : size) + "|" + std::to_string(ec ? 0 : mtime) + "|" + variant;
}
}  // namespace

bool SceneCache::contains(const std::filesystem::path& file, const std::string& variant) const {
    const std::string key = cache_key(normalised(file), variant);
    return std::any_of(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.key == key; });
}

bool SceneCache::contains_file(const std::filesystem::path& file) const {
    const std::filesystem::path absolute = normalised(file);
    return std::any_of(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.file == absolute; });
}

const SceneCache::Entry& SceneCache::get(const std::filesystem::path& file, const std::string& variant,
                                         const std::function<void(Scene&)>& prepare, const std::function<Scene()>& load) {
    const std::filesystem::path absolute = normalised(file);
    const std::string key = cache_key(absolute, variant);
    for (auto it = entries_.begin(); it != entries_.end(); ++it)
        if (it->key == key) {
            ++hits_;
            entries_.splice(entries_.begin(), entries_, it);
            return entries_.front();
        }
    ++misses_;
    auto scene = std::make_shared<Scene>(load ? load() : load_any_scene(file, load_options_for_upload()));
    prepare(*scene);
    Entry entry{key, absolute, next_id_++, scene_bytes(*scene), std::move(scene)};
    // Make room first; an entry larger than the whole bound is still returned (and evicted by
    // the next miss), so one huge file never fails a case.
    while (!entries_.empty() && bytes_ + entry.bytes > max_bytes_) {
        bytes_ -= entries_.back().bytes;
        entries_.pop_back();
    }
    bytes_ += entry.bytes;
    entries_.push_front(std::move(entry));
    return entries_.front();
}

void SceneCache::release(const std::filesystem::path& file) {
    const std::filesystem::path absolute = normalised(file);
    std::erase_if(entries_, [&](const Entry& e) {
        if (e.file != absolute) return false;
        bytes_ -= e.bytes;
        return true;
    });
}

}  // namespace eclat::cli
