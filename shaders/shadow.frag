#version 450 core
#include "include/interface.glsl"
#include "include/material.glsl"

// Shadow-map pass: depth only. Masked materials cut holes in their shadow as they do in the
// image; everything else just writes depth.
layout(location = 3) in vec2 v_uv0;
layout(location = 4) in vec2 v_uv1;
layout(location = 5) in vec4 v_color;

void main() {
    if (alpha_mode() == ALPHA_MASK) {
        float alpha = u_base_color_factor.a * v_color.a;
        if (map_on(MAP_BASE_COLOR)) alpha *= texture(u_base_color_texture, map_uv(MAP_BASE_COLOR, v_uv0, v_uv1)).a;
        if (alpha < u_emissive.a) discard;
    }
}
