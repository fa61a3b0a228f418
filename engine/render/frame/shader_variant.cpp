#include "render/frame/shader_variant.hpp"

namespace eclat {

using namespace variant;

namespace {

constexpr VariantKey bit(MapKind map) { return VariantKey{1} << static_cast<int>(map); }
constexpr int kAlphaMask = 1;  // ALPHA_MASK, the only alpha mode that changes depth
const char* const kMapNames[kMapCount] = {"base", "occlusion", "normal", "height", "emissive"};
const char* const kToneMapperNames[8] = {"none", "neutral", "aces", "agx", "filmic", "?", "?", "?"};
constexpr int kToneMapperCount = 5;  // TONEMAP_NONE … TONEMAP_FILMIC

}  // namespace

VariantKey object_variant(const ObjectBlock& block) {
    VariantKey key = kHasObject;
    for (int k = 0; k < kMapCount; ++k)
        if (block.maps[k].state.x != 0) key |= VariantKey{1} << k;
    key |= static_cast<VariantKey>(block.mode.y & 3) << kAlphaShift;
    key |= static_cast<VariantKey>(block.mode.x & 3) << kDisplacementShift;
    if (block.mode.z != 0) key |= kInstanced;
    if (block.deform.x > 0) key |= kSkinned;
    if (block.deform.y != 0) key |= kEightInfluences;
    if (block.deform.z > 0) key |= kMorphed;
    bool uv0_identity = true;
    for (const MapBlock& map : block.maps) {
        const glm::vec4& r0 = map.uv_transform[0];
        const glm::vec4& r1 = map.uv_transform[1];
        const bool identity = r0.x == 1.0f && r0.y == 0.0f && r0.z == 0.0f && r1.x == 0.0f && r1.y == 1.0f && r1.z == 0.0f;
        if (map.state.x != 0 && (map.state.y != 0 || !identity)) uv0_identity = false;
    }
    if (uv0_identity) key |= kUv0Identity;
    return key;
}

VariantKey depth_variant(VariantKey object) {
    const VariantKey alpha = (object >> kAlphaShift) & 3;
    const VariantKey displacement = (object >> kDisplacementShift) & 3;
    VariantKey key = object & ~(kMapsMask | (VariantKey{3} << kAlphaShift));
    if (alpha == kAlphaMask) key |= (object & bit(MapKind::base_color)) | (alpha << kAlphaShift);
    if (displacement != 0) key |= object & bit(MapKind::height);
    if ((key & kMapsMask) == 0) key &= ~kUv0Identity;  // no map left to sample: one program either way
    return key;
}

VariantKey frame_variant(const FrameBlock& block) {
    VariantKey key = kHasLights | kHasView;
    const int count = block.params.y < 0 ? 0 : block.params.y > kMaxLights ? kMaxLights : block.params.y;
    key |= static_cast<VariantKey>(count) << kLightCountShift;
    for (int i = 0; i < count; ++i) {
        const LightBlock& light = block.lights[i];
        const bool positional = light.position.w != 0.0f;
        const bool spot = light.spot.w != 0.0f;
        int code = (positional ? kLightPositional : 0) | (spot ? kLightSpot : 0);
        // As lighting.glsl's shadow_visibility(): a negative layer is no shadow, a point light
        // (positional without a cone) has a cube, the others a layer.
        if (static_cast<int>(light.params.z) >= 0) code |= positional && !spot ? kLightCubeShadow : kLightLayerShadow;
        key |= static_cast<VariantKey>(code) << (kLightSlotShift + 4 * i);
    }
    if (block.params.x == 0) key |= kLitView;  // VIEW_LIT
    key |= kHasDisplay;
    // As tonemap.glsl: int(u_display.y + 0.5), where any value but 1-4 clamps like "none".
    const float mapper = block.display.y + 0.5f;
    if (mapper >= 1.0f && mapper < static_cast<float>(kToneMapperCount))
        key |= static_cast<VariantKey>(static_cast<int>(mapper)) << kToneMapperShift;
    if (block.params.z != 0) key |= kDataView;
    if (block.display.x == 1.0f) key |= kUnitExposure;
    return key;
}

VariantKey reduce_variant(VariantKey key, VariantParts parts) {
    VariantKey out = 0;
    if (parts.object && (key & kHasObject)) out |= kHasObject | (key & kObjectBits);
    if (parts.lights && (key & kHasLights)) out |= kHasLights | (key & kLightBits);
    if (parts.view && (key & kHasView)) out |= kHasView | (key & kLitView);
    if (parts.display && (key & kHasDisplay)) out |= kHasDisplay | (key & kDisplayBits);
    if (out != 0) out |= key & kTessellationStages;
    return out;
}

std::map<std::string, std::string> variant_defines(VariantKey key) {
    std::map<std::string, std::string> d;
    if (key & kHasObject) {
        d["ECLAT_VARIANT_OBJECT"] = "1";
        d["ECLAT_MAPS"] = std::to_string(key & kMapsMask);
        d["ECLAT_ALPHA_MODE"] = std::to_string((key >> kAlphaShift) & 3);
        d["ECLAT_DISPLACEMENT"] = std::to_string((key >> kDisplacementShift) & 3);
        d["ECLAT_INSTANCED"] = key & kInstanced ? "1" : "0";
        d["ECLAT_SKINNED"] = key & kSkinned ? "1" : "0";
        d["ECLAT_EIGHT_INFLUENCES"] = key & kEightInfluences ? "1" : "0";
        d["ECLAT_MORPHED"] = key & kMorphed ? "1" : "0";
        d["ECLAT_UV0_IDENTITY"] = key & kUv0Identity ? "1" : "0";
    }
    if (key & kHasLights) {
        const int count = static_cast<int>((key >> kLightCountShift) & 0xF);
        d["ECLAT_VARIANT_LIGHTS"] = "1";
        d["ECLAT_LIGHT_COUNT"] = std::to_string(count);
        for (int i = 0; i < count; ++i)
            d["ECLAT_LIGHT" + std::to_string(i)] = std::to_string((key >> (kLightSlotShift + 4 * i)) & 0xF);
    }
    if ((key & kHasView) && (key & kLitView)) d["ECLAT_VIEW_LIT"] = "1";
    if (key & kHasDisplay) {
        d["ECLAT_VARIANT_DISPLAY"] = "1";
        d["ECLAT_TONEMAP"] = std::to_string((key >> kToneMapperShift) & 7);
        d["ECLAT_DATA_VIEW"] = key & kDataView ? "1" : "0";
        if (key & kUnitExposure) d["ECLAT_UNIT_EXPOSURE"] = "1";
    }
    return d;
}

std::string describe_variant(VariantKey key) {
    if (key == 0) return "all features";
    std::string out;
    auto add = [&](const std::string& s) { out += (out.empty() ? "" : " ") + s; };
    if (key & kHasObject) {
        std::string maps;
        for (int k = 0; k < kMapCount; ++k)
            if (key & (VariantKey{1} << k)) maps += (maps.empty() ? "" : "|") + std::string(kMapNames[k]);
        add("maps=" + (maps.empty() ? std::string("none") : maps));
        static const char* const alpha[] = {"opaque", "mask", "blend", "?"};
        static const char* const displacement[] = {"off", "vertex", "tessellated", "?"};
        add(std::string("alpha=") + alpha[(key >> kAlphaShift) & 3]);
        add(std::string("displacement=") + displacement[(key >> kDisplacementShift) & 3]);
        if (key & kInstanced) add("instanced");
        if (key & kSkinned) add(key & kEightInfluences ? "skinned8" : "skinned");
        if (key & kMorphed) add("morphed");
        if (key & kUv0Identity) add("uv0");
    }
    if (key & kHasLights) {
        const int count = static_cast<int>((key >> kLightCountShift) & 0xF);
        std::string slots;
        for (int i = 0; i < count; ++i) {
            const int code = static_cast<int>((key >> (kLightSlotShift + 4 * i)) & 0xF);
            std::string s = code & kLightSpot ? "spot" : code & kLightPositional ? "point" : "sun";
            if (code & kLightLayerShadow) s += "+layer";
            if (code & kLightCubeShadow) s += "+cube";
            slots += (slots.empty() ? "" : ",") + s;
        }
        add("lights=" + std::to_string(count) + "[" + slots + "]");
    }
    if (key & kHasView) add(key & kLitView ? "lit" : "any-view");
    if (key & kHasDisplay)
        add(std::string("tonemap=") + kToneMapperNames[(key >> kToneMapperShift) & 7] + (key & kDataView ? " data" : "") +
            (key & kUnitExposure ? " exposure=1" : ""));
    if (key & kTessellationStages) add("tessellated-stages");
    return out;
}

}  // namespace eclat
