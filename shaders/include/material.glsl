// Material map sampling shared by the vertex, tessellation and fragment stages.
#ifndef ECLAT_MATERIAL_GLSL
#define ECLAT_MATERIAL_GLSL

layout(binding = UNIT_BASE_COLOR) uniform sampler2D u_base_color_texture;
layout(binding = UNIT_OCCLUSION) uniform sampler2D u_occlusion_texture;
layout(binding = UNIT_NORMAL) uniform sampler2D u_normal_texture;
layout(binding = UNIT_HEIGHT) uniform sampler2D u_height_texture;

bool displacement_on() { return u_maps.w != 0 && u_mode.x != DISPLACEMENT_OFF; }

vec2 pick_uv(int set, vec2 uv0, vec2 uv1) { return set == 1 ? uv1 : uv0; }

// Raw height (red channel) at `uv`, from the top mip level: geometry must not change with the
// distance to the camera.
float height_at(vec2 uv) { return textureLod(u_height_texture, uv, 0.0).r; }

// How far the surface moves along its normal.
float displacement_at(vec2 uv) { return (height_at(uv) - u_map_params.w) * u_map_params.z; }

#endif
