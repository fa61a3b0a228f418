#version 450 core
#include "include/interface.glsl"
#include "include/instancing.glsl"
#include "include/deform.glsl"

layout(location = ATTR_POSITION) in vec3 a_position;
layout(location = ATTR_NORMAL) in vec3 a_normal;
layout(location = ATTR_TANGENT) in vec4 a_tangent;

layout(location = 0) out vec3 v_normal;
layout(location = 1) out vec4 v_tangent;

void main() {
    mat4 model_view = instance_model_view();
    Deformed d = deform(a_position, a_normal, a_tangent.xyz);
    gl_Position = model_view * vec4(d.position, 1.0);  // view space; the geometry stage projects
    v_normal = normalize(instance_normal_matrix() * d.normal);
    float mirror = determinant(mat3(model_view)) < 0.0 ? -1.0 : 1.0;
    v_tangent = vec4(normalize(mat3(model_view) * d.tangent), a_tangent.w * mirror);
}
