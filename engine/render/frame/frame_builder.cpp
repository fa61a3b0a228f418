#include "render/frame/frame_builder.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include "render/frame/lights.hpp"
#include "scene/bounds.hpp"

namespace eclat {

glm::mat4 camera_view(const CameraSettings& camera) { return glm::lookAt(camera.position, camera.target, camera.up); }

glm::mat4 camera_projection(const CameraSettings& cam, glm::ivec2 output_size) {
    float aspect = static_cast<float>(output_size.x) / static_cast<float>(output_size.y);
    return cam.orthographic ? glm::ortho(-cam.ortho_half_height * aspect, cam.ortho_half_height * aspect, -cam.ortho_half_height,
                                         cam.ortho_half_height, cam.near_plane, cam.far_plane)
                            : glm::perspective(glm::radians(cam.fov_y_degrees), aspect, cam.near_plane, cam.far_plane);
}

Frame build_frame(const Scene& scene, const FrameSettings& settings, glm::ivec2 output_size,
                  const std::optional<ShadowPassRequest>& shadow_pass) {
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
    if (shadow_pass) {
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
    f.light.params = frame.params;
    f.maps = frame_map_switches(scene.maps, settings.maps);
    f.displacement = settings.displacement ? settings.displacement : scene.displacement;
    return f;
}

}  // namespace eclat
