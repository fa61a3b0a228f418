#include "render/passes/mesh_draw.hpp"

#include "render/frame/draw_list.hpp"
#include "render/frame/object_block.hpp"
#include "render/frame/shader_interface.hpp"

namespace eclat {

namespace {

// Slope-scaled depth offset while rendering a shadow map, on top of the shaders' depth bias.
constexpr float kShadowPolygonOffsetFactor = 1.5f, kShadowPolygonOffsetUnits = 2.0f;

}  // namespace

void draw_meshes_from_pass_view(PassContext& context) {
    if (context.pass.light < 0) {
        draw_meshes(context, context.frame.camera.view);
        return;
    }
    const FrameObjects& objects = context.objects;
    glNamedBufferSubData(objects.light_frame_ubo.get(), 0, sizeof(FrameBlock), &context.frame.light);
    glBindBufferBase(GL_UNIFORM_BUFFER, kFrameBlockBinding, objects.light_frame_ubo.get());
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(kShadowPolygonOffsetFactor, kShadowPolygonOffsetUnits);
    draw_meshes(context, context.frame.shadow->view);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glBindBufferBase(GL_UNIFORM_BUFFER, kFrameBlockBinding, objects.frame_ubo.get());
}

void draw_meshes(PassContext& context, const glm::mat4& view) {
    const PassDesc& pass = *context.pass.desc;
    const Scene& scene = context.scene;
    GpuScene& gpu = context.gpu;
    const bool points = pass.draw == DrawMode::points;
    const RasterState& st = pass.state;
    for (const DrawItem& d : build_draw_list(scene, pass.filter, view, gpu.mesh_count())) {
        const MeshRenderer& renderer = *d.renderer;
        const Material& material = scene.materials[renderer.material];
        const GLuint instances = gpu.instance_buffer(d.entity);
        const bool instanced = instances != 0;
        ObjectDraw object = pack_object_block(material, d.model_view, context.frame.maps, context.frame.displacement, instanced);
        object.block.deform = gpu.bind_deformation(scene, d.entity, renderer.mesh);
        object.block.mode.w = static_cast<int>(d.entity.index()) + 1;  // editor_id.frag writes it
        for (int k = 0; k < kMapCount; ++k) {
            if (!object.bound[static_cast<std::size_t>(k)]) continue;
            const TextureSlot& slot = material.maps[k];
            GLuint unit = kUnitBaseColor + static_cast<GLuint>(k);
            glBindTextureUnit(unit, gpu.texture(scene, slot, is_color_map(static_cast<MapKind>(k))));
            glBindSampler(unit, gpu.sampler(slot));
        }
        glNamedBufferSubData(context.objects.object_ubo.get(), 0, sizeof(ObjectBlock), &object.block);

        // Per-material state on top of the pass's: double-sided meshes are never culled,
        // blended ones blend and leave depth alone.
        if (material.double_sided || st.cull == Cull::none) glDisable(GL_CULL_FACE);
        else glEnable(GL_CULL_FACE);
        bool blend = material.alpha_mode == AlphaMode::blend && !points;
        if (blend) {
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);
        }

        const GpuMesh& mesh = gpu.mesh(renderer.mesh);
        glBindVertexArray(mesh.vao.get());
        glVertexArrayVertexBuffer(mesh.vao.get(), attribute::instance_binding, instanced ? instances : gpu.identity_instance(), 0,
                                  sizeof(glm::mat4));
        const GLsizei count = instanced ? static_cast<GLsizei>(scene.world.get<Instances>(d.entity).matrices.size()) : 1;
        const bool tessellate = !points && object.displacement == Displacement::tessellated &&
                                context.programs.has_tessellation(context.pass.program);
        glUseProgram(context.programs.get(context.pass.program, tessellate));
        if (points) {
            glDrawArraysInstanced(GL_POINTS, 0, mesh.vertex_count, count);
        } else if (tessellate) {
            glPatchParameteri(GL_PATCH_VERTICES, 3);
            glDrawElementsInstanced(GL_PATCHES, mesh.index_count, GL_UNSIGNED_INT, nullptr, count);
        } else {
            glDrawElementsInstanced(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr, count);
        }
        if (blend) {
            if (st.blend == Blend::none) glDisable(GL_BLEND);
            glDepthMask(st.depth_write ? GL_TRUE : GL_FALSE);
        }
    }
}

}  // namespace eclat
