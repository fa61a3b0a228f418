#include "render/offscreen_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include <epoxy/gl.h>

#include "core/error.hpp"
#include "graph/pass_graph_parse.hpp"
#include "graph/pass_switches.hpp"

namespace eclat {

namespace {
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }
}  // namespace

OffscreenRenderer::OffscreenRenderer(const HeadlessOptions& options) {
    auto start = Clock::now();
    context_ = create_headless_context(options);
    context_ms_ = ms_since(start);
}

RenderedImage OffscreenRenderer::render(const Scene& scene, const OffscreenRequest& request) {
    if (request.release_cpu_copies)
        throw std::invalid_argument("OffscreenRenderer::render: release_cpu_copies needs a Scene it may change");
    return render_scene(scene, nullptr, request);
}

RenderedImage OffscreenRenderer::render(Scene& scene, const OffscreenRequest& request) {
    return render_scene(scene, request.release_cpu_copies ? &scene : nullptr, request);
}

RenderedImage OffscreenRenderer::render_scene(const Scene& scene, Scene* release, const OffscreenRequest& request) {
    RenderedImage image;
    image.times.context_ms = context_ms_;
    context_->resize(request.size);

    // A batch (eclat snapshot, contact-sheet) renders many scenes with one pipeline: parse it
    // and build its programs once, then only the scene's assets change.
    auto start = Clock::now();
    std::filesystem::path pipeline_file = std::filesystem::absolute(request.pipeline.value_or(scene.pipeline)).lexically_normal();
    std::string key = pipeline_file.string();
    for (const auto& [name, on] : request.pass_enabled) key += "|" + name + (on ? "=on" : "=off");
    auto cached = renderers_.find(key);
    if (cached == renderers_.end()) {
        PassGraph pipeline = load_pass_graph(pipeline_file);
        set_passes_enabled(pipeline, request.pass_enabled);
        image.times.pipeline_ms = ms_since(start);
        start = Clock::now();
        cached = renderers_.emplace(key, std::make_unique<Renderer>(*context_, std::move(pipeline))).first;
        image.times.shaders_ms = ms_since(start);
    }
    Renderer& renderer = *cached->second;

    start = Clock::now();
    std::uint64_t& uploaded = uploaded_ids_[key];
    if (request.scene_id == 0 || request.scene_id != uploaded || release) {
        uploaded = 0;  // a failed upload leaves no scene this id could promise
        if (release) renderer.upload(*release, UploadOptions{.release_cpu_copies = true});
        else renderer.upload(scene);
        glFinish();
        uploaded = release ? 0 : request.scene_id;
    }
    image.times.upload_ms = ms_since(start);
    image.gpu_bytes = renderer.gpu_bytes();

    start = Clock::now();
    renderer.render(scene, request.frame);
    glFinish();
    image.times.draw_ms = ms_since(start);
    for (int f = 1; f < request.frames; ++f) {
        start = Clock::now();
        renderer.render(scene, request.frame);
        glFinish();
        image.frame_ms.push_back(ms_since(start));
    }

    start = Clock::now();
    image.size = request.size;
    image.rgba8 = renderer.read_output();
    if (request.want_linear) image.linear_rgba = renderer.read_linear_output();
    image.times.readback_ms = ms_since(start);
    return image;
}

}  // namespace eclat
