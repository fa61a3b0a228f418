#include "snapshot/case_runner.hpp"

#include <chrono>

#include "assets/image.hpp"
#include "core/error.hpp"
#include "core/file_io.hpp"
#include "scene/gltf_scene.hpp"
#include "scene/scene_loader.hpp"

namespace eclat::cli {

namespace {
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

// What the case options change in the loaded scene (apply_scene_options): cached scenes are
// shared only between cases that agree on it. An option that edits the scene adds itself here.
std::string scene_variant(const CaseOptions& o) {
    return std::string(o.frame.shadows ? "shadows" : "") + "|camera=" + o.camera.camera + "|clip=" + o.animation.clip +
           "|time=" + o.animation.time;
}

void save_png(const std::filesystem::path& path, const RenderedCase& r) {
    std::filesystem::create_directories(path.parent_path());
    save_image_rgba8(path, r.size.x, r.size.y, r.rgba8);
}
}  // namespace

CaseRunner::CaseRunner(const RunSettings& settings) : settings_(settings), cache_(settings.cache_bytes) {}

RenderedCase CaseRunner::render(const SnapshotCase& c, bool last_of_subject, const std::filesystem::path& next_subject) {
    auto start = Clock::now();
    RenderedCase out;
    out.result.name = c.name;
    out.result.subject = c.subject.string();
    out.result.golden = (settings_.goldens / (c.name + ".png")).string();
    try {
        out.tolerance = settings_.tolerances.for_case(c.name, c.options);
        OffscreenRequest request;
        request.size = parse_size(c.options.size);
        apply_pipeline_options(c.options.pipeline, request);
        const std::string variant = scene_variant(c.options);
        const bool hit = cache_.contains(c.subject, variant);
        // A scene to load starts now, so the context and the programs below come up while its
        // images decode (as `eclat render` does); a prefetch already under way is kept.
        if (settings_.prefetch && !hit) prefetch_.start(c.subject);
        const bool first = !renderer_;
        try {
            if (first) renderer_.emplace();
            if (settings_.prefetch && !hit) {
                // The programs too, where the pass graph is known before the scene is.
                const std::string ext = lowercase_extension(c.subject);
                if (request.pipeline) renderer_->prepare(*request.pipeline, request.pass_enabled);
                else if (ext == ".gltf" || ext == ".glb") renderer_->prepare(default_pipeline_path(), request.pass_enabled);
            }
        } catch (...) {
            // A scene error is the one to report (it names the user's file): take it first.
            if (prefetch_.holds(c.subject)) (void)prefetch_.take(c.subject);
            throw;
        }
        // The load, the wait for its prefetch, or the cache hit.
        auto load_start = Clock::now();
        auto prepare = [&](Scene& scene) {
            apply_scene_options(c.options.frame, scene);
            apply_animation_options(c.options.animation, scene);
            apply_camera_options(c.options.camera, scene);
        };
        auto load = [&]() -> Scene {
            // A load still running: this thread uploads its images as they decode meanwhile
            // (the first case's context and programs are up by now), and the render adopts them.
            // Only for a scene the cache keeps (its CPU copies stay anyway): one drawn once frees
            // each image as its upload comes, which keeps its CPU and GPU copies from being held
            // together; taken early, they were (peak RSS of one DamagedHelmet case 228 → 250-293
            // MiB, bench/README.md "Session 11").
            auto serve = [&](ImageHandoff& handoff) { renderer_->upload_while_loading(handoff); };
            const bool drawn_once = last_of_subject && !hit;
            if (settings_.prefetch)
                if (std::optional<Scene> ahead = drawn_once ? prefetch_.take(c.subject) : prefetch_.take(c.subject, serve)) {
                    out.result.prefetched = true;
                    return std::move(*ahead);
                }
            return load_any_scene(c.subject, load_options_for_upload());
        };
        // A scene no later case draws (its subject's last case, not cached) bypasses the cache
        // and frees its pixels and mesh arrays as they reach the GPU, as `eclat render` does:
        // the CPU and GPU copies of a scene are then never held at once (issue 15 item 5).
        std::shared_ptr<const Scene> cached;
        std::unique_ptr<Scene> once;
        if (last_of_subject && !hit) {
            once = std::make_unique<Scene>(load());
            prepare(*once);
            request.release_cpu_copies = true;
        } else {
            const SceneCache::Entry& entry = cache_.get(c.subject, variant, prepare, load);
            cached = entry.scene;
            request.scene_id = entry.id;
        }
        const Scene& scene = once ? *once : *cached;
        out.result.phases.load_ms = ms_since(load_start);
        // The next file decodes while this case uploads and draws (and the cases after it that
        // draw this file from the cache).
        if (settings_.prefetch && !next_subject.empty() && next_subject != c.subject && !cache_.contains_file(next_subject))
            prefetch_.start(next_subject);
        request.frame = frame_settings(c.options.frame, scene);
        apply_display_options(c.options.display, request.frame);
        RenderedImage image = once ? renderer_->render(*once, request) : renderer_->render(scene, request);
        out.result.phases.upload_ms = image.times.upload_ms;
        out.result.phases.draw_ms = image.times.draw_ms;
        out.result.phases.readback_ms = image.times.readback_ms;
        out.result.phases.early_textures = image.times.early_adopted;
        // The context (first case of a worker) and the pass graph's programs (first case of a graph).
        out.result.phases.setup_ms = (first ? image.times.context_ms : 0.0) + image.times.pipeline_ms + image.times.shaders_ms;
        out.size = image.size;
        out.rgba8 = std::move(image.rgba8);
        out.rendered = true;
    } catch (const std::exception& e) {
        out.result.status = CaseStatus::error;
        out.result.message = e.what();
    }
    out.render_ms = ms_since(start);
    out.result.ms = out.render_ms;
    return out;
}

CaseResult CaseRunner::finish(RenderedCase r) const {
    auto start = Clock::now();
    CaseResult& result = r.result;
    if (!r.rendered) return result;
    const std::filesystem::path golden = result.golden;
    const std::filesystem::path render_path = settings_.out / (result.name + ".png");
    const std::filesystem::path diff_path = settings_.out / (result.name + ".diff.png");
    try {
        std::error_code ec;
        std::filesystem::remove(diff_path, ec);  // a diff from an earlier run would describe another render
        const bool has_golden = std::filesystem::exists(golden, ec);
        const UpdateMode update = settings_.update;
        if (update == UpdateMode::all || (!has_golden && update != UpdateMode::none)) {
            save_png(golden, r);
            result.status = CaseStatus::updated;
            result.message = (has_golden ? "golden rewritten: " : "new golden written: ") + golden.string();
        } else if (!has_golden) {
            save_png(render_path, r);
            result.status = CaseStatus::new_golden;
            result.render = render_path.string();
            result.message = "no golden at " + golden.string() + " (review " + render_path.string() +
                             ", then run with --update=new)";
        } else {
            std::filesystem::create_directories(diff_path.parent_path());
            CompareResult cmp = compare_rgba8(r.rgba8, r.size.x, r.size.y, golden, r.tolerance, diff_path);
            result.metric = metric_name(r.tolerance.metric);
            result.failing_pixels = cmp.failing_pixels;
            result.total_pixels = cmp.total_pixels;
            result.max_error = cmp.max_error;
            result.mean_error = cmp.mean_error;
            result.threshold = r.tolerance.threshold;
            result.max_failing_fraction = r.tolerance.max_failing_fraction;
            result.message = cmp.size_mismatch ? "image sizes differ: the render is " + std::to_string(r.size.x) + "x" +
                                                     std::to_string(r.size.y) + ", the golden is not"
                                               : cmp.summary();
            if (cmp.passed) {
                result.status = CaseStatus::pass;
            } else if (update == UpdateMode::failed) {
                save_png(golden, r);
                result.status = CaseStatus::updated;
                result.message = "golden rewritten (it failed: " + result.message + ")";
                std::filesystem::remove(diff_path, ec);
            } else {
                save_png(render_path, r);
                result.status = CaseStatus::fail;
                result.render = render_path.string();
                if (std::filesystem::exists(diff_path, ec)) result.diff = diff_path.string();
            }
        }
    } catch (const std::exception& e) {
        result.status = CaseStatus::error;
        result.message = e.what();
    }
    result.phases.finish_ms = ms_since(start);
    result.ms = r.render_ms + result.phases.finish_ms;
    return result;
}

}  // namespace eclat::cli
