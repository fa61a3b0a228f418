#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include "assets/image.hpp"
#include "assets/image_handoff.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "huge_pages.hpp"
#include "core/error.hpp"
#include "core/file_io.hpp"
#include "render/offscreen_renderer.hpp"
#include "scene/gltf_scene.hpp"
#include "scene/scene_loader.hpp"

namespace eclat::cli {

namespace {
// A "VmRSS:"/"VmHWM:" line of /proc/self/status in MiB; 0 where there is none (not Linux).
double status_mib(const char* key) {
    std::ifstream in("/proc/self/status");
    const std::string prefix = std::string(key) + ":";
    for (std::string line; std::getline(in, line);)
        if (line.rfind(prefix, 0) == 0) return std::stod(line.substr(prefix.size())) / 1024.0;  // "  1234 kB"
    return 0;
}

struct RenderOptions {
    std::string scene;
    std::string output;
    std::string size = "1280x720";
    FrameOptions frame;
    PipelineOptions pipeline;
    AnimationOptions animation;
    CameraOptions camera;
    DisplayOptions display;
    bool timings = false;
    int frames = 1;
};

// "eclat: frames N | median X ms | min Y ms | max Z ms" over the frames after the first (the
// first pays for lazy uploads and the JIT, and is the timings line's "draw").
void print_frame_times(int frames, std::vector<double> ms) {
    if (ms.empty()) return;
    std::sort(ms.begin(), ms.end());
    const std::size_t n = ms.size();
    const double median = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
    std::fprintf(stderr, "eclat: frames %d | median %.2f ms | min %.2f ms | max %.2f ms\n", frames, median, ms.front(),
                 ms.back());
}

int run_render(const RenderOptions& o) {
    using Clock = std::chrono::steady_clock;
    auto ms = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
    auto t0 = Clock::now();
    const double rss_start = o.timings ? status_mib("VmRSS") : 0;

    std::filesystem::path out(o.output);
    std::string ext = lowercase_extension(out);
    if (ext != ".png" && ext != ".exr" && ext != ".jpg" && ext != ".tif")
        throw Error({o.output}, "unsupported output type '" + ext + "' (use .png, or .exr for the linear HDR image)");
    OffscreenRequest request;
    apply_pipeline_options(o.pipeline, request);
    request.want_linear = ext == ".exr";
    // One scene, one frame: its pixels and vertex arrays can go once they are on the GPU.
    request.release_cpu_copies = true;
    request.frames = o.frames;

    // The scene loads (and its images decode, on worker threads) while this thread brings up the
    // EGL context: the two share nothing, and a cold render would otherwise wait for them in turn.
    double load_ms = 0;
    // Each image's mip chain is built on its decode thread, and the image is handed to this
    // thread as soon as both are done, to be uploaded while the other images still decode.
    // Declared before `loading`, whose destructor waits for the load, so it outlives it. A bare
    // glTF file's materials are the ones its JSON names, so each image taken is all its texture
    // needs and its pixels can go at once; a scene file's overrides may sample it otherwise.
    const std::string scene_ext = lowercase_extension(o.scene);
    const bool bare_gltf = scene_ext == ".gltf" || scene_ext == ".glb";
    ImageHandoff handoff(/*free_taken=*/bare_gltf);
    std::future<Scene> loading = std::async(std::launch::async, [&o, &load_ms, &handoff, ms] {
        struct Finish {
            ImageHandoff& handoff;
            ~Finish() { handoff.finish(); }  // loaded or failed: no more images come
        } finish{handoff};
        const auto start = Clock::now();
        SceneLoadOptions options = load_options_for_upload();
        options.handoff = &handoff;
        Scene loaded = load_any_scene(o.scene, options);
        load_ms = ms(start, Clock::now());
        return loaded;
    });
    std::optional<OffscreenRenderer> renderer;
    try {
        renderer.emplace();
        // The programs too, where the pass graph is known before the scene is: --pipeline, or a
        // glTF file (always the default graph). A scene file names its own, read with the scene.
        if (request.pipeline) renderer->prepare(*request.pipeline, request.pass_enabled);
        else if (bare_gltf) renderer->prepare(default_pipeline_path(), request.pass_enabled);
        renderer->upload_while_loading(handoff);
    } catch (...) {
        // A scene error is the one to report (it names the user's file); wait for it first.
        handoff.close();  // images still on offer go back to their decode threads untaken
        (void)loading.get();
        throw;
    }
    Scene scene = loading.get();
    glm::ivec2 size = parse_output_size(o.size, scene.camera);
    request.size = size;
    apply_scene_options(o.frame, scene);
    apply_animation_options(o.animation, scene);
    apply_camera_options(o.camera, scene);
    request.frame = frame_settings(o.frame, scene);
    apply_display_options(o.display, request.frame);
    const double rss_scene = o.timings ? status_mib("VmRSS") : 0;

    RenderedImage image = renderer->render(scene, request);
    auto t_render = Clock::now();

    if (request.want_linear) save_image_rgba_f32(out, size.x, size.y, image.linear_rgba);
    else save_image_rgba8(out, size.x, size.y, image.rgba8);
    auto t_end = Clock::now();

    if (o.timings) {
        const PhaseTimes& t = image.times;
        std::fprintf(stderr,
                     "eclat: timings (ms): scene load + image decode %.1f | context %.1f | pipeline %.1f | shaders %.1f | "
                     "upload %.1f | draw %.1f | readback %.1f | encode %.1f | total %.1f | uploaded while loading: %d "
                     "textures (%d adopted), %.1f\n",
                     load_ms, t.context_ms, t.pipeline_ms, t.shaders_ms, t.upload_ms, t.draw_ms, t.readback_ms,
                     ms(t_render, t_end), ms(t0, t_end), t.early_textures, t.early_adopted, t.early_upload_ms);
        // VmHWM, not the parent's wait4() ru_maxrss: a child started by posix_spawn (vfork)
        // is charged its parent's peak as well.
        std::fprintf(stderr,
                     "eclat: memory (MiB): RSS at start %.1f | after scene load %.1f | peak %.1f | on the GPU %.1f | on huge "
                     "pages %.1f\n",
                     rss_start, rss_scene, status_mib("VmHWM"), static_cast<double>(image.gpu_bytes) / (1024.0 * 1024.0),
                     anon_huge_pages_mib());
        std::fprintf(stderr, "eclat: %s\n", renderer->description().c_str());
        print_frame_times(o.frames, image.frame_ms);
    }
    std::printf("%s\n", out.string().c_str());
    return kExitOk;
}
}  // namespace

Action add_render_command(CLI::App& app) {
    auto o = std::make_shared<RenderOptions>();
    CLI::App* cmd = app.add_subcommand("render", "Render a scene headless (EGL, no window or X server) to an image");
    cmd->add_option("scene", o->scene, "Scene file (.json)")->required();
    cmd->add_option("-o,--output", o->output, "Output image: .png (sRGB) or .exr (linear HDR)")->required();
    cmd->add_option("--size", o->size, "Image size WIDTHxHEIGHT, or WIDTH alone for the camera's aspect (else 16:9)")
        ->capture_default_str();
    add_frame_options(*cmd, o->frame);
    add_pipeline_options(*cmd, o->pipeline);
    add_animation_options(*cmd, o->animation);
    add_camera_options(*cmd, o->camera);
    add_display_options(*cmd, o->display);
    cmd->add_flag("--timings", o->timings, "Print where the time went, per phase, to stderr");
    cmd->add_option("--frames", o->frames,
                    "Draw N frames and keep the last; with --timings, a line with the median, min and max frame time "
                    "(the first frame excluded)")
        ->check(CLI::Range(1, 100000))
        ->capture_default_str();
    return [o] { return run_render(*o); };
}

}  // namespace eclat::cli
