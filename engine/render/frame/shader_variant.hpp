#pragma once
// Shader variants: which compiled program of a pass a draw needs. On llvmpipe a fragment runs
// both sides of every branch and every loop to its uniform count, so one program for every
// material and light set pays for all of them. A variant key names the features a draw uses
// (the object part, from its ObjectBlock) and the frame's light set and view (the frame part,
// from the FrameBlock); ProgramCache compiles one program per key it is asked for, with the key
// as #defines (variant_defines()) that the shaders fold to constants
// (shaders/include/interface.glsl, lighting.glsl). Every constant equals what the blocks say for
// every draw that uses it, so a variant computes what the all-features program computes.
#include <cstdint>
#include <map>
#include <string>

#include "render/frame/shader_interface.hpp"

namespace eclat {

using VariantKey = std::uint64_t;

namespace variant {
// Object part: bits 0-4 the maps on (MapKind order), 5-6 alpha mode, 7-8 displacement mode,
// 9 instanced, 10 skinned, 11 eight influences (JOINTS_1), 12 morph targets, 13 every map on
// samples UV set 0 through the identity transform.
inline constexpr VariantKey kMapsMask = 0x1Fu;
inline constexpr int kAlphaShift = 5;
inline constexpr int kDisplacementShift = 7;
inline constexpr VariantKey kInstanced = 1u << 9;
inline constexpr VariantKey kSkinned = 1u << 10;
inline constexpr VariantKey kEightInfluences = 1u << 11;
inline constexpr VariantKey kMorphed = 1u << 12;
inline constexpr VariantKey kUv0Identity = 1u << 13;
inline constexpr VariantKey kObjectBits = (1u << 14) - 1;
// Frame part: bits 16-19 the light count, then 4 bits per light slot (LIGHT_* in lighting.glsl:
// 1 positional, 2 spot, 4 layer shadow, 8 cube shadow), bit 52 the lit view, bits 53-55 the
// tone mapper (TONEMAP_* in tonemap.glsl), bit 56 a data view (FrameBlock params.z), bit 57 an
// exposure factor of exactly 1 (0 stops, the default: display.x).
inline constexpr int kLightCountShift = 16;
inline constexpr int kLightSlotShift = 20;
inline constexpr VariantKey kLitView = 1ull << 52;
inline constexpr VariantKey kLightBits = ((1ull << 36) - 1) << kLightCountShift;
inline constexpr int kToneMapperShift = 53;
inline constexpr VariantKey kDataView = 1ull << 56;
inline constexpr VariantKey kUnitExposure = 1ull << 57;
inline constexpr VariantKey kDisplayBits = (7ull << kToneMapperShift) | kDataView | kUnitExposure;
// Which parts the key carries (a fullscreen pass has no object; a program may read only some),
// and whether the program takes its tessellation stages.
inline constexpr VariantKey kHasObject = 1ull << 62;
inline constexpr VariantKey kHasLights = 1ull << 61;
inline constexpr VariantKey kHasView = 1ull << 60;
inline constexpr VariantKey kTessellationStages = 1ull << 59;
inline constexpr VariantKey kHasDisplay = 1ull << 58;

inline constexpr int kLightPositional = 1;
inline constexpr int kLightSpot = 2;
inline constexpr int kLightLayerShadow = 4;
inline constexpr int kLightCubeShadow = 8;
}  // namespace variant

// The features of one draw, read from the block it draws with (maps on, alpha and displacement
// mode, instancing, skin, JOINTS_1, morph targets, and whether every map on reads UV set 0
// untransformed: the transform's rows exactly (1, 0, 0) and (0, 1, 0)).
VariantKey object_variant(const ObjectBlock& block);

// What a depth-only (light-view) pass depends on of `object`: the base colour map only for a
// masked material, the height map only when it displaces; the rest of the shading is not drawn.
VariantKey depth_variant(VariantKey object);

// The frame's light set (count, each slot's kind and shadow kind, as the shaders test them:
// position.w, spot.w, params.z), whether the view is the lit one, and the display: the tone
// mapper (display.y, as tonemap.glsl rounds it; a value that names none is "none", which is
// what tone_map() does with it), whether the view shows data (params.z), and whether the
// exposure factor (display.x) is exactly 1: any other exposure stays a uniform, so moving it
// compiles nothing, but the default's multiply by 1 (exact, so leaving it out changes no value)
// cost ~4 % of phong.json's direct frame on llvmpipe (bench/README.md, session 11).
VariantKey frame_variant(const FrameBlock& block);

// Which parts of a key a program's shaders read (ProgramCache finds out from their source).
struct VariantParts {
    bool object = false;  // ECLAT_VARIANT_OBJECT: interface.glsl's feature accessors
    bool lights = false;  // ECLAT_VARIANT_LIGHTS: lighting.glsl's light slots
    bool view = false;    // ECLAT_VIEW_LIT: the lit view without the debug views' switch
    bool display = false; // ECLAT_VARIANT_DISPLAY: tonemap.glsl's tone mapper and data-view flag
};

// `key` reduced to what a program with `parts` reads; 0 when it reads nothing the key carries,
// which means the all-features program.
VariantKey reduce_variant(VariantKey key, VariantParts parts);

// The #defines of a reduced key (empty for 0). The tessellation stages are the cache's to add.
std::map<std::string, std::string> variant_defines(VariantKey key);

// Readable form for messages and tests, e.g. "maps=base|normal alpha=mask lights=2[dir,point+cube] lit".
std::string describe_variant(VariantKey key);

}  // namespace eclat
