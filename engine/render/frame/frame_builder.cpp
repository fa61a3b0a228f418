#include "render/frame/frame_builder.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "assets/filmic_tables.hpp"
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
    const ToneMapper mapper = display.tonemap.value_or(ToneMapper::none);
    glm::vec4 block(std::exp2(display.exposure.value_or(0.0f)), static_cast<float>(mapper), 0.0f, 0.0f);
    const FilmicLook look = effective_look(display);  // throws for a look without filmic
    if (mapper == ToneMapper::filmic) {  // bakes the tables the first time (throws without a config)
        const FilmicTables& tables = filmic_tables(filmic_look_name(look));
        block.z = tables.log2_min;
        block.w = tables.log2_max;
    }
    return block;
}

namespace {

// Gives each shadow-casting light the pass renders (all, or the Nth) a layer: sun and spot lights
// the next layer of the 2D array, point lights the next cube; the first kMaxShadowedLights in
// scene order get one, the others are counted in dropped_shadows and stay unshadowed.
void assign_shadows(Frame& f, const Scene& scene, const std::vector<SceneLight>& lights, int light_count,
                    const ShadowPassRequest& request) {
    FrameBlock& frame = f.camera;
    std::vector<int> casters;
    if (request.light < 0) {
        casters = shadow_casters(lights, light_count);
    } else if (int index = shadow_caster(lights, light_count, request.light); index >= 0) {
        casters.push_back(index);
    }
    const Bounds bounds = world_bounds(scene);
    const glm::mat4 to_texture = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f)) * glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));
    const glm::mat4 inverse_view = glm::inverse(frame.view);
    const int max_layers = std::min(request.layers, kMaxShadowedLights);
    int layers = 0, given = 0;
    for (int index : casters) {
        const SceneLight& caster = lights[static_cast<std::size_t>(index)];
        const bool point = caster.light->type == LightType::point;
        if (given == kMaxShadowedLights || (!point && layers == max_layers)) {
            ++f.dropped_shadows;
            continue;
        }
        ShadowRender render;
        render.block = frame;
        if (point) {
            auto cube = fit_cube_view(*caster.light, caster.world, bounds, frame.view);
            if (!cube) continue;
            const int c = f.shadow_cubes++;
            render.cube = true;
            render.block.projection = cube->projection;
            for (int face = 0; face < 6; ++face) {
                render.block.view = cube->face_views[static_cast<std::size_t>(face)];
                render.layer = c * 6 + face;
                f.shadow_renders.push_back(render);
            }
            // A face texel at distance d spans 2d / cube_size (90° field of view).
            frame.point_shadow_params[c] = glm::vec4(cube->near_plane, cube->far_plane, static_cast<float>(kShadowPcfRadius),
                                                     kShadowNormalOffsetTexels * 2.0f /
                                                         static_cast<float>(std::max(1, request.cube_size)));
            frame.lights[index].params.z = static_cast<float>(c);
        } else {
            auto view = fit_light_view(*caster.light, caster.world, bounds, request.map_size);
            if (!view) continue;
            const int layer = layers++;
            render.block.view = view->view;
            render.block.projection = view->projection;
            render.layer = layer;
            f.shadow_renders.push_back(render);
            frame.shadow_matrices[layer] = to_texture * view->projection * view->view * inverse_view;
            // A perspective map takes its bias as a distance towards the light (lighting.glsl).
            frame.shadow_params[layer] = glm::vec4(view->perspective ? 0.0f : kShadowDepthBias,
                                                   kShadowNormalOffsetTexels * view->texel_world,
                                                   static_cast<float>(kShadowPcfRadius), view->perspective ? 1.0f : 0.0f);
            frame.lights[index].params.z = static_cast<float>(layer);
        }
        ++given;
    }
    // 2D layers first, as the pass renders them; then the cubes' faces.
    std::stable_sort(f.shadow_renders.begin(), f.shadow_renders.end(),
                     [](const ShadowRender& a, const ShadowRender& b) { return !a.cube && b.cube; });
    // The shadow blocks were copied from the camera's before the layers were filled in: they
    // only render depth, and no shader of a light-view pass reads the shadow members.
}

}  // namespace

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

    if (shadow_pass && settings.shadows && scene.shadows) assign_shadows(f, scene, lights, light_count, *shadow_pass);

    frame.params = glm::ivec4(static_cast<int>(settings.view), light_count, is_data_view(settings.view) ? 1 : 0, 0);
    frame.viewport = glm::vec4(output_size.x, output_size.y, settings.tessellation_edge_pixels, settings.tbn_line_length);
    const DisplaySettings display = layered(settings.display, layered(scene.display, graph_display));
    frame.display = display_block(display);
    f.filmic_look = effective_look(display);
    for (ShadowRender& render : f.shadow_renders) {
        render.block.params = frame.params;
        render.block.viewport = frame.viewport;
        render.block.display = frame.display;
    }
    f.maps = frame_map_switches(scene.maps, settings.maps);
    f.displacement = settings.displacement ? settings.displacement : scene.displacement;
    return f;
}

}  // namespace eclat
