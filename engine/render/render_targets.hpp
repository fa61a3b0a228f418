#pragma once
// The pass graph's textures at one output size: transients share a texture where the alias plan
// says their lifetimes do not overlap; imported resources get their own.
#include <map>
#include <memory>
#include <string>

#include <glm/vec2.hpp>

#include "graph/graph_alias.hpp"
#include "graph/graph_compiler.hpp"
#include "graph/pass_graph.hpp"
#include "render/gl_object.hpp"

namespace eclat {

struct RenderTarget {
    const ResourceDesc* desc = nullptr;  // the first resource allocated into it
    GlTexture texture;
    glm::ivec2 size{0};  // the resource's size, also while `texture` is a placeholder
    // A light-view pass's depth array before any light cast a shadow: `texture` is a 1×1 array
    // with the declared layers, so readers still bind a sampler2DArrayShadow (and read no texel
    // of it: the frame tells them no map was drawn), and the declared array (64 MiB for the
    // shipped 2048² × 4) is allocated and faulted in only by the first frame that draws into it.
    bool placeholder = false;
};

class RenderTargets {
public:
    // Allocates every live resource for `output_size` (nothing when the size is unchanged).
    // Returns whether it allocated, so framebuffers attached to the old textures are rebuilt.
    bool allocate(const PassGraph& graph, const CompiledPassGraph& compiled, glm::ivec2 output_size);
    // Replaces resource `name`'s placeholder texture by its declared storage; true when it did
    // (framebuffers that attach the old texture must be rebuilt).
    bool make_real(const std::string& name);
    // The texture resource `name` lives in; aliased resources return the same one.
    const RenderTarget& at(const std::string& name) const { return *targets_.at(name); }
    const AliasPlan& alias_plan() const { return alias_plan_; }

private:
    std::map<std::string, std::shared_ptr<RenderTarget>> targets_;  // by resource name
    AliasPlan alias_plan_;
    glm::ivec2 allocated_size_{0};
};

}  // namespace eclat
