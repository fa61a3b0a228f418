// Éclat against Blender's own Cycles renders of the same scenes (assets/blender/: the .glb files
// Blender 3.4's stock exporter wrote and the Cycles references, made by make_references.py; no
// Blender needed here). Three measures, the issue's:
//   framing   — object-mask IoU ≥ 0.97 (Cycles' alpha from its transparent film; Éclat's
//               base-colour view, whose background stays black);
//   exposure  — mean linear luminance over the pixels both call object within ±20 % of Cycles'
//               (Standard view: sRGB of the linear radiance, both sides);
//   range     — no more saturated object pixels than Cycles has (plus 0.5 % of the mask).
// Phong is no path tracer: no bounced light, hard-edged point shadows, no Fresnel; the tolerances
// say how close that gets (docs/gltf.md, "Matching Blender").
#include "render_fixture.hpp"

#include "scene/gltf_scene.hpp"

namespace eclat::test {
namespace {

float srgb_to_linear(std::uint8_t v) {
    float c = v / 255.0f;
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float luminance(const std::uint8_t* p) {
    return 0.2126f * srgb_to_linear(p[0]) + 0.7152f * srgb_to_linear(p[1]) + 0.0722f * srgb_to_linear(p[2]);
}

struct Comparison {
    double iou = 0, luminance_ratio = 0, eclat_saturated = 0, cycles_saturated = 0;
};

Comparison compare_with_cycles(const std::string& name) {
    const std::filesystem::path dir = source_path("assets/blender");
    ImageData cycles = load_image(dir / (name + ".cycles.png"));
    glm::ivec2 size{cycles.width, cycles.height};
    Scene scene = scene_from_gltf(dir / (name + ".glb"));
    OffscreenRequest request;
    request.size = size;
    RenderedImage lit = shared_renderer().render(scene, request);
    request.frame.view = ViewMode::base_color;
    RenderedImage mask = shared_renderer().render(scene, request);

    std::size_t both = 0, either = 0, solid = 0, eclat_sat = 0, cycles_sat = 0;
    double sum_eclat = 0, sum_cycles = 0;
    for (std::size_t i = 0; i < static_cast<std::size_t>(size.x) * size.y; ++i) {
        const std::uint8_t* c = &cycles.pixels[i * 4];
        const std::uint8_t* e = &lit.rgba8[i * 4];
        const std::uint8_t* m = &mask.rgba8[i * 4];
        bool in_cycles = c[3] >= 128, in_eclat = (m[0] | m[1] | m[2]) != 0;
        both += in_cycles && in_eclat;
        either += in_cycles || in_eclat;
        if (in_eclat && c[3] == 255) {  // fully covered in Cycles: no edge blending in its colour
            ++solid;
            sum_eclat += luminance(e);
            sum_cycles += luminance(c);
            eclat_sat += std::max({e[0], e[1], e[2]}) >= 254;
            cycles_sat += std::max({c[0], c[1], c[2]}) >= 254;
        }
    }
    Comparison r;
    r.iou = either ? double(both) / double(either) : 0.0;
    r.luminance_ratio = sum_cycles > 0 ? sum_eclat / sum_cycles : 0.0;
    r.eclat_saturated = solid ? double(eclat_sat) / double(solid) : 0.0;
    r.cycles_saturated = solid ? double(cycles_sat) / double(solid) : 0.0;
    return r;
}

void expect_matches_cycles(const std::string& name) {
    Comparison r = compare_with_cycles(name);
    ::testing::Test::RecordProperty("iou", std::to_string(r.iou));
    ::testing::Test::RecordProperty("luminance_ratio", std::to_string(r.luminance_ratio));
    ::testing::Test::RecordProperty("saturated", std::to_string(r.eclat_saturated));
    std::printf("%s: IoU %.4f, mean luminance Éclat/Cycles %.3f, saturated %.4f (Cycles %.4f)\n", name.c_str(), r.iou,
                r.luminance_ratio, r.eclat_saturated, r.cycles_saturated);
    EXPECT_GE(r.iou, 0.97) << name << ": framing";
    EXPECT_NEAR(r.luminance_ratio, 1.0, 0.2) << name << ": mean luminance over the objects";
    EXPECT_LE(r.eclat_saturated, r.cycles_saturated + 0.005) << name << ": saturated object pixels";
}

// A 16:9 camera (exported at 1920×1080) rendered at 4:3: Blender's sensor fit keeps its width.
TEST(BlenderReference, PointLight800WattsSixteenByNineCameraAtFourByThree) { expect_matches_cycles("point"); }
// A 4:3 camera at 4:3, a strength-2 sun.
TEST(BlenderReference, SunStrengthTwoFourByThree) { expect_matches_cycles("sun"); }
// A 1000 W spot, 50° cone, 16:9 camera at 16:9.
TEST(BlenderReference, SpotLight1000WattsSixteenByNine) { expect_matches_cycles("spot"); }

}  // namespace
}  // namespace eclat::test
