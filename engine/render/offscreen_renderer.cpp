#include "render/offscreen_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <future>
#include <stdexcept>
#include <utility>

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
    output_ = std::make_unique<OutputTexture>(*context_, options.size);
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

std::string OffscreenRenderer::cache_key(const std::filesystem::path& pipeline, const std::map<std::string, bool>& pass_enabled,
                                         std::filesystem::path& file) {
    file = std::filesystem::absolute(pipeline).lexically_normal();
    std::string key = file.string();
    for (const auto& [name, on] : pass_enabled) key += "|" + name + (on ? "=on" : "=off");
    return key;
}

Renderer& OffscreenRenderer::renderer_for(const std::filesystem::path& pipeline, const std::map<std::string, bool>& pass_enabled,
                                          PhaseTimes& times) {
    std::filesystem::path file;
    const std::string key = cache_key(pipeline, pass_enabled, file);
    auto cached = renderers_.find(key);
    if (cached == renderers_.end()) {
        auto start = Clock::now();
        PassGraph graph = load_pass_graph(file);
        set_passes_enabled(graph, pass_enabled);
        times.pipeline_ms = ms_since(start);
        start = Clock::now();
        cached = renderers_.emplace(key, std::make_unique<Renderer>(*output_, std::move(graph))).first;
        times.shaders_ms = ms_since(start);
    }
    return *cached->second;
}

bool OffscreenRenderer::prepare(const std::filesystem::path& pipeline, const std::map<std::string, bool>& pass_enabled) {
    try {
        std::filesystem::path file;
        const std::string key = cache_key(pipeline, pass_enabled, file);
        PhaseTimes times;
        if (!renderers_.count(key)) {
            (void)renderer_for(file, pass_enabled, times);
            prepared_times_[key] = times;
        }
        return true;
    } catch (const Error&) {
        return false;  // render() builds it again and reports the error, in its usual order
    }
}

void OffscreenRenderer::upload_while_loading(ImageHandoff& handoff) {
    handoff.accept();
    try {
        handoff.serve([&](const ImageHandoff::Offer& offer) {
            const auto start = Clock::now();
            // GL has its copy of the pixels when this returns (glTextureSubImage2D's contract), so
            // the decode thread waiting on the offer may go on and, later, free them.
            early_.add(*offer.image, offer.srgb, offer.mipmaps, offer.id);
            early_upload_ms_ += ms_since(start);
            ++early_textures_;
            return true;
        });
    } catch (...) {
        handoff.close();
        throw;
    }
}

Scene OffscreenRenderer::load_uploading(const std::function<Scene(const SceneLoadOptions&)>& load, SceneLoadOptions options,
                                        bool free_taken) {
    ImageHandoff handoff(free_taken);
    handoff.accept();  // this thread serves from the start
    options.handoff = &handoff;
    std::future<Scene> loading = std::async(std::launch::async, [&] {
        struct Finish {
            ImageHandoff& handoff;
            ~Finish() { handoff.finish(); }  // loaded or failed: no more images come
        } finish{handoff};
        return load(options);
    });
    try {
        upload_while_loading(handoff);  // closes the handoff if it throws, so the load goes on
    } catch (...) {
        const std::exception_ptr upload_error = std::current_exception();
        (void)loading.get();
        std::rethrow_exception(upload_error);
    }
    return loading.get();
}

RenderedImage OffscreenRenderer::render_scene(const Scene& scene, Scene* release, const OffscreenRequest& request) {
    RenderedImage image;
    image.times.context_ms = context_ms_;
    output_->resize(request.size);

    // A batch (eclat snapshot, contact-sheet) renders many scenes with one pipeline: parse it
    // and build its programs once, then only the scene's assets change. What prepare() built
    // is reported by the first render that uses it.
    std::filesystem::path file;
    const std::string key = cache_key(request.pipeline.value_or(scene.pipeline), request.pass_enabled, file);
    if (auto prepared = prepared_times_.find(key); prepared != prepared_times_.end()) {
        image.times.pipeline_ms = prepared->second.pipeline_ms;
        image.times.shaders_ms = prepared->second.shaders_ms;
        prepared_times_.erase(prepared);
    }
    Renderer& renderer = renderer_for(file, request.pass_enabled, image.times);
    auto start = Clock::now();
    std::uint64_t& uploaded = uploaded_ids_[key];
    if (request.scene_id == 0 || request.scene_id != uploaded || release) {
        uploaded = 0;  // a failed upload leaves no scene this id could promise
        const std::size_t adopted_before = early_.taken();
        if (release) renderer.upload(*release, UploadOptions{.release_cpu_copies = true, .early = &early_});
        else renderer.upload(scene, early_);
        glFinish();
        uploaded = release ? 0 : request.scene_id;
        image.times.early_adopted = static_cast<int>(early_.taken() - adopted_before);
    }
    image.times.upload_ms = ms_since(start);
    image.times.early_upload_ms = std::exchange(early_upload_ms_, 0.0);
    image.times.early_textures = std::exchange(early_textures_, 0);
    early_.clear();  // a scene drawn again from its cache (scene_id) adopted none
    image.gpu_bytes = renderer.gpu_bytes();

    // The linear image lives in the full graph's HDR target, which the direct path never draws.
    FrameSettings frame = request.frame;
    if (request.want_linear) frame.direct_path = false;
    start = Clock::now();
    renderer.render(scene, frame);
    glFinish();
    image.times.draw_ms = ms_since(start);
    for (int f = 1; f < request.frames; ++f) {
        start = Clock::now();
        renderer.render(scene, frame);
        glFinish();
        image.frame_ms.push_back(ms_since(start));
    }

    start = Clock::now();
    image.size = request.size;
    image.rgba8 = renderer.read_output();
    image.direct = renderer.last_frame_direct();
    if (request.want_linear) image.linear_rgba = renderer.read_linear_output();
    image.times.readback_ms = ms_since(start);
    return image;
}

}  // namespace eclat
