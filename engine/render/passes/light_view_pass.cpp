#include "render/passes/light_view_pass.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "render/frame/shader_interface.hpp"
#include "render/frame/shadow_fit.hpp"
#include "render/passes/mesh_draw.hpp"

namespace eclat {

namespace {

GlFramebuffer depth_layer_framebuffer(GLuint texture, int layer) {
    GLuint fbo = 0;
    glCreateFramebuffers(1, &fbo);
    glNamedFramebufferTextureLayer(fbo, GL_DEPTH_ATTACHMENT, texture, 0, layer);
    glNamedFramebufferDrawBuffer(fbo, GL_NONE);
    glNamedFramebufferReadBuffer(fbo, GL_NONE);
    return GlFramebuffer(fbo);
}

}  // namespace

LightMaps::LightMaps() { allocate_cubes(1, 1); }

void LightMaps::allocate_cubes(int cubes, int cube_size) {
    GLuint name = 0;
    glCreateTextures(GL_TEXTURE_CUBE_MAP_ARRAY, 1, &name);
    glTextureStorage3D(name, 1, GL_DEPTH_COMPONENT32F, cube_size, cube_size, 6 * cubes);
    cubes_ = GlTexture(name);
    cube_count_ = cubes;
    cube_size_ = cube_size;
    face_framebuffers_.clear();
    for (int layer = 0; layer < 6 * cubes; ++layer) face_framebuffers_.push_back(depth_layer_framebuffer(name, layer));
}

void LightMaps::prepare(const RenderTarget& map, int cubes, int cube_size) {
    if (map.texture.get() != map_texture_) {
        map_texture_ = map.texture.get();
        layer_framebuffers_.clear();
        for (int layer = 0; layer < std::max(1, map.desc->layers); ++layer)
            layer_framebuffers_.push_back(depth_layer_framebuffer(map_texture_, layer));
        layer_dirty_.assign(layer_framebuffers_.size(), 1);
    }
    if (cubes > cube_count_ || (cubes > 0 && cube_size != cube_size_)) allocate_cubes(std::max(cubes, cube_count_), cube_size);
}

void LightMaps::warn_dropped(int dropped) {
    if (dropped <= 0 || warned_) return;
    warned_ = true;
    std::fprintf(stderr,
                 "eclat: warning: %d more light(s) ask for a shadow than the %d shadow maps a frame has; they light "
                 "without shadows (the first %d shadow-casting lights in scene order keep theirs)\n",
                 dropped, kMaxShadowedLights, kMaxShadowedLights);
}

void LightMaps::clear_layers(const std::vector<ShadowRender>& renders, float depth) {
    layer_drawn_.assign(layer_framebuffers_.size(), 0);
    for (const ShadowRender& render : renders)
        if (!render.cube) layer_drawn_.at(static_cast<std::size_t>(render.layer)) = 1;
    for (std::size_t layer = 0; layer < layer_framebuffers_.size(); ++layer) {
        const bool draws = layer_drawn_[layer] != 0;
        if (!draws && !layer_dirty_[layer]) continue;
        glClearNamedFramebufferfv(layer_framebuffers_[layer].get(), GL_DEPTH, 0, &depth);
        layer_dirty_[layer] = draws;
    }
}

void render_light_views(PassContext& context) {
    LightMaps& maps = *context.light_maps;
    const Frame& frame = context.frame;
    const RenderTarget& map = context.targets.at(context.pass.desc->depth);
    maps.prepare(map, frame.shadow_cubes, std::max(1, map.size.x / 2));
    maps.warn_dropped(frame.dropped_shadows);

    // The pass's clear, on the layers that need it (the executor left the depth to this pass).
    const std::optional<float> clear_depth = context.pass.desc->clear_depth;
    const GLboolean depth_write = context.pass.desc->state.depth_write ? GL_TRUE : GL_FALSE;
    glDepthMask(GL_TRUE);  // clears write depth whatever the pass's depthWrite says, as glClear did
    if (clear_depth) maps.clear_layers(frame.shadow_renders, *clear_depth);
    const float face_clear = clear_depth.value_or(1.0f);
    glDepthMask(depth_write);

    const FrameObjects& objects = context.objects;
    glBindBufferBase(GL_UNIFORM_BUFFER, kFrameBlockBinding, objects.light_frame_ubo.get());
    // Slope-scaled depth offset on top of the shaders' normal offset and bias (shadow_fit.hpp).
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(kShadowPolygonOffsetFactor, kShadowPolygonOffsetUnits);
    for (const ShadowRender& render : frame.shadow_renders) {
        if (render.cube) {
            glBindFramebuffer(GL_FRAMEBUFFER, maps.face_framebuffer(render.layer));
            glViewport(0, 0, maps.cube_size(), maps.cube_size());
            glDepthMask(GL_TRUE);
            glClearNamedFramebufferfv(maps.face_framebuffer(render.layer), GL_DEPTH, 0, &face_clear);
            glDepthMask(depth_write);
        } else {
            glBindFramebuffer(GL_FRAMEBUFFER, maps.layer_framebuffer(render.layer));
            glViewport(0, 0, map.size.x, map.size.y);
        }
        glNamedBufferSubData(objects.light_frame_ubo.get(), 0, sizeof(FrameBlock), &render.block);
        draw_meshes(context, render.block.view, render.block.projection);  // culled to the light's frustum
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    glBindBufferBase(GL_UNIFORM_BUFFER, kFrameBlockBinding, objects.frame_ubo.get());
    glBindFramebuffer(GL_FRAMEBUFFER, context.framebuffer);
}

void draw_meshes_from_pass_view(PassContext& context) {
    if (context.pass.light_view) render_light_views(context);
    else draw_meshes(context, context.frame.camera.view, context.frame.camera.projection);
}

}  // namespace eclat
