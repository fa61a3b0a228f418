#version 450 core
#include "include/interface.glsl"
#include "include/material.glsl"

// The editor's ID pass (engine/graph/editor_passes.hpp): each fragment stores the entity index
// + 1 that the renderer put in u_mode.w (0, the clear value, is the background). Masked
// materials cut the same holes as in the image, so a click through a leaf's cut-out finds what
// is behind it.
layout(location = 3) in vec2 v_uv0;
layout(location = 4) in vec2 v_uv1;
layout(location = 5) in vec4 v_color;
layout(location = 0) out uint o_id;

void main() {
    if (u_mode.y == ALPHA_MASK) {
        float alpha = u_base_color_factor.a * v_color.a;
        if (map_on(MAP_BASE_COLOR)) alpha *= texture(u_base_color_texture, map_uv(MAP_BASE_COLOR, v_uv0, v_uv1)).a;
        if (alpha < u_emissive.a) discard;
    }
    o_id = uint(u_mode.w);
}
