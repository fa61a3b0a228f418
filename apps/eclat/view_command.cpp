#include <chrono>
#include <cstdio>

#include "assets/image.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "orbit_camera.hpp"
#include "view_animation.hpp"
#include "platform/window.hpp"
#include "graph/pass_graph_parse.hpp"
#include "graph/pass_switches.hpp"
#include "render/renderer.hpp"
#include "scene/gltf_scene.hpp"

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
};

int run_view(const ViewOptions& o) {
    Scene scene = load_any_scene(o.scene);
    glm::ivec2 size = parse_output_size(o.size, scene.camera);
    apply_scene_options(o.frame, scene);
    apply_camera_options(o.camera, scene);
    FrameSettings settings = frame_settings(o.frame, scene);
    apply_display_options(o.display, settings);
    OffscreenRequest choice;  // the same --pipeline / --pass handling as render and snapshot
    apply_pipeline_options(o.pipeline, choice);
    PassGraph pipeline = load_pass_graph(choice.pipeline.value_or(scene.pipeline));
    set_passes_enabled(pipeline, choice.pass_enabled);

    WindowOptions wo;
    wo.size = size;
    wo.title = "Éclat — " + o.scene;
    auto window = create_window(wo);
    Renderer renderer(*window, std::move(pipeline));
    renderer.upload(scene);

    // With --frames or --screenshot the camera stays as the scene says, so the image is
    // reproducible; otherwise the mouse drives it.
    bool scripted = o.frames > 0 || !o.screenshot.empty();
    ViewAnimation animation(scene, o.animation, scripted);
    OrbitCamera orbit(scene.camera);
    int frame = 0;
    int last_frame = o.frames > 0 ? o.frames : 1;
    auto last_time = std::chrono::steady_clock::now();
    while (!window->should_close()) {
        InputState input = window->poll();
        if (!scripted) orbit.update(input, window->output().size, scene.camera);
        const auto now = std::chrono::steady_clock::now();
        animation.before_frame(frame, input, std::chrono::duration<double>(now - last_time).count());
        last_time = now;
        if (!animation.title().empty()) window->set_title(wo.title + animation.title());
        renderer.render(scene, settings);
        ++frame;
        if (scripted && frame >= last_frame) {
            if (!o.screenshot.empty()) {
                glm::ivec2 s = renderer.output_size();
                save_image_rgba8(o.screenshot, s.x, s.y, renderer.read_output());
            }
            window->present();
            break;
        }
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
    cmd->add_option("--size", o->size, "Window size WIDTHxHEIGHT, or WIDTH alone for the camera's aspect (else 16:9)")
        ->capture_default_str();
    add_frame_options(*cmd, o->frame);
    add_pipeline_options(*cmd, o->pipeline);
    add_camera_options(*cmd, o->camera);
    add_animation_options(*cmd, o->animation);
    add_display_options(*cmd, o->display);
    cmd->add_option("--frames", o->frames,
                    "Quit after this many frames (camera fixed as in the scene; animations advance 1/60 s per frame)")
        ->check(CLI::Range(1, 1000000));
    cmd->add_option("--screenshot", o->screenshot, "Save the last frame's window contents to this PNG, then quit");
    return [o] { return run_view(*o); };
}

}  // namespace eclat::cli
