// The interface shared by every Éclat program: uniform blocks, texture units, vertex inputs.
// The C++ mirror of these blocks is engine/render/frame/shader_interface.hpp; keep them in step.
#ifndef ECLAT_INTERFACE_GLSL
#define ECLAT_INTERFACE_GLSL

#define MAX_LIGHTS 8
// Lights with a shadow map per frame: sun and spot lights take a layer of the 2D depth array
// (unit 14), point lights a cube of the cube-map array (unit 15); the block holds four of each
// kind, and the frame builder gives maps to the first MAX_SHADOWED_LIGHTS casters in all.
#define MAX_SHADOWED_LIGHTS 4

// View modes (--view), the values of eclat::ViewMode.
#define VIEW_LIT 0
#define VIEW_AMBIENT 1
#define VIEW_DIFFUSE 2
#define VIEW_SPECULAR 3
#define VIEW_NORMAL 4
#define VIEW_UV 5
#define VIEW_BASE_COLOR 6
#define VIEW_GEOMETRIC_NORMAL 7
#define VIEW_TANGENT 8
#define VIEW_BITANGENT 9
#define VIEW_AO 10
#define VIEW_HEIGHT 11
#define VIEW_TBN 12

#define DISPLACEMENT_OFF 0
#define DISPLACEMENT_VERTEX 1
#define DISPLACEMENT_TESSELLATED 2

struct Light {
    vec4 position;  // view space; w = 0: directional, xyz = unit direction towards the light
    vec4 color;     // rgb = colour × intensity; w = 1: falls off with 1/d²
    vec4 spot;      // xyz = cone axis (view space, from the light outwards); w = cone scale, 0 = not a spot
    vec4 params;    // x = cone offset, y = range (0 = unbounded), z = shadow layer (sun/spot: of
                    // u_shadow_maps, point: cube of u_point_shadow_maps), -1 = no shadow
};

layout(std140, binding = 0) uniform Frame {
    mat4 u_view;
    mat4 u_projection;
    vec4 u_ambient;       // rgb = ambient colour × intensity
    ivec4 u_frame_params; // x = view mode, y = light count, z = 1 if the view shows data
    vec4 u_viewport;      // xy = output size (px), z = tessellated edge target (px), w = TBN line length
    Light u_lights[MAX_LIGHTS];
    vec4 u_display;       // x = exposure factor 2^stops, y = tone mapper (TONEMAP_*, include/tonemap.glsl),
                          // zw = Filmic's log2 shaper range when y = TONEMAP_FILMIC
    // Sun and spot shadows, per layer of u_shadow_maps: view space → the layer's texture space
    // ([0,1]³ inside the map), and x = depth bias, y = normal offset (view units; per unit of
    // distance from the light when w = 1, a perspective map), z = PCF radius (texels).
    mat4 u_shadow_matrices[MAX_SHADOWED_LIGHTS];
    vec4 u_shadow_params[MAX_SHADOWED_LIGHTS];
    // Point shadows, per cube of u_point_shadow_maps (faces along the view space axes, centred on
    // the light): x = near, y = far plane of the faces, z = PCF radius (texels), w = normal
    // offset per unit of distance.
    vec4 u_point_shadow_params[MAX_SHADOWED_LIGHTS];
};

// The material maps, in eclat::MapKind order; each has its own slot in u_material_maps.
#define MAP_BASE_COLOR 0
#define MAP_OCCLUSION 1
#define MAP_NORMAL 2
#define MAP_HEIGHT 3
#define MAP_EMISSIVE 4
#define MAP_COUNT 5

// One material map as the shaders see it (eclat::MapBlock).
struct MaterialMap {
    ivec4 state;           // x = 1 where bound and on; y = UV set (0 or 1)
    vec4 uv_transform[2];  // two rows of an affine UV transform (identity unless the glTF says so)
};

layout(std140, binding = 1) uniform Object {
    mat4 u_model_view;
    mat4 u_normal_matrix;     // inverse-transpose of model-view (upper 3×3 used)
    vec4 u_base_color_factor; // linear RGBA
    vec4 u_phong;             // x = k_a, y = k_d, z = k_s, w = shininess
    vec4 u_map_params;        // x occlusionStrength, y normalScale, z heightScale, w heightOffset
    ivec4 u_mode;             // x displacement mode, y alpha mode, z 1 = instanced, w entity index + 1 (editor_id.frag)
    vec4 u_specular;          // x specular tint: specular colour = mix(white, C_mat, tint)
    vec4 u_emissive;          // rgb linear emission (factor × map), a = alpha cutoff
    MaterialMap u_material_maps[MAP_COUNT];
    // Skins and morph targets (include/deform.glsl): x = joint count (0 = not skinned), y = 1
    // with JOINTS_1/WEIGHTS_1, z = morph target count, w = vertex count (the morph texel stride).
    ivec4 u_deform;
};

int map_uv_set(int map) { return u_material_maps[map].state.y; }

#define ALPHA_OPAQUE 0
#define ALPHA_MASK 1
#define ALPHA_BLEND 2

// What a draw uses. A shader variant (engine/render/frame/shader_variant.hpp) is compiled with
// ECLAT_VARIANT_OBJECT and the draw's features as constants, which equal what the ObjectBlock
// says for every draw that program is used for: each accessor folds to a constant and the code
// behind a feature that is off is never compiled (llvmpipe would run both sides of a branch on
// a uniform). Without it (the all-features program) they read the block, as one program for all.
#ifdef ECLAT_VARIANT_OBJECT
bool map_on(int map) { return ((ECLAT_MAPS >> map) & 1) != 0; }
int alpha_mode() { return ECLAT_ALPHA_MODE; }
int displacement_mode() { return ECLAT_DISPLACEMENT; }
bool instanced() { return ECLAT_INSTANCED != 0; }
bool skinned() { return ECLAT_SKINNED != 0; }
bool eight_influences() { return ECLAT_EIGHT_INFLUENCES != 0; }
bool morphed() { return ECLAT_MORPHED != 0; }
bool uv0_identity() { return ECLAT_UV0_IDENTITY != 0; }
#else
bool map_on(int map) { return u_material_maps[map].state.x != 0; }
int alpha_mode() { return u_mode.y; }
int displacement_mode() { return u_mode.x; }
bool instanced() { return u_mode.z != 0; }
bool skinned() { return u_deform.x > 0; }
bool eight_influences() { return u_deform.y != 0; }
bool morphed() { return true; }  // the loop runs u_deform.z times
bool uv0_identity() { return false; }  // map_uv() reads each map's UV set and transform
#endif

// Fixed texture units: 0 base colour (sRGB), 1 occlusion, 2 normal, 3 height (linear),
// 4 emissive (sRGB); pass inputs from 5 on; the shadow maps on the last two units, so their
// shadow samplers never share a unit with a sampler2D (a draw error in GL).
#define UNIT_BASE_COLOR 0
#define UNIT_OCCLUSION 1
#define UNIT_NORMAL 2
#define UNIT_HEIGHT 3
#define UNIT_EMISSIVE 4
#define UNIT_PASS_INPUT0 5
#define UNIT_SHADOW_MAPS 14        // sampler2DArrayShadow: sun and spot lights
#define UNIT_POINT_SHADOW_MAPS 15  // samplerCubeArrayShadow: point lights
// Skinning and morphing (include/deform.glsl): the draw's joint matrices (4 RGBA32F texels
// each) followed by its morph weights (4 per texel); the mesh's morph deltas.
#define UNIT_JOINT_MATRICES 12
#define UNIT_MORPH_TARGETS 13
// Filmic's tables (sampler3D, include/tonemap.glsl): the first unit no pass input reaches in the
// shipped graphs (inputs 5–10 at most).
#define UNIT_FILMIC_LUT 11

// Vertex inputs.
#define ATTR_POSITION 0
#define ATTR_NORMAL 1
#define ATTR_TANGENT 2
#define ATTR_UV0 3
#define ATTR_UV1 4
#define ATTR_COLOR 5
#define ATTR_INSTANCE0 6  // mat4 per instance, columns at 6..9
#define ATTR_JOINTS0 11   // uvec4 joint indices (glTF JOINTS_0), skinned meshes only
#define ATTR_WEIGHTS0 12
#define ATTR_JOINTS1 13
#define ATTR_WEIGHTS1 14
#define ATTR_DISPLACEMENT_NORMAL 10  // normal averaged over coincident positions: height maps move along it

#endif
