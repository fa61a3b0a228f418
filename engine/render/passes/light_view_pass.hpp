#pragma once
// The light-view pass ("view": "lights" or "light:N"): every shadowed light's depth maps in one
// pass, sun and spot lights into the layers of the pass's depth array, point lights into the six
// faces of a cube of a cube-map array this file owns, one layer after another.
#include <vector>

#include "render/gl_object.hpp"
#include "render/passes/pass_context.hpp"

namespace eclat {

// The cube-map array for point lights (sized to the frame's cubes, grown, never shrunk) and a
// framebuffer per layer of either array. Until a point light casts, the array is one 1×1 cube, so
// unit 15 always holds a cube-map array.
class LightMaps {
public:
    LightMaps();
    // Framebuffers for each layer of `map` (the pass's depth array) and a cube array of at least
    // `cubes` cubes with `cube_size` faces.
    void prepare(const RenderTarget& map, int cubes, int cube_size);
    GLuint layer_framebuffer(int layer) const { return layer_framebuffers_.at(static_cast<std::size_t>(layer)).get(); }
    GLuint face_framebuffer(int layer) const { return face_framebuffers_.at(static_cast<std::size_t>(layer)).get(); }
    GLuint cube_texture() const { return cubes_.get(); }
    int cube_size() const { return cube_size_; }
    // Prints the warning for lights beyond kMaxShadowedLights once per renderer.
    void warn_dropped(int dropped);
    // Clears the 2D layers `renders` draw and those a frame drew before but this one does not, to
    // `depth`: every other layer already holds it, so the array reads as if all of it were
    // cleared, at the cost of the layers in use only.
    void clear_layers(const std::vector<ShadowRender>& renders, float depth);

private:
    void allocate_cubes(int cubes, int cube_size);

    GLuint map_texture_ = 0;  // the array layer_framebuffers_ attach
    std::vector<GlFramebuffer> layer_framebuffers_;
    std::vector<char> layer_dirty_;  // may hold something other than the clear value (all, for a new array)
    std::vector<char> layer_drawn_;  // this frame's, reused
    GlTexture cubes_;
    int cube_count_ = 0, cube_size_ = 0;
    std::vector<GlFramebuffer> face_framebuffers_;
    bool warned_ = false;
};

// Renders frame.shadow_renders; the graph executor has bound the pass's layered framebuffer and
// left its depth clear to this function, which clears the layers it renders (LightMaps::
// clear_layers) and each cube face before drawing it.
void render_light_views(PassContext& context);

// Draws the pass's draw list (its filter, seen through its view): the camera's, or for a
// light-view pass every shadow map's (render_light_views). Scene and debug passes run this.
void draw_meshes_from_pass_view(PassContext& context);

}  // namespace eclat
