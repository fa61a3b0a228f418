#include "render/offscreen_renderer.hpp"

#include <chrono>

#include <epoxy/gl.h>

#include "render/graph/pipeline_parse.hpp"

namespace eclat {

namespace {
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}
}  // namespace

OffscreenRenderer::OffscreenRenderer(const HeadlessOptions& options) {
    auto start = Clock::now();
    context_ = create_headless_context(options);
    context_ms_ = ms_since(start);
}

RenderedImage OffscreenRenderer::render(const Scene& scene, const OffscreenRequest& request) {
    RenderedImage image;
    image.times.context_ms = context_ms_;
    context_->resize(request.size);

    // A batch (eclat snapshot, contact-sheet) renders many scenes with one pipeline: parse it
    // and build its programs once, then only the scene's assets change.
    auto start = Clock::now();
    std::filesystem::path pipeline_file = std::filesystem::absolute(request.pipeline.value_or(scene.pipeline)).lexically_normal();
    auto cached = renderers_.find(pipeline_file.string());
    if (cached == renderers_.end()) {
        PipelineDesc pipeline = load_pipeline(pipeline_file);
        image.times.pipeline_ms = ms_since(start);
        start = Clock::now();
        cached = renderers_.emplace(pipeline_file.string(), std::make_unique<Renderer>(*context_, std::move(pipeline))).first;
        image.times.shaders_ms = ms_since(start);
    }
    Renderer& renderer = *cached->second;

    start = Clock::now();
    renderer.upload(scene);
    glFinish();
    image.times.upload_ms = ms_since(start);

    start = Clock::now();
    renderer.render(scene, request.frame);
    glFinish();
    image.times.draw_ms = ms_since(start);

    start = Clock::now();
    image.size = request.size;
    image.rgba8 = renderer.read_output();
    if (request.want_linear) image.linear_rgba = renderer.read_linear_output();
    image.times.readback_ms = ms_since(start);
    return image;
}

}  // namespace eclat
