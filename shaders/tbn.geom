#version 450 core
#include "include/interface.glsl"

// One vertex in, three short lines out: tangent (red), bitangent = cross(N, T)·w (green),
// normal (blue), each u_viewport.w long in view-space units.
layout(points) in;
layout(line_strip, max_vertices = 6) out;

layout(location = 0) in vec3 v_normal[];
layout(location = 1) in vec4 v_tangent[];
layout(location = 0) out vec3 g_color;

void emit_line(vec3 from, vec3 dir, vec3 color) {
    g_color = color;
    gl_Position = u_projection * vec4(from, 1.0);
    EmitVertex();
    gl_Position = u_projection * vec4(from + dir * u_viewport.w, 1.0);
    EmitVertex();
    EndPrimitive();
}

void main() {
    vec3 p = gl_in[0].gl_Position.xyz;
    vec3 n = v_normal[0];
    vec3 t = normalize(v_tangent[0].xyz - n * dot(n, v_tangent[0].xyz));
    vec3 b = cross(n, t) * (v_tangent[0].w < 0.0 ? -1.0 : 1.0);
    emit_line(p, t, vec3(1, 0, 0));
    emit_line(p, b, vec3(0, 1, 0));
    emit_line(p, n, vec3(0, 0, 1));
}
