#include <chrono>
#include <cstdio>
#include <optional>

#include "assets/image.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "live_scene.hpp"
#include "orbit_camera.hpp"
#include "platform/window.hpp"
#include "render/renderer.hpp"
#include "scene/gltf_scene.hpp"
#include "screenshot_signal.hpp"
#include "view_animation.hpp"
#include "view_reload.hpp"

namespace eclat::cli {

namespace {
struct ViewOptions {
    std::string scene;
    std::string size = "1280x720";
    FrameOptions frame;
    PipelineOptions pipeline;
    CameraOptions camera;
    AnimationOptions animation;
    DisplayOptions display;
    int frames = 0;
    std::string screenshot;
    bool no_watch = false;
    bool watch = false;
    std::string screenshot_on_signal;
};

void save_output(Renderer& renderer, const std::string& file) {
    glm::ivec2 s = renderer.output_size();
    save_image_rgba8(file, s.x, s.y, renderer.read_output());
}

int run_view(const ViewOptions& o) {
    // "--size 1280" alone takes the height from the camera in use, so that needs the scene
    // before the window; "WxH" does not, and the scene then loads once, in LiveScene.
    glm::ivec2 size = o.size.find('x') != std::string::npos ? parse_size(o.size) : [&] {
        Scene scene = load_any_scene(o.scene);
        apply_camera_options(o.camera, scene);
        return parse_output_size(o.size, scene.camera);
    }();
    LiveSceneOptions live_options;
    live_options.scene_file = o.scene;
    OffscreenRequest choice;  // the same --pipeline / --pass handling as render and snapshot
    apply_pipeline_options(o.pipeline, choice);
    live_options.pipeline = choice.pipeline;
    live_options.pass_enabled = choice.pass_enabled;
    // The scene lives on the GPU only: a scene reload reads the files again, a pass-graph reload
    // hands the upload to the new renderer (LiveScene).
    live_options.release_cpu_copies = true;
    live_options.prepare = [&o](Scene& scene) {
        apply_scene_options(o.frame, scene);
        apply_camera_options(o.camera, scene);
        FrameSettings settings = frame_settings(o.frame, scene);
        apply_display_options(o.display, settings);
        return settings;
    };

    WindowOptions wo;
    wo.size = size;
    wo.title = "Éclat — " + o.scene;
    auto window = create_window(wo);
    LiveScene live(*window, std::move(live_options));
    // --frames and --screenshot render a fixed number of frames of the scene as loaded (unless
    // --watch asks for reloads there too).
    bool scripted = o.frames > 0 || !o.screenshot.empty();
    ViewReload reload(live, *window, wo.title, scripted ? o.watch : !o.no_watch);
    std::optional<ScreenshotOnSignal> trigger;
    if (!o.screenshot_on_signal.empty()) trigger.emplace(o.screenshot_on_signal);

    // With --frames or --screenshot the camera stays as the scene says, so the image is
    // reproducible; otherwise the mouse drives it.
    OrbitCamera orbit(live.scene().camera);
    // Plays the scene's animations; a reloaded scene goes on from the time played so far.
    std::optional<ViewAnimation> animation(std::in_place, live.scene(), o.animation, scripted);
    int frame = 0;
    int last_frame = o.frames > 0 ? o.frames : 1;
    auto last_time = std::chrono::steady_clock::now();
    while (!window->should_close()) {
        InputState input = window->poll();
        if (reload.poll()) {
            // The user's orbit survives a reload; an orbit not yet moved follows the file's camera.
            if (!orbit.moved()) orbit = OrbitCamera(live.scene().camera);
            ViewClock clock = animation->clock();  // emplace() destroys the old one first
            animation.emplace(live.scene(), o.animation, scripted, clock);
        }
        if (!scripted) orbit.update(input, window->output().size, live.scene().camera);
        const auto now = std::chrono::steady_clock::now();
        animation->before_frame(frame, input, std::chrono::duration<double>(now - last_time).count());
        last_time = now;
        if (!animation->title().empty()) window->set_title(wo.title + animation->title());
        if (reload.render()) {  // the reloaded scene's first frame failed: the one before is back
            ViewClock clock = animation->clock();
            animation.emplace(live.scene(), o.animation, scripted, clock);
        }
        ++frame;
        // Screenshots are the image without the error line drawn over it.
        if (trigger && trigger->requested()) {
            save_output(live.renderer(), trigger->file().string());
            std::fprintf(stderr, "eclat view: saved %s\n", trigger->file().c_str());
        }
        if (scripted && frame >= last_frame) {
            if (!o.screenshot.empty()) save_output(live.renderer(), o.screenshot);
            window->present();
            break;
        }
        reload.draw_overlay();
        window->present();
    }
    return kExitOk;
}
}  // namespace

Action add_view_command(CLI::App& app) {
    auto o = std::make_shared<ViewOptions>();
    CLI::App* cmd = app.add_subcommand("view",
                                       "Open a scene in a window (left drag orbits, right drag pans, wheel zooms, space pauses "
                                       "an animation, arrows step it, Esc quits)");
    cmd->add_option("scene", o->scene, "Scene file (.json)")->required();
    cmd->add_option("--size", o->size, "Window size WIDTHxHEIGHT")->capture_default_str();
    add_frame_options(*cmd, o->frame);
    add_pipeline_options(*cmd, o->pipeline);
    add_camera_options(*cmd, o->camera);
    add_animation_options(*cmd, o->animation);
    add_display_options(*cmd, o->display);
    cmd->add_option("--frames", o->frames,
                    "Quit after this many frames (camera fixed as in the scene; animations advance 1/60 s per frame)")
        ->check(CLI::Range(1, 1000000));
    cmd->add_option("--screenshot", o->screenshot, "Save the last frame's window contents to this PNG, then quit");
    CLI::Option* no_watch = cmd->add_flag(
        "--no-watch", o->no_watch, "Do not reload when the scene, its glTF files, textures, pipeline or shaders change on disk");
    cmd->add_flag("--watch", o->watch,
                  "Reload on changes also with --frames / --screenshot (which do not watch otherwise); the animation "
                  "clock goes on across a reload")
        ->excludes(no_watch);
    cmd->add_option("--screenshot-on-signal", o->screenshot_on_signal,
                    "Save the next frame to this PNG on each SIGUSR1 (kill -USR1 PID), and keep running");
    return [o] { return run_view(*o); };
}

}  // namespace eclat::cli
