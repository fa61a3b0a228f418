#include "render/passes/mesh_draw.hpp"

#include "graph/editor_passes.hpp"
#include "render/frame/draw_list.hpp"
#include "render/frame/object_block.hpp"
#include "render/frame/shader_interface.hpp"
#include "render/frame/shader_variant.hpp"

namespace eclat {

namespace {

std::uint64_t draw_calls = 0;

// Reused by every pass of every frame (drawing is single-threaded, on the GL thread), so a
// settled scene allocates nothing per frame for its draw list.
DrawList& scratch_list() {
    static DrawList list;
    return list;
}

}  // namespace

std::uint64_t mesh_draw_calls() { return draw_calls; }

void draw_meshes(PassContext& context, const glm::mat4& view, const glm::mat4& projection) {
    const PassDesc& pass = *context.pass.desc;
    const Scene& scene = context.scene;
    const FrameSettings& settings = context.settings;
    GpuScene& gpu = context.gpu;
    const bool points = pass.draw == DrawMode::points;
    const RasterState& st = pass.state;

    DrawListOptions options;
    options.projection = settings.cull ? &projection : nullptr;
    // The TBN lines reach past the surface by their view-space length.
    options.margin = context.pass.kind == PassKind::debug ? settings.tbn_line_length : 0.0f;
    options.sort = settings.sort_draws;
    // Instancing needs a vertex stage that reads the per-instance matrix (a custom shader may
    // not), and the editor's ID pass writes one id per draw, so it keeps one draw per entity.
    // (A scene with nothing to draw asks for no program, as before.)
    const bool any = scene.world.view<MeshRenderer>().size_hint() > 0;
    const GLuint plain_program = any ? context.programs.get(context.pass.program, false) : 0;
    options.instance = any && settings.auto_instance && context.pass.program != kEditorIdPass &&
                       glGetAttribLocation(plain_program, "a_instance") >= 0;
    DrawList& list = scratch_list();
    build_draw_list(scene, pass.filter, view, gpu.mesh_count(), options, list);
    const GLuint streamed = list.instances.empty() ? 0 : gpu.stream_instances(list.instances.data(), list.instances.size());
    // The frame's part of every draw's shader variant: a light-view pass draws depth, which no
    // light and no view changes.
    const bool variants = settings.shader_variants;
    const VariantKey frame_key = variants && !context.pass.light_view ? frame_variant(context.frame.camera) : 0;
    GLuint bound_program = 0;  // draws come sorted by their features: most follow one of the same program

    for (const DrawItem& d : list.items) {
        const MeshRenderer& renderer = *d.renderer;
        const Material& material = scene.materials[renderer.material];
        const bool automatic = d.instance_count > 0;
        const GLuint own = automatic ? 0 : gpu.instance_buffer(d.entity);
        const bool instanced = automatic || own != 0;
        // An automatic instanced draw carries each entity's model-view matrix per instance; the
        // object's is the identity, so instance_model_view() (instancing.glsl) gives it exactly.
        ObjectDraw object = pack_object_block(material, automatic ? glm::mat4(1.0f) : d.model_view, context.frame.maps,
                                              context.frame.displacement, instanced);
        object.block.deform = automatic ? glm::ivec4(0) : gpu.bind_deformation(scene, d.entity, renderer.mesh);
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
        const GLuint instance_buffer = automatic ? streamed : own != 0 ? own : gpu.identity_instance();
        const GLintptr instance_offset = automatic ? static_cast<GLintptr>(d.first_instance * sizeof(glm::mat4)) : 0;
        glVertexArrayVertexBuffer(mesh.vao.get(), attribute::instance_binding, instance_buffer, instance_offset,
                                  sizeof(glm::mat4));
        const GLsizei count = automatic  ? static_cast<GLsizei>(d.instance_count)
                              : own != 0 ? static_cast<GLsizei>(scene.world.get<Instances>(d.entity).matrices.size())
                                         : 1;
        const bool tessellate = !points && object.displacement == Displacement::tessellated &&
                                context.programs.has_tessellation(context.pass.program);
        GLuint program = tessellate ? context.programs.get(context.pass.program, true) : plain_program;
        if (variants) {
            VariantKey key = object_variant(object.block);
            if (context.pass.light_view) key = depth_variant(key);
            if (tessellate) key |= variant::kTessellationStages;
            program = context.programs.get_variant(context.pass.program, key | frame_key);
        }
        if (program != bound_program) glUseProgram(program);
        bound_program = program;
        if (points) {
            glDrawArraysInstanced(GL_POINTS, 0, mesh.vertex_count, count);
        } else if (tessellate) {
            glPatchParameteri(GL_PATCH_VERTICES, 3);
            glDrawElementsInstanced(GL_PATCHES, mesh.index_count, GL_UNSIGNED_INT, nullptr, count);
        } else {
            glDrawElementsInstanced(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr, count);
        }
        ++draw_calls;
        if (blend) {
            if (st.blend == Blend::none) glDisable(GL_BLEND);
            glDepthMask(st.depth_write ? GL_TRUE : GL_FALSE);
        }
    }
}

}  // namespace eclat
