#version 450 core
#include "include/interface.glsl"
#include "include/material.glsl"

// Refined vertices lie on a Phong-tessellated surface (Boubekeur & Alexa 2008: each point is
// pulled towards the corners' tangent planes), so a coarse sphere gets a round base shape
// before the height map moves it along the interpolated normal.
layout(triangles, fractional_odd_spacing, ccw) in;

layout(location = 0) in vec3 c_position[];
layout(location = 1) in vec3 c_normal[];
layout(location = 2) in vec4 c_tangent[];
layout(location = 3) in vec2 c_uv0[];
layout(location = 4) in vec2 c_uv1[];
layout(location = 5) in vec4 c_color[];
layout(location = 6) in vec3 c_displacement_normal[];

layout(location = 0) out vec3 v_position;
layout(location = 1) out vec3 v_normal;
layout(location = 2) out vec4 v_tangent;
layout(location = 3) out vec2 v_uv0;
layout(location = 4) out vec2 v_uv1;
layout(location = 5) out vec4 v_color;

const float SHAPE_FACTOR = 0.75;  // the paper's recommended alpha

vec3 project_on_plane(vec3 p, vec3 origin, vec3 normal) { return p - dot(p - origin, normal) * normal; }

void main() {
    vec3 w = gl_TessCoord;
    vec3 flat_p = w.x * c_position[0] + w.y * c_position[1] + w.z * c_position[2];
    vec3 curved = w.x * project_on_plane(flat_p, c_position[0], normalize(c_normal[0])) +
                  w.y * project_on_plane(flat_p, c_position[1], normalize(c_normal[1])) +
                  w.z * project_on_plane(flat_p, c_position[2], normalize(c_normal[2]));
    vec3 p = mix(flat_p, curved, SHAPE_FACTOR);
    vec3 n = normalize(w.x * c_normal[0] + w.y * c_normal[1] + w.z * c_normal[2]);
    vec4 t = w.x * c_tangent[0] + w.y * c_tangent[1] + w.z * c_tangent[2];
    v_uv0 = w.x * c_uv0[0] + w.y * c_uv0[1] + w.z * c_uv0[2];
    v_uv1 = w.x * c_uv1[0] + w.y * c_uv1[1] + w.z * c_uv1[2];
    v_color = w.x * c_color[0] + w.y * c_color[1] + w.z * c_color[2];
    // Along the interpolated averaged normal: both faces of a hard edge see the same corners,
    // so the refined edge moves the same way from either side.
    vec3 dn = normalize(w.x * c_displacement_normal[0] + w.y * c_displacement_normal[1] + w.z * c_displacement_normal[2]);
    if (displacement_on()) p += dn * displacement_at(map_uv(MAP_HEIGHT, v_uv0, v_uv1));
    v_position = p;
    v_normal = n;
    v_tangent = vec4(t.xyz, c_tangent[0].w);
    gl_Position = u_projection * vec4(p, 1.0);
}
