#include "render/render_targets.hpp"

#include <algorithm>

#include "graph/resource_size.hpp"
#include "platform/graphics_context.hpp"

namespace eclat {

namespace {

GLenum gl_internal_format(Format f) {
    switch (f) {
        case Format::rgba8: return GL_RGBA8;
        case Format::srgba8: return GL_SRGB8_ALPHA8;
        case Format::rgba16f: return GL_RGBA16F;
        case Format::rgba32f: return GL_RGBA32F;
        case Format::r8: return GL_R8;
        case Format::r16f: return GL_R16F;
        case Format::rg16f: return GL_RG16F;
        case Format::depth24: return GL_DEPTH_COMPONENT24;
        case Format::depth32f: return GL_DEPTH_COMPONENT32F;
        case Format::depth24_stencil8: return GL_DEPTH24_STENCIL8;
        case Format::r32ui: return GL_R32UI;
    }
    return GL_RGBA8;
}

}  // namespace

bool RenderTargets::allocate(const PassGraph& graph, const CompiledPassGraph& compiled, glm::ivec2 output_size) {
    if (output_size == allocated_size_) return false;
    check_output_size(output_size);
    targets_.clear();
    // Transients whose lifetimes do not overlap share one texture (plan_aliases); imported
    // resources get their own; resources no live pass uses get none.
    alias_plan_ = plan_aliases(graph, compiled, output_size);
    std::map<int, std::shared_ptr<RenderTarget>> slots;
    for (std::size_t i = 0; i < graph.resources.size(); ++i) {
        const ResourceDesc& r = graph.resources[i];
        int slot = alias_plan_.slot_of_resource[i];
        if (slot < 0 && !r.imported) continue;
        if (slot >= 0) {
            auto found = slots.find(slot);
            if (found != slots.end()) {
                targets_.emplace(r.name, found->second);
                continue;
            }
        }
        auto target = std::make_shared<RenderTarget>();
        target->desc = &r;
        target->size = resolved_size(graph, static_cast<int>(i), output_size);
        check_output_size(target->size);
        GLuint name = 0;
        glCreateTextures(GL_TEXTURE_2D, 1, &name);
        target->texture = GlTexture(name);
        glTextureStorage2D(name, std::max(1, r.mips), gl_internal_format(r.format), target->size.x, target->size.y);
        // Pass inputs are read texel for texel; filtering would blur the analytic results.
        glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTextureParameteri(name, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTextureParameteri(name, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        if (slot >= 0) slots.emplace(slot, target);
        targets_.emplace(r.name, std::move(target));
    }
    allocated_size_ = output_size;
    return true;
}

}  // namespace eclat
