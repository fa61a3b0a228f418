// Variant keys (render/frame/shader_variant.hpp): what a draw's ObjectBlock and the frame's
// FrameBlock turn into, and the #defines the shaders fold to constants. The rendering side (a
// variant draws what the all-features program draws) is tests/render/shader_variants_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "render/frame/object_block.hpp"
#include "render/frame/shader_variant.hpp"

namespace eclat {
namespace {

LightBlock light(float position_w, float spot_w, float layer) {
    LightBlock l{};
    l.position = glm::vec4(0, 1, 0, position_w);
    l.spot = glm::vec4(0, -1, 0, spot_w);
    l.params = glm::vec4(0, 0, layer, 0);
    return l;
}

TEST(ShaderVariant, EachLightSlotGetsTheKindAndShadowTheShaderWouldTest) {
    FrameBlock frame{};
    frame.params = glm::ivec4(0, 6, 0, 0);
    frame.lights[0] = light(0.0f, 0.0f, -1.0f);  // sun
    frame.lights[1] = light(0.0f, 0.0f, 0.0f);   // sun, layer 0
    frame.lights[2] = light(1.0f, 0.0f, -1.0f);  // point
    frame.lights[3] = light(1.0f, 0.0f, 1.0f);   // point, cube 1
    frame.lights[4] = light(1.0f, 2.5f, -1.0f);  // spot
    frame.lights[5] = light(1.0f, 2.5f, 2.0f);   // spot, layer 2
    frame.lights[6] = light(1.0f, 0.0f, 3.0f);   // past the count: not in the key
    const auto d = variant_defines(frame_variant(frame));
    EXPECT_EQ(d.at("ECLAT_LIGHT_COUNT"), "6");
    EXPECT_EQ(d.at("ECLAT_LIGHT0"), "0");
    EXPECT_EQ(d.at("ECLAT_LIGHT1"), "4");   // LIGHT_LAYER_SHADOW
    EXPECT_EQ(d.at("ECLAT_LIGHT2"), "1");   // LIGHT_POSITIONAL
    EXPECT_EQ(d.at("ECLAT_LIGHT3"), "9");   // positional + cube
    EXPECT_EQ(d.at("ECLAT_LIGHT4"), "3");   // positional + spot
    EXPECT_EQ(d.at("ECLAT_LIGHT5"), "7");   // positional + spot + layer
    EXPECT_EQ(d.count("ECLAT_LIGHT6"), 0u);
    EXPECT_EQ(d.at("ECLAT_VIEW_LIT"), "1");
    EXPECT_EQ(d.count("ECLAT_VARIANT_OBJECT"), 0u);
    frame.params.x = 4;  // the normal view: the runtime switch stays
    EXPECT_EQ(variant_defines(frame_variant(frame)).count("ECLAT_VIEW_LIT"), 0u);
    // The slot beyond the count changes nothing; a light that changes kind changes the key.
    const VariantKey key = frame_variant(frame);
    frame.lights[6] = light(0.0f, 0.0f, -1.0f);
    EXPECT_EQ(frame_variant(frame), key);
    frame.lights[2].params.z = 0.0f;
    EXPECT_NE(frame_variant(frame), key);
}

TEST(ShaderVariant, TheObjectPartIsWhatTheBlockSays) {
    Material m;
    m.alpha_mode = AlphaMode::mask;
    MapSwitches on;
    on.fill(true);
    ObjectDraw draw = pack_object_block(m, glm::mat4(1.0f), on, std::nullopt, true);  // no maps, instanced
    draw.block.deform = glm::ivec4(20, 1, 2, 100);                                    // skinned, JOINTS_1, morphed
    draw.block.maps[static_cast<int>(MapKind::normal)].state.x = 1;
    auto d = variant_defines(object_variant(draw.block));
    EXPECT_EQ(d.at("ECLAT_MAPS"), "4");
    EXPECT_EQ(d.at("ECLAT_ALPHA_MODE"), "1");
    EXPECT_EQ(d.at("ECLAT_DISPLACEMENT"), "0");
    EXPECT_EQ(d.at("ECLAT_INSTANCED"), "1");
    EXPECT_EQ(d.at("ECLAT_SKINNED"), "1");
    EXPECT_EQ(d.at("ECLAT_EIGHT_INFLUENCES"), "1");
    EXPECT_EQ(d.at("ECLAT_MORPHED"), "1");
    EXPECT_EQ(d.count("ECLAT_VARIANT_LIGHTS"), 0u);
    draw.block.deform = glm::ivec4(0);
    draw.block.mode.z = 0;
    d = variant_defines(object_variant(draw.block));
    EXPECT_EQ(d.at("ECLAT_INSTANCED"), "0");
    EXPECT_EQ(d.at("ECLAT_SKINNED"), "0");
    EXPECT_EQ(d.at("ECLAT_MORPHED"), "0");
}

TEST(ShaderVariant, UvSetZeroUntransformedIsAConstantOnlyWhenEveryMapOnSaysSo) {
    ObjectBlock block{};
    for (auto& map : block.maps) {
        map.uv_transform[0] = glm::vec4(1, 0, 0, 0);
        map.uv_transform[1] = glm::vec4(0, 1, 0, 0);
    }
    block.maps[static_cast<int>(MapKind::base_color)].state = glm::ivec4(1, 0, 0, 0);
    block.maps[static_cast<int>(MapKind::normal)].state = glm::ivec4(1, 0, 0, 0);
    EXPECT_EQ(variant_defines(object_variant(block)).at("ECLAT_UV0_IDENTITY"), "1");
    // A map that is off may say anything.
    block.maps[static_cast<int>(MapKind::emissive)].state = glm::ivec4(0, 1, 0, 0);
    block.maps[static_cast<int>(MapKind::emissive)].uv_transform[0].z = 0.5f;
    EXPECT_EQ(variant_defines(object_variant(block)).at("ECLAT_UV0_IDENTITY"), "1");
    // A map on that reads UV set 1, or through any other transform, keeps the runtime form.
    ObjectBlock uv1 = block;
    uv1.maps[static_cast<int>(MapKind::normal)].state.y = 1;
    EXPECT_EQ(variant_defines(object_variant(uv1)).at("ECLAT_UV0_IDENTITY"), "0");
    for (int component = 0; component < 6; ++component) {
        ObjectBlock moved = block;
        glm::vec4& row = moved.maps[static_cast<int>(MapKind::base_color)].uv_transform[component / 3];
        row[component % 3] += 0.25f;
        EXPECT_EQ(variant_defines(object_variant(moved)).at("ECLAT_UV0_IDENTITY"), "0") << component;
    }
    // A depth variant without maps does not split on it.
    EXPECT_EQ(depth_variant(object_variant(block)), depth_variant(object_variant(uv1)));
}

TEST(ShaderVariant, DepthKeepsOnlyWhatChangesDepth) {
    ObjectBlock block{};
    for (auto& map : block.maps) map.state.x = 1;
    block.mode = glm::ivec4(0, 0, 0, 0);  // opaque, no displacement: no map matters
    EXPECT_EQ(variant_defines(depth_variant(object_variant(block))).at("ECLAT_MAPS"), "0");
    block.mode = glm::ivec4(1, 1, 0, 0);  // masked, vertex displacement: base colour and height
    EXPECT_EQ(variant_defines(depth_variant(object_variant(block))).at("ECLAT_MAPS"), "9");
    block.mode = glm::ivec4(0, 2, 0, 0);  // blended materials cast like opaque ones
    EXPECT_EQ(depth_variant(object_variant(block)), depth_variant(object_variant(ObjectBlock{})));
}

TEST(ShaderVariant, AProgramGetsOnlyThePartsItReads) {
    ObjectBlock block{};
    FrameBlock frame{};
    frame.params = glm::ivec4(0, 1, 0, 0);
    const VariantKey key = object_variant(block) | frame_variant(frame);
    EXPECT_EQ(reduce_variant(key, {}), 0u);  // reads nothing: the all-features program
    EXPECT_EQ(reduce_variant(frame_variant(frame), {true, false, false}), 0u);  // a fullscreen pass's key, an object reader
    const auto lights_only = variant_defines(reduce_variant(key, {false, true, false}));
    EXPECT_EQ(lights_only.count("ECLAT_VARIANT_OBJECT"), 0u);
    EXPECT_EQ(lights_only.count("ECLAT_VIEW_LIT"), 0u);
    EXPECT_EQ(lights_only.at("ECLAT_LIGHT_COUNT"), "1");
    EXPECT_EQ(variant_defines(reduce_variant(key, {true, true, true})).size(), 9u + 3u + 1u);
}

TEST(ShaderVariant, TheDisplayPartIsTheToneMapperTheDataFlagAndAUnitExposureAsTheShaderReadsThem) {
    FrameBlock frame{};
    frame.params = glm::ivec4(0, 1, 0, 0);
    frame.display = glm::vec4(2.0f, 2.0f, 0.0f, 0.0f);  // exposure +1 stop, ACES
    const VariantParts display_only{false, false, false, true};
    auto d = variant_defines(reduce_variant(frame_variant(frame), display_only));
    EXPECT_EQ(d.at("ECLAT_VARIANT_DISPLAY"), "1");
    EXPECT_EQ(d.at("ECLAT_TONEMAP"), "2");
    EXPECT_EQ(d.at("ECLAT_DATA_VIEW"), "0");
    EXPECT_EQ(d.size(), 3u);
    // Any exposure but a factor of exactly 1 is a uniform: it changes no program.
    const VariantKey key = frame_variant(frame);
    frame.display.x = 0.25f;
    EXPECT_EQ(frame_variant(frame), key);
    frame.display.x = std::nextafter(1.0f, 2.0f);
    EXPECT_EQ(frame_variant(frame), key);
    EXPECT_EQ(d.count("ECLAT_UNIT_EXPOSURE"), 0u);
    // 0 stops (the default) is a constant: the shader leaves out its multiply by 1.
    frame.display.x = 1.0f;
    EXPECT_EQ(frame_variant(frame), key | variant::kUnitExposure);
    EXPECT_EQ(variant_defines(reduce_variant(frame_variant(frame), display_only)).at("ECLAT_UNIT_EXPOSURE"), "1");
    EXPECT_NE(describe_variant(frame_variant(frame)).find("exposure=1"), std::string::npos);
    frame.display.x = 0.25f;
    // tone_map() treats a value that names no curve as "none": so does the key.
    for (float y : {0.0f, 0.4f, 7.0f, -1.0f, -0.6f}) {
        frame.display.y = y;
        EXPECT_EQ(variant_defines(frame_variant(frame)).at("ECLAT_TONEMAP"), "0") << y;
    }
    frame.display.y = 3.6f;  // int(3.6 + 0.5) = 4, as in the shader
    EXPECT_EQ(variant_defines(frame_variant(frame)).at("ECLAT_TONEMAP"), "4");
    frame.params.z = 1;  // a data view: written unencoded
    EXPECT_EQ(variant_defines(frame_variant(frame)).at("ECLAT_DATA_VIEW"), "1");
    // A program that does not read the display is not keyed on it.
    EXPECT_EQ(variant_defines(reduce_variant(frame_variant(frame), {false, true, true, false})).count("ECLAT_VARIANT_DISPLAY"),
              0u);
    EXPECT_NE(describe_variant(frame_variant(frame)).find("tonemap=filmic data"), std::string::npos);
}

}  // namespace
}  // namespace eclat
