#version 450 core
#include "include/interface.glsl"
#include "include/material.glsl"
#include "include/instancing.glsl"
#include "include/deform.glsl"

layout(location = ATTR_POSITION) in vec3 a_position;
layout(location = ATTR_NORMAL) in vec3 a_normal;
layout(location = ATTR_TANGENT) in vec4 a_tangent;
layout(location = ATTR_UV0) in vec2 a_uv0;
layout(location = ATTR_UV1) in vec2 a_uv1;
layout(location = ATTR_COLOR) in vec4 a_color;
layout(location = ATTR_DISPLACEMENT_NORMAL) in vec3 a_displacement_normal;

layout(location = 0) out vec3 v_position;  // view space
layout(location = 1) out vec3 v_normal;    // view space
layout(location = 2) out vec4 v_tangent;   // view space xyz, w = handedness
layout(location = 3) out vec2 v_uv0;
layout(location = 4) out vec2 v_uv1;
layout(location = 5) out vec4 v_color;
layout(location = 6) out vec3 v_displacement_normal;  // view space

void main() {
    mat4 model_view = instance_model_view();
    Deformed d = deform(a_position, a_normal, a_tangent.xyz);
    vec3 n = normalize(instance_normal_matrix() * d.normal);
    // A mirroring model matrix flips the UV frame's handedness.
    float mirror = determinant(mat3(model_view)) < 0.0 ? -1.0 : 1.0;
    v_tangent = vec4(mat3(model_view) * d.tangent, a_tangent.w * mirror);
    v_normal = n;
    v_uv0 = a_uv0;
    v_uv1 = a_uv1;
    v_color = a_color;
    // Displacement follows the normal averaged over coincident positions, so the faces of a
    // hard-edged mesh move together (equal to n, bit for bit, on a smooth unskinned mesh). A skin
    // turns it as it turns the normal; morph deltas, which belong to each vertex's own normal,
    // leave it as it is.
    vec3 dn = normalize(instance_normal_matrix() * (d.normal_skin * a_displacement_normal));
    v_displacement_normal = dn;
    vec3 p = (model_view * vec4(d.position, 1.0)).xyz;
#ifdef ECLAT_TESSELLATION
    // The evaluation stage displaces and projects the refined vertices.
    v_position = p;
#else
    if (displacement_on()) p += dn * displacement_at(map_uv(MAP_HEIGHT, a_uv0, a_uv1));
    v_position = p;
    gl_Position = u_projection * vec4(p, 1.0);
#endif
}
