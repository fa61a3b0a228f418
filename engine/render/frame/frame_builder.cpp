#include "render/frame/frame_builder.hpp"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "render/frame/lights.hpp"
#include "scene/bounds.hpp"

namespace eclat {

glm::mat4 camera_view(const CameraSettings& camera) { return glm::lookAt(camera.position, camera.target, camera.up); }

float fitted_half_height(const CameraSettings& cam, float output_aspect) {
    const float own = cam.orthographic ? cam.ortho_half_height : std::tan(glm::radians(cam.fov_y_degrees) * 0.5f);
    if (!(cam.aspect_ratio > 0.0f) || !(output_aspect > 0.0f)) return own;
    // Blender's sensor fit "Auto": the sensor (its field of view or ortho scale) spans the larger
    // dimension, of the camera's own frame when exported and of the output when rendered.
    const float larger = cam.aspect_ratio >= 1.0f ? own * cam.aspect_ratio : own;
    return output_aspect >= 1.0f ? larger / output_aspect : larger;
}

glm::mat4 camera_projection(const CameraSettings& cam, glm::ivec2 output_size) {
    float aspect = static_cast<float>(output_size.x) / static_cast<float>(output_size.y);
    float h = fitted_half_height(cam, aspect);
    if (cam.orthographic) return glm::ortho(-h * aspect, h * aspect, -h, h, cam.near_plane, cam.far_plane);
    // Without an aspect of its own the camera keeps fovY exactly (no tan/atan round trip).
    float fov_y = cam.aspect_ratio > 0.0f ? 2.0f * std::atan(h) : glm::radians(cam.fov_y_degrees);
    return glm::perspective(fov_y, aspect, cam.near_plane, cam.far_plane);
}

float camera_aspect(const CameraSettings& cam) { return cam.aspect_ratio > 0.0f ? cam.aspect_ratio : 16.0f / 9.0f; }

glm::vec4 display_block(const DisplaySettings& display) {
    return glm::vec4(std::exp2(display.exposure.value_or(0.0f)), static_cast<float>(display.tonemap.value_or(ToneMapper::none)),
                     0.0f, 0.0f);
}

Frame build_frame(const Scene& scene, const FrameSettings& settings, glm::ivec2 output_size,
                  const std::optional<ShadowPassRequest>& shadow_pass, const DisplaySettings& graph_display) {
    Frame f;
    FrameBlock& frame = f.camera;
    frame.view = camera_view(scene.camera);
    frame.projection = camera_projection(scene.camera, output_size);
    frame.ambient = glm::vec4(scene.ambient.color * scene.ambient.intensity, 1.0f);
    const auto lights = collect_lights(scene);
    int light_count = 0;
    for (const auto& [light, world] : lights) {
        if (light_count >= kMaxLights) break;
        frame.lights[light_count++] = pack_light(*light, world, frame.view);
    }

    // The light-view pass renders with the camera's block but the light's view and projection;
    // the shadow matrix and the viewport are the camera passes' alone.
    f.light = frame;
    if (shadow_pass && settings.shadows && scene.shadows) {
        int index = shadow_caster(lights, light_count, shadow_pass->light);
        if (index >= 0) {
            const SceneLight& caster = lights[static_cast<std::size_t>(index)];
            f.shadow = fit_light_view(*caster.light, caster.world, world_bounds(scene), shadow_pass->map_size);
        }
        if (f.shadow) {
            f.light.view = f.shadow->view;
            f.light.projection = f.shadow->projection;
            const glm::mat4 to_texture = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f)) *
                                         glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));
            frame.shadow_matrix = to_texture * f.shadow->projection * f.shadow->view * glm::inverse(frame.view);
            frame.shadow_params = glm::vec4(kShadowDepthBias, kShadowNormalOffsetTexels * f.shadow->texel_world,
                                            static_cast<float>(kShadowPcfRadius), 1.0f);
            frame.lights[index].params.z = 1.0f;
        }
    }

    frame.params = glm::ivec4(static_cast<int>(settings.view), light_count, is_data_view(settings.view) ? 1 : 0, 0);
    frame.viewport = glm::vec4(output_size.x, output_size.y, settings.tessellation_edge_pixels, settings.tbn_line_length);
    frame.display = display_block(layered(settings.display, layered(scene.display, graph_display)));
    f.light.params = frame.params;
    f.maps = frame_map_switches(scene.maps, settings.maps);
    f.displacement = settings.displacement ? settings.displacement : scene.displacement;
    return f;
}

}  // namespace eclat
