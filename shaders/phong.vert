#version 450 core
#include "include/interface.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_tangent;
layout(location = 3) in vec2 a_uv0;

layout(location = 0) out vec3 v_position;  // view space
layout(location = 1) out vec3 v_normal;    // view space
layout(location = 2) out vec2 v_uv0;

void main() {
    vec4 p = u_model_view * vec4(a_position, 1.0);
    v_position = p.xyz;
    v_normal = mat3(u_normal_matrix) * a_normal;
    v_uv0 = a_uv0;
    gl_Position = u_projection * p;
}
