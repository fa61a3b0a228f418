// The tone-mapping curves' CPU mirror (render/frame/tone_curves.cpp), against closed forms: on the
// grey axis every matrix in ACES and AgX has rows summing to one, so grey stays grey and the
// curve reduces to its scalar formula; Khronos PBR Neutral is the identity (minus its black
// offset) below 0.76 and compresses above. The layering CLI over scene over pass graph, and the
// parsing of the names, are here too. tests/render/tonemap_test.cpp checks the shader against
// this mirror.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/glm.hpp>

#include "graph/tone_mapping.hpp"
#include "render/frame/frame_builder.hpp"
#include "render/frame/tone_curves.hpp"

namespace eclat {
namespace {

void expect_grey(glm::vec3 c, float value, float tolerance) {
    EXPECT_NEAR(c.r, value, tolerance);
    EXPECT_NEAR(c.g, value, tolerance);
    EXPECT_NEAR(c.b, value, tolerance);
}

TEST(ToneCurves, NoneClampsAndNothingElse) {
    glm::vec3 c = tone_map(ToneMapper::none, {0.25f, 1.5f, -0.5f});
    EXPECT_FLOAT_EQ(c.r, 0.25f);
    EXPECT_FLOAT_EQ(c.g, 1.0f);
    EXPECT_FLOAT_EQ(c.b, 0.0f);
}

TEST(ToneCurves, NeutralIsTheIdentityMinusItsOffsetBelowTheKnee) {
    // min channel 0.2 ≥ 0.08: offset 0.04; peak 0.46 < 0.76: no compression.
    glm::vec3 c = tone_map_neutral({0.5f, 0.3f, 0.2f});
    EXPECT_NEAR(c.r, 0.46f, 1e-6f);
    EXPECT_NEAR(c.g, 0.26f, 1e-6f);
    EXPECT_NEAR(c.b, 0.16f, 1e-6f);
    // min channel 0.05 < 0.08: offset x − 6.25x² = 0.034375.
    c = tone_map_neutral({0.05f, 0.5f, 0.5f});
    EXPECT_NEAR(c.r, 0.05f - 0.034375f, 1e-6f);
    EXPECT_NEAR(c.g, 0.5f - 0.034375f, 1e-6f);
}

TEST(ToneCurves, NeutralCompressesGreyAboveTheKneeByItsFormula) {
    // Grey 1: offset 0.04 → peak 0.96; d = 0.24; new peak = 1 − d²/(peak + d − 0.76) = 1 − 0.0576/0.44.
    expect_grey(tone_map_neutral(glm::vec3(1.0f)), 1.0f - 0.0576f / 0.44f, 1e-6f);
    // Towards white as the input grows, never above it, monotonic.
    float previous = 0.0f;
    for (float x = 0.8f; x < 1000.0f; x *= 1.5f) {
        float y = tone_map_neutral(glm::vec3(x)).g;
        EXPECT_GT(y, previous);
        EXPECT_LT(y, 1.0f);
        previous = y;
    }
    EXPECT_GT(previous, 0.999f);
}

float aces_rational(float x) { return (x * (x + 0.0245786f) - 0.000090537f) / (x * (0.983729f * x + 0.4329510f) + 0.238081f); }

TEST(ToneCurves, AcesOnGreyIsHillsRationalFit) {
    for (float x : {0.01f, 0.18f, 0.5f, 1.0f, 2.0f, 4.0f})
        expect_grey(tone_map_aces(glm::vec3(x)), std::min(aces_rational(x), 1.0f), 2e-5f);
    expect_grey(tone_map_aces(glm::vec3(0.0f)), 0.0f, 0.0f);           // the fit dips below 0 there: clamped
    expect_grey(tone_map_aces(glm::vec3(1000.0f)), 1.0f, 0.0f);        // and tends to 1/0.983729: clamped
}

TEST(ToneCurves, AcesDesaturatesBrightColours) {
    // A saturated red: the RRT's saturation matrix lifts the other channels as it brightens.
    glm::vec3 c = tone_map_aces({4.0f, 0.0f, 0.0f});
    EXPECT_GT(c.g, 0.0f);
    EXPECT_GT(c.r, c.g);
}

float agx_grey(float x) {
    float v = std::clamp((std::log2(x) + 12.47393f) / (4.026069f + 12.47393f), 0.0f, 1.0f);
    float p = 15.5f * std::pow(v, 6.0f) - 40.14f * std::pow(v, 5.0f) + 31.96f * std::pow(v, 4.0f) - 6.868f * v * v * v +
              0.4298f * v * v + 0.1191f * v - 0.00232f;
    return std::pow(std::max(p, 0.0f), 2.2f) * (1.6605f - 0.5876f - 0.0728f);  // the Rec.2020 → sRGB row sum
}

TEST(ToneCurves, AgxOnGreyIsTheLogEncodedSigmoid) {
    // Middle grey sits at 10/16.5 of the log range (log2(0.18) − log2(0.18 · 2^−10) = 10 EV).
    // Tolerance 4e-4: three.js's Rec.2020 matrices are rounded to four decimals, so their row sums
    // are 1 ± 1e-4 and the channels of a grey drift apart by that much near white.
    for (float x : {0.01f, 0.18f, 1.0f, 4.0f, 16.0f}) expect_grey(tone_map_agx(glm::vec3(x)), std::min(agx_grey(x), 1.0f), 4e-4f);
    EXPECT_NEAR(tone_map_agx(glm::vec3(0.18f)).g, agx_grey(0.18f), 2e-4f);
    EXPECT_GT(agx_grey(0.18f), 0.15f);  // the curve lifts middle grey a little, as Blender's AgX does
    EXPECT_LT(agx_grey(0.18f), 0.25f);
}

TEST(ToneCurves, EveryCurveStaysInTheDisplayRange) {
    for (ToneMapper m : {ToneMapper::none, ToneMapper::neutral, ToneMapper::aces, ToneMapper::agx})
        for (float x : {0.0f, 1e-4f, 0.5f, 3.0f, 1e4f})
            for (glm::vec3 c : {glm::vec3(x), glm::vec3(x, 0.0f, 0.0f), glm::vec3(0.0f, x, 0.5f * x)}) {
                glm::vec3 y = tone_map(m, c);
                EXPECT_GE(glm::min(y.r, glm::min(y.g, y.b)), 0.0f) << tone_mapper_name(m) << " at " << x;
                EXPECT_LE(glm::max(y.r, glm::max(y.g, y.b)), 1.0f) << tone_mapper_name(m) << " at " << x;
            }
}

TEST(ToneCurves, ExposureIsInStops) {
    // +1 stop doubles the linear value before the curve.
    glm::vec3 a = display_encode(glm::vec3(0.1f), 1.0f, ToneMapper::none);
    glm::vec3 b = linear_to_srgb(glm::vec3(0.2f));
    EXPECT_FLOAT_EQ(a.r, b.r);
    EXPECT_FLOAT_EQ(display_block({-2.0f, ToneMapper::agx}).x, 0.25f);
    EXPECT_FLOAT_EQ(display_block({-2.0f, ToneMapper::agx}).y, 3.0f);
    EXPECT_FLOAT_EQ(display_block({}).x, 1.0f);  // the lab's default: no exposure, clamp
    EXPECT_FLOAT_EQ(display_block({}).y, 0.0f);
}

TEST(ToneMapping, NamesRoundTrip) {
    for (const auto& n : tone_mapper_names()) EXPECT_EQ(tone_mapper_name(*parse_tone_mapper(n)), n);
    EXPECT_FALSE(parse_tone_mapper("Neutral"));
}

TEST(ToneMapping, CommandLineOverSceneOverPassGraph) {
    Scene scene;
    FrameSettings settings;
    DisplaySettings graph{1.0f, ToneMapper::aces};
    Frame f = build_frame(scene, settings, {64, 64}, std::nullopt, graph);
    EXPECT_FLOAT_EQ(f.camera.display.x, 2.0f);
    EXPECT_FLOAT_EQ(f.camera.display.y, float(ToneMapper::aces));
    scene.display.tonemap = ToneMapper::neutral;  // the scene overrides the graph's curve only
    f = build_frame(scene, settings, {64, 64}, std::nullopt, graph);
    EXPECT_FLOAT_EQ(f.camera.display.x, 2.0f);
    EXPECT_FLOAT_EQ(f.camera.display.y, float(ToneMapper::neutral));
    settings.display.exposure = -1.0f;  // the command line overrides the exposure
    settings.display.tonemap = ToneMapper::none;
    f = build_frame(scene, settings, {64, 64}, std::nullopt, graph);
    EXPECT_FLOAT_EQ(f.camera.display.x, 0.5f);
    EXPECT_FLOAT_EQ(f.camera.display.y, float(ToneMapper::none));
}

}  // namespace
}  // namespace eclat
