#include "render/render_targets.hpp"

#include <algorithm>
#include <set>
#include <string>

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

GlTexture make_texture(const ResourceDesc& r, glm::ivec2 size, bool layered) {
    GLuint name = 0;
    if (layered) {
        glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &name);
        glTextureStorage3D(name, std::max(1, r.mips), gl_internal_format(r.format), size.x, size.y, std::max(1, r.layers));
    } else {
        glCreateTextures(GL_TEXTURE_2D, 1, &name);
        glTextureStorage2D(name, std::max(1, r.mips), gl_internal_format(r.format), size.x, size.y);
    }
    // Pass inputs are read texel for texel; filtering would blur the analytic results.
    glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTextureParameteri(name, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(name, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return GlTexture(name);
}

}  // namespace

bool RenderTargets::make_real(const std::string& name) {
    RenderTarget& target = *targets_.at(name);
    if (!target.placeholder) return false;
    target.texture = make_texture(*target.desc, target.size, true);
    target.placeholder = false;
    return true;
}

bool RenderTargets::allocate(const PassGraph& graph, const CompiledPassGraph& compiled, glm::ivec2 output_size) {
    if (output_size == allocated_size_) return false;
    check_output_size(output_size);
    targets_.clear();
    // Transients whose lifetimes do not overlap share one texture (plan_aliases); imported
    // resources get their own; resources no live pass uses get none.
    alias_plan_ = plan_aliases(graph, compiled, output_size);
    std::map<int, std::shared_ptr<RenderTarget>> slots;
    // A light-view pass renders into layers and its readers sample a sampler2DArrayShadow, so its
    // depth resource is a 2D array however many layers it declares.
    std::set<std::string> light_maps;
    for (int index : compiled.order) {
        const PassDesc& pass = graph.passes[static_cast<std::size_t>(index)];
        if (pass.view.kind == ViewRef::Kind::light && !pass.depth.empty()) light_maps.insert(pass.depth);
    }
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
        const bool light_map = light_maps.contains(r.name);
        // A light map shared with another resource is allocated whole: that one draws into it.
        const bool shared = slot >= 0 &&
                            std::count(alias_plan_.slot_of_resource.begin(), alias_plan_.slot_of_resource.end(), slot) > 1;
        target->placeholder = light_map && !shared;
        target->texture = make_texture(r, target->placeholder ? glm::ivec2(1) : target->size, light_map);
        if (slot >= 0) slots.emplace(slot, target);
        targets_.emplace(r.name, std::move(target));
    }
    allocated_size_ = output_size;
    return true;
}

}  // namespace eclat
