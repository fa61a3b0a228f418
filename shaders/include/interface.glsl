// The interface shared by every Éclat program: uniform blocks, texture units, vertex inputs.
// The C++ mirror of these blocks is engine/render/shader_interface.hpp; keep them in step.
#ifndef ECLAT_INTERFACE_GLSL
#define ECLAT_INTERFACE_GLSL

#define MAX_LIGHTS 8

// View modes (--view): one Phong component or one input shown alone.
#define VIEW_LIT 0
#define VIEW_AMBIENT 1
#define VIEW_DIFFUSE 2
#define VIEW_SPECULAR 3
#define VIEW_NORMAL 4
#define VIEW_UV 5
#define VIEW_BASE_COLOR 6

struct Light {
    vec4 position;  // view space; w = 0: directional, xyz = unit direction towards the light
    vec4 color;     // rgb = colour × intensity
};

layout(std140, binding = 0) uniform Frame {
    mat4 u_view;
    mat4 u_projection;
    vec4 u_ambient;       // rgb = ambient colour × intensity
    ivec4 u_frame_params; // x = view mode, y = light count
    Light u_lights[MAX_LIGHTS];
};

layout(std140, binding = 1) uniform Object {
    mat4 u_model_view;
    mat4 u_normal_matrix;     // inverse-transpose of model-view (upper 3×3 used)
    vec4 u_base_color_factor; // linear RGBA
    vec4 u_phong;             // x = k_a, y = k_d, z = k_s, w = shininess
    ivec4 u_maps;             // x = base colour texture bound
};

// Fixed texture units: 0 base colour, 1 occlusion, 2 normal, 3 height; pass inputs from 4.
#define UNIT_BASE_COLOR 0
#define UNIT_PASS_INPUT0 4

#endif
