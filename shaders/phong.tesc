#version 450 core
#include "include/interface.glsl"

// Tessellation levels from the projected length of each edge, so every edge ends up about
// u_viewport.z pixels long on screen: silhouettes and close-ups get detail, distant or
// off-screen patches do not. Shared edges get the same level from both sides (watertight).
layout(vertices = 3) out;

layout(location = 0) in vec3 v_position[];
layout(location = 1) in vec3 v_normal[];
layout(location = 2) in vec4 v_tangent[];
layout(location = 3) in vec2 v_uv0[];
layout(location = 4) in vec2 v_uv1[];
layout(location = 5) in vec4 v_color[];
layout(location = 6) in vec3 v_displacement_normal[];

layout(location = 0) out vec3 c_position[];
layout(location = 1) out vec3 c_normal[];
layout(location = 2) out vec4 c_tangent[];
layout(location = 3) out vec2 c_uv0[];
layout(location = 4) out vec2 c_uv1[];
layout(location = 5) out vec4 c_color[];
layout(location = 6) out vec3 c_displacement_normal[];

// The limit tessellation_level (docs/limits.md): 64 unless --limits lowers it; the program
// cache defines it when it builds a tessellated program.
#ifndef ECLAT_MAX_TESS_LEVEL
#define ECLAT_MAX_TESS_LEVEL 64
#endif
const float MAX_LEVEL = float(ECLAT_MAX_TESS_LEVEL);

vec2 to_screen(vec3 p) {
    vec4 clip = u_projection * vec4(p, 1.0);
    return (clip.xy / max(clip.w, 1e-4)) * 0.5 * u_viewport.xy;
}

float edge_level(vec3 a, vec3 b) {
    // Behind the camera the projection is meaningless: refine fully, it is rare and cheap.
    if (a.z > -1e-3 || b.z > -1e-3) return MAX_LEVEL;
    float pixels = length(to_screen(a) - to_screen(b));
    return clamp(pixels / max(u_viewport.z, 1.0), 1.0, MAX_LEVEL);
}

void main() {
    c_position[gl_InvocationID] = v_position[gl_InvocationID];
    c_normal[gl_InvocationID] = v_normal[gl_InvocationID];
    c_tangent[gl_InvocationID] = v_tangent[gl_InvocationID];
    c_uv0[gl_InvocationID] = v_uv0[gl_InvocationID];
    c_uv1[gl_InvocationID] = v_uv1[gl_InvocationID];
    c_color[gl_InvocationID] = v_color[gl_InvocationID];
    c_displacement_normal[gl_InvocationID] = v_displacement_normal[gl_InvocationID];
    if (gl_InvocationID == 0) {
        bool refine = map_on(MAP_HEIGHT) && displacement_mode() == DISPLACEMENT_TESSELLATED;
        float e0 = refine ? edge_level(v_position[1], v_position[2]) : 1.0;
        float e1 = refine ? edge_level(v_position[2], v_position[0]) : 1.0;
        float e2 = refine ? edge_level(v_position[0], v_position[1]) : 1.0;
        gl_TessLevelOuter[0] = e0;
        gl_TessLevelOuter[1] = e1;
        gl_TessLevelOuter[2] = e2;
        gl_TessLevelInner[0] = max(e0, max(e1, e2));
    }
}
