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

    auto start = Clock::now();
    PipelineDesc pipeline = load_pipeline(request.pipeline.value_or(scene.pipeline));
    image.times.pipeline_ms = ms_since(start);

    start = Clock::now();
    Renderer renderer(*context_, std::move(pipeline));
    image.times.shaders_ms = ms_since(start);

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
