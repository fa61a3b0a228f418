#include "live_scene.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

#include "core/error.hpp"
#include "graph/pass_graph_parse.hpp"
#include "graph/pass_switches.hpp"
#include "render/pipeline_dependencies.hpp"
#include "scene/gltf_scene.hpp"

namespace eclat::cli {

namespace fs = std::filesystem;

namespace {
fs::path normal_absolute(const fs::path& p) {
    std::error_code ec;
    fs::path a = fs::absolute(p, ec);
    return (ec ? p : a).lexically_normal();
}

bool touches(const std::vector<fs::path>& changed, const std::vector<fs::path>& files) {
    for (const fs::path& c : changed) {
        fs::path a = normal_absolute(c);
        if (std::find(files.begin(), files.end(), a) != files.end()) return true;
    }
    return false;
}

ReloadResult failure(ReloadResult r, const Error& e) {
    r.ok = false;
    r.error = e.what();
    r.error_file = e.where().file;
    return r;
}
}  // namespace

LiveScene::LiveScene(GraphicsContext& context, LiveSceneOptions options) : context_(context), options_(std::move(options)) {
    if (!options_.load) options_.load = [](const fs::path& file) { return load_any_scene(file); };
    scene_ = std::make_unique<Scene>(options_.load(options_.scene_file));
    settings_ = options_.prepare(*scene_);
    pipeline_path_ = pipeline_path_for(*scene_);
    renderer_ = build_renderer(pipeline_path_);
    pipeline_files_ = pipeline_dependencies(renderer_->graph());
    upload();
}

void LiveScene::upload() {
    UploadOptions upload;
    upload.release_cpu_copies = options_.release_cpu_copies;
    renderer_->upload(*scene_, upload);
}

LiveScene::~LiveScene() = default;

fs::path LiveScene::pipeline_path_for(const Scene& scene) const {
    return normal_absolute(options_.pipeline.value_or(scene.pipeline));
}

std::unique_ptr<Renderer> LiveScene::build_renderer(const fs::path& pipeline) const {
    PassGraph graph = load_pass_graph(pipeline);
    set_passes_enabled(graph, options_.pass_enabled);
    if (options_.adapt_graph) graph = options_.adapt_graph(std::move(graph));
    return std::make_unique<Renderer>(context_, std::move(graph));
}

std::vector<fs::path> LiveScene::dependencies() const {
    std::vector<fs::path> all = scene_->dependencies;
    all.insert(all.end(), pipeline_files_.begin(), pipeline_files_.end());
    return all;
}

ReloadResult LiveScene::reload(const std::vector<fs::path>& changed) {
    auto start = std::chrono::steady_clock::now();
    ReloadResult r;
    r.pipeline = rebuild_renderer_ || touches(changed, pipeline_files_);
    // Anything else that changed is one of the scene's files (or an error's file being fixed).
    r.scene = !r.pipeline || touches(changed, scene_->dependencies);
    std::unique_ptr<Scene> scene;
    FrameSettings settings = settings_;
    std::unique_ptr<Renderer> renderer;
    try {
        if (r.scene) {
            scene = std::make_unique<Scene>(options_.load(options_.scene_file));
            settings = options_.prepare(*scene);
        }
        fs::path pipeline = pipeline_path_for(scene ? *scene : *scene_);
        if (r.pipeline || pipeline != pipeline_path_) {
            r.pipeline = true;
            renderer = build_renderer(pipeline);
        }
        // The drawing state changes only past this point; what it replaces waits in previous_
        // until a frame has drawn with the new state.
        const bool new_scene = scene != nullptr, new_renderer = renderer != nullptr;
        Previous before;
        before.settings = settings_;
        if (scene) {
            before.scene = std::move(scene_);
            scene_ = std::move(scene);
            ++scene_version_;
        }
        settings_ = settings;
        if (renderer) {
            before.renderer = std::move(renderer_);
            before.pipeline_files = std::move(pipeline_files_);
            before.pipeline_path = std::move(pipeline_path_);
            renderer_ = std::move(renderer);
            pipeline_files_ = pipeline_dependencies(renderer_->graph());
            pipeline_path_ = pipeline;
        }
        if (new_scene && !new_renderer) {
            // The renderer stays and draws the new scene; the old upload waits beside it.
            before.upload = std::make_unique<GpuScene>();
            renderer_->swap_upload(*before.upload);
        } else if (!new_scene) {
            // Only the pass graph changed: the scene on the GPU is the same, and its CPU copies
            // may be gone (release_cpu_copies), so the new renderer takes the old one's upload.
            GpuScene handed;
            before.renderer->swap_upload(handed);
            renderer_->swap_upload(handed);
            before.upload_handed_over = true;
        }
        previous_ = std::move(before);
        try {
            if (new_scene) upload();
        } catch (const Error&) {
            restore_previous();
            throw;
        }
    } catch (const Error& e) {
        r = failure(r, e);
    }
    r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return r;
}

ReloadResult LiveScene::choose_pipeline(std::optional<fs::path> pipeline, std::map<std::string, bool> pass_enabled) {
    std::optional<fs::path> old_pipeline = std::exchange(options_.pipeline, std::move(pipeline));
    std::map<std::string, bool> old_passes = std::exchange(options_.pass_enabled, std::move(pass_enabled));
    rebuild_renderer_ = true;
    ReloadResult r = reload({});
    rebuild_renderer_ = false;
    if (!r.ok) {  // the choice that failed is not kept: the next scene reload must not retry it
        options_.pipeline = std::move(old_pipeline);
        options_.pass_enabled = std::move(old_passes);
    }
    return r;
}

void LiveScene::restore_previous() {
    Previous p = std::move(*previous_);
    previous_.reset();
    if (p.scene) {
        scene_ = std::move(p.scene);
        ++scene_version_;
    }
    settings_ = p.settings;
    // Each way back takes the upload of the scene before, never its CPU copies, which
    // release_cpu_copies may have freed.
    if (p.upload) renderer_->swap_upload(*p.upload);  // the kept renderer, its old upload again
    if (p.renderer) {
        // The earlier renderer holds the earlier scene's upload, or gets it back.
        if (p.upload_handed_over) {
            GpuScene handed;
            renderer_->swap_upload(handed);
            p.renderer->swap_upload(handed);
        }
        renderer_ = std::move(p.renderer);
        pipeline_files_ = std::move(p.pipeline_files);
        pipeline_path_ = std::move(p.pipeline_path);
    }
}

std::optional<ReloadResult> LiveScene::render() {
    try {
        renderer_->render(*scene_, settings_);
        previous_.reset();
        return std::nullopt;
    } catch (const Error& e) {
        if (!previous_) throw;
        ReloadResult r = failure({}, e);
        restore_previous();
        renderer_->render(*scene_, settings_);
        return r;
    }
}

}  // namespace eclat::cli
