// Shadow maps of every kind of light, checked against the geometry on the CPU: a box above (or on)
// a plane, lit by a sun (2D map layer, orthographic), a spot (2D layer, perspective) and point
// lights (cube-map array). For every pixel that sees the plane the test casts the ray from the
// plane point to each light through the box: a light whose ray certainly hits it adds nothing,
// one whose ray certainly misses adds its full Phong diffuse term, within 1/255 in linear light;
// pixels within a margin of a footprint's edge (PCF's soft edge) are not judged.
#include "render_fixture.hpp"

#include <fstream>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include "render/frame/frame_builder.hpp"

namespace eclat::test {
namespace {

constexpr glm::ivec2 kSize{257, 257};
const glm::vec3 kMaterial{0.8f, 0.5f, 0.3f};
const glm::vec3 kAmbient{0.3f, 0.35f, 0.4f};
const PhongParameters kDiffuseOnly{0.2f, 0.7f, 0.0f, 8.0f};  // no specular: no view dependence
constexpr float kPlaneHalf = 3.0f;                           // the plane is 6 × 6 at z = 0, facing +z
// Half the width of a footprint's edge left unjudged: PCF's 4×4 texel footprint plus the normal
// offset, a few millimetres with the shipped 2048² maps and 1024² cube faces, well inside this.
constexpr float kEdgeMargin = 0.03f;

struct Box {
    glm::vec3 lo, hi;
};

// Where the segment o + t·d, t ∈ (t0, t1), first enters `box` (slab test), if it does.
bool segment_hits(const Box& box, glm::vec3 o, glm::vec3 d, float t0, float t1) {
    for (int a = 0; a < 3; ++a) {
        if (std::abs(d[a]) < 1e-9f) {
            if (o[a] < box.lo[a] || o[a] > box.hi[a]) return false;
            continue;
        }
        float ta = (box.lo[a] - o[a]) / d[a], tb = (box.hi[a] - o[a]) / d[a];
        t0 = std::max(t0, std::min(ta, tb));
        t1 = std::min(t1, std::max(ta, tb));
    }
    return t0 < t1;
}

Box grown(const Box& b, float by) { return {b.lo - glm::vec3(by), b.hi + glm::vec3(by)}; }

struct TestLight {
    Light light;
    glm::vec3 position{0.0f};  // point and spot lights
};

TestLight sun_light(glm::vec3 direction) {
    TestLight t;
    t.light.type = LightType::directional;
    t.light.direction = glm::normalize(direction);
    t.light.cast_shadows = true;
    return t;
}

TestLight point_light(glm::vec3 position) {
    TestLight t;
    t.light.type = LightType::point;
    t.position = position;
    t.light.cast_shadows = true;
    return t;
}

TestLight spot_light(glm::vec3 position, glm::vec3 target, float inner_degrees, float outer_degrees) {
    TestLight t;
    t.light.type = LightType::spot;
    t.position = position;
    t.light.direction = glm::normalize(target - position);
    t.light.inner_cone = glm::radians(inner_degrees);
    t.light.outer_cone = glm::radians(outer_degrees);
    t.light.cast_shadows = true;
    return t;
}

// The light's unshadowed diffuse term at plane point p (N = +z), as lighting.glsl computes it.
glm::vec3 diffuse_at(const TestLight& t, glm::vec3 p) {
    const Light& l = t.light;
    glm::vec3 L = l.type == LightType::directional ? -l.direction : glm::normalize(t.position - p);
    glm::vec3 c_light = l.color * l.intensity;
    if (l.type == LightType::spot) {
        float cos_theta = glm::dot(-L, l.direction);
        float a = std::clamp((cos_theta - std::cos(l.outer_cone)) / (std::cos(l.inner_cone) - std::cos(l.outer_cone)), 0.0f,
                             1.0f);
        c_light *= a * a;
    }
    return kDiffuseOnly.kd * std::max(L.z, 0.0f) * kMaterial * c_light;
}

enum class Reach { lit, shadowed, unsure };

// Whether the light reaches plane point p past `box`: certain only outside kEdgeMargin of the
// footprint's edge.
Reach reach(const TestLight& t, glm::vec3 p, const std::optional<Box>& box) {
    if (!box) return Reach::lit;
    const bool sun = t.light.type == LightType::directional;
    const glm::vec3 d = sun ? -t.light.direction : t.position - p;
    const float t1 = sun ? 100.0f : 1.0f;
    if (!segment_hits(grown(*box, kEdgeMargin), p, d, 1e-4f, t1)) return Reach::lit;
    if (segment_hits(grown(*box, -kEdgeMargin), p, d, 1e-4f, t1)) return Reach::shadowed;
    return Reach::unsure;
}

struct ShadowScene {
    Scene scene;
    std::vector<TestLight> lights;
    std::optional<Box> box;
};

Material diffuse_material() {
    Material m;
    m.base_color = glm::vec4(kMaterial, 1.0f);
    m.phong = kDiffuseOnly;
    return m;
}

ShadowScene make_scene(const std::vector<TestLight>& lights, std::optional<Box> box, float light_intensity = 1.0f) {
    ShadowScene s;
    s.scene = empty_scene();
    s.scene.ambient = {kAmbient, 1.0f};
    add_mesh(s.scene, make_plane(2.0f * kPlaneHalf, 2.0f * kPlaneHalf), diffuse_material());
    if (box) {
        glm::vec3 size = box->hi - box->lo;
        Entity e = add_mesh(s.scene, make_cube(1.0f), diffuse_material(), 0.5f * (box->lo + box->hi));
        s.scene.world.get<Transform>(e).scale = size;
    }
    s.box = box;
    for (TestLight t : lights) {
        t.light.intensity = light_intensity;
        add_light(s.scene, t.light, t.position);
        s.lights.push_back(t);
    }
    return s;
}

RenderedImage render_with(ShadowScene& s, const std::string& pipeline, bool shadows = true) {
    update_world_transforms(s.scene.world);
    OffscreenRequest request;
    request.size = kSize;
    request.want_linear = true;
    request.frame.shadows = shadows;
    request.pipeline = source_path("scenes/pipelines/" + pipeline + ".json");
    return shared_renderer().render(s.scene, request);
}

// The plane point pixel (x, y) sees, or nullopt where it sees nothing or the box (grown by
// `box_margin`, so that a pixel whose footprint may touch the box is left out too).
std::optional<glm::vec3> plane_point(const ShadowScene& s, int x, int y, float box_margin = 0.02f) {
    const glm::mat4 inverse = glm::inverse(camera_projection(s.scene.camera, kSize) * camera_view(s.scene.camera));
    glm::vec2 ndc((x + 0.5f) / kSize.x * 2.0f - 1.0f, 1.0f - (y + 0.5f) / kSize.y * 2.0f);  // row 0 is the top
    glm::vec4 near_point = inverse * glm::vec4(ndc, -1.0f, 1.0f), far_point = inverse * glm::vec4(ndc, 1.0f, 1.0f);
    glm::vec3 o = glm::vec3(near_point) / near_point.w, d = glm::vec3(far_point) / far_point.w - o;
    if (d.z >= 0.0f) return std::nullopt;
    float t = -o.z / d.z;
    glm::vec3 p = o + t * d;
    if (std::abs(p.x) > kPlaneHalf || std::abs(p.y) > kPlaneHalf) return std::nullopt;
    if (s.box && segment_hits(grown(*s.box, box_margin), o, d, 0.0f, t)) return std::nullopt;
    return p;
}

// Per light, how many pixels it alone was judged shadowed at, and how many pixels were judged.
struct Judged {
    std::vector<int> only_shadowed;
    int shadowed_any = 0, lit_all = 0;
};

Judged expect_analytic(const ShadowScene& s, const RenderedImage& image, const std::string& what) {
    Judged j;
    j.only_shadowed.assign(s.lights.size(), 0);
    int failures = 0;
    for (int y = 0; y < kSize.y; ++y)
        for (int x = 0; x < kSize.x; ++x) {
            auto p = plane_point(s, x, y);
            if (!p) continue;
            glm::vec3 want = kDiffuseOnly.ka * kMaterial * kAmbient;
            int shadowed = 0, last_shadowed = -1;
            bool sure = true;
            for (std::size_t i = 0; i < s.lights.size(); ++i) {
                Reach r = reach(s.lights[i], *p, s.box);
                if (r == Reach::unsure) sure = false;
                if (r == Reach::lit) want += diffuse_at(s.lights[i], *p);
                if (r == Reach::shadowed) ++shadowed, last_shadowed = static_cast<int>(i);
            }
            if (!sure) continue;
            if (shadowed == 1) ++j.only_shadowed[static_cast<std::size_t>(last_shadowed)];
            if (shadowed > 0) ++j.shadowed_any;
            else ++j.lit_all;
            glm::vec3 got = linear_pixel(image, x, y);
            for (int c = 0; c < 3; ++c)
                if (std::abs(got[c] - want[c]) > 1.0f / 255.0f && failures++ < 10)
                    ADD_FAILURE() << what << ": pixel (" << x << ", " << y << ") at plane (" << p->x << ", " << p->y << "), "
                                  << shadowed << " light(s) shadowed: channel " << c << " is " << got[c] << ", want " << want[c];
        }
    EXPECT_EQ(failures, 0) << what << ": pixels off the formula";
    return j;
}

// A box floating above the plane: its shadow lies apart from it.
const Box kFloatingBox{{-0.2f, -0.2f, 0.3f}, {0.2f, 0.2f, 0.7f}};

class ShadowPipeline : public ::testing::TestWithParam<std::string> {};

// Each kind of light alone: inside the predicted footprint ambient only, outside the full term.
TEST_P(ShadowPipeline, EachKindOfLightCastsItsPredictedFootprint) {
    const std::vector<std::pair<std::string, TestLight>> cases = {
        {"sun", sun_light({-1.0f, -0.3f, -1.0f})},
        {"spot", spot_light({1.2f, 0.4f, 2.0f}, {-0.3f, -0.1f, 0.0f}, 35.0f, 50.0f)},
        {"point", point_light({0.6f, 0.3f, 1.5f})},
    };
    for (const auto& [name, light] : cases) {
        ShadowScene s = make_scene({light}, kFloatingBox);
        Judged j = expect_analytic(s, render_with(s, GetParam()), name);
        EXPECT_GT(j.shadowed_any, 200) << name << ": too few pixels judged inside the footprint";
        EXPECT_GT(j.lit_all, 5000) << name << ": too few pixels judged outside it";
    }
}

// Four shadowed lights at once (a sun, a spot and two point lights, so two cubes): each casts
// its own footprint, and every judged pixel sums the lights that reach it.
TEST_P(ShadowPipeline, FourShadowedLightsEachCastTheirOwnShadow) {
    ShadowScene s = make_scene({sun_light({-1.0f, 0.0f, -1.2f}),
                                spot_light({0.0f, 1.4f, 1.8f}, {0.0f, -0.4f, 0.0f}, 40.0f, 55.0f),
                                point_light({-0.9f, 0.0f, 1.4f}), point_light({0.1f, -0.8f, 1.5f})},
                               kFloatingBox, 0.3f);
    Judged j = expect_analytic(s, render_with(s, GetParam()), "four lights");
    for (std::size_t i = 0; i < j.only_shadowed.size(); ++i)
        EXPECT_GT(j.only_shadowed[i], 100) << "light " << i << " casts no footprint of its own";
}

// Acne: a lit plane with nothing above it, the sun at grazing elevations 10°..80° (and a spot
// and a point light low over it): every pixel is the lit formula, none darker.
TEST_P(ShadowPipeline, NoAcneOnALitPlaneAtGrazingAngles) {
    for (int elevation = 10; elevation <= 80; elevation += 10) {
        const float e = glm::radians(static_cast<float>(elevation));
        ShadowScene s = make_scene({sun_light({-std::cos(e), -0.2f * std::cos(e), -std::sin(e)})}, std::nullopt);
        Judged j = expect_analytic(s, render_with(s, GetParam()), "sun at " + std::to_string(elevation) + "°");
        EXPECT_EQ(j.lit_all, kSize.x * kSize.y);
    }
    ShadowScene spot = make_scene({spot_light({2.5f, 0.0f, 0.6f}, {-1.0f, 0.0f, 0.0f}, 60.0f, 80.0f)}, std::nullopt);
    expect_analytic(spot, render_with(spot, GetParam()), "low spot");
    ShadowScene point = make_scene({point_light({1.5f, 0.5f, 0.4f})}, std::nullopt);
    expect_analytic(point, render_with(point, GetParam()), "low point light");
}

// Peter-panning: a box resting on the plane, the sun from +x. Seen from the shadow side, the
// plane pixels right next to the box's base edge are in its shadow: the shadow touches the
// contact, with no lit gap between.
TEST_P(ShadowPipeline, ContactShadowTouchesTheBoxBase) {
    // A cube, and a thin wall (3 cm through), whose shadow is the hard case: at its base the
    // light crosses only the wall's thickness, so a depth bias as large as that lights the plane.
    for (const Box& resting : {Box{{-0.2f, -0.2f, 0.0f}, {0.2f, 0.2f, 0.4f}}, Box{{-0.2f, -0.2f, 0.0f}, {-0.17f, 0.2f, 0.4f}}})
        for (const auto& [name, light] :
             std::vector<std::pair<std::string, TestLight>>{{"sun", sun_light({-1.0f, 0.0f, -1.0f})},
                                                            {"spot",
                                                             spot_light({1.5f, 0.0f, 1.5f}, {-0.2f, 0.0f, 0.0f}, 30.0f, 45.0f)},
                                                            {"point", point_light({1.2f, 0.0f, 1.2f})}}) {
            ShadowScene s = make_scene({light}, resting);
            s.scene.camera.position = {-2.2f, 0.0f, 1.6f};
            s.scene.camera.target = {-0.4f, 0.0f, 0.0f};
            s.scene.camera.up = {0.0f, 0.0f, 1.0f};
            RenderedImage image = render_with(s, GetParam());
        // The centre column runs from the camera's side (bottom) towards the box (top): judge the
        // plane pixels within 0.03 (about 2 pixels here) of the box's base edge at x = −0.2. The
        // box's face there is in its own shadow too, so a pixel straddling both is ambient either way.
            int checked = 0;
            const glm::vec3 ambient = kDiffuseOnly.ka * kMaterial * kAmbient;
            for (int y = 0; y < kSize.y; ++y) {
                auto p = plane_point(s, kSize.x / 2, y, 0.0f);
                if (!p || p->x >= -0.2f || p->x < -0.2f - 0.03f) continue;
                glm::vec3 got = linear_pixel(image, kSize.x / 2, y);
                for (int c = 0; c < 3; ++c)
                    EXPECT_NEAR(got[c], ambient[c], 1.0f / 255.0f)
                        << name << ": plane at x = " << p->x << " next to the contact edge is lit (peter-panning), channel " << c;
                ++checked;
            }
            EXPECT_GE(checked, 1) << name << ": no plane pixel within 0.03 of the contact edge on the centre column";
        }
}

INSTANTIATE_TEST_SUITE_P(Pipelines, ShadowPipeline, ::testing::Values("forward", "deferred"),
                         [](const auto& param_info) { return param_info.param; });

// Forward and deferred read the same maps through the same lighting.glsl: with four shadowed
// lights their linear images agree within 1/255 away from edges (silhouettes and shadow borders,
// where the G-buffer's one sample per pixel meets other geometry than the forward pass's).
TEST(Shadows, ForwardEqualsDeferredWithFourShadowedLights) {
    ShadowScene s = make_scene({sun_light({-1.0f, 0.0f, -1.2f}),
                                spot_light({0.0f, 1.4f, 1.8f}, {0.0f, -0.4f, 0.0f}, 40.0f, 55.0f),
                                point_light({-0.9f, 0.0f, 1.4f}), point_light({0.1f, -0.8f, 1.5f})},
                               kFloatingBox, 0.3f);
    RenderedImage forward = render_with(s, "forward"), deferred = render_with(s, "deferred");
    auto at = [](const RenderedImage& img, int x, int y) {
        return linear_pixel(img, std::clamp(x, 0, kSize.x - 1), std::clamp(y, 0, kSize.y - 1));
    };
    int compared = 0, off = 0;
    for (int y = 0; y < kSize.y; ++y)
        for (int x = 0; x < kSize.x; ++x) {
            bool edge = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    glm::vec3 a = glm::abs(at(forward, x + dx, y + dy) - at(forward, x, y));
                    edge = edge || std::max({a.x, a.y, a.z}) > 24.0f / 255.0f;
                }
            if (edge) continue;
            ++compared;
            glm::vec3 d = glm::abs(at(forward, x, y) - at(deferred, x, y));
            if (std::max({d.x, d.y, d.z}) > 1.0f / 255.0f && off++ < 10)
                ADD_FAILURE() << "pixel (" << x << ", " << y << "): forward and deferred differ by " << std::max({d.x, d.y, d.z});
        }
    EXPECT_EQ(off, 0);
    EXPECT_GT(compared, kSize.x * kSize.y * 9 / 10);
}

// A forward pipeline whose maps are `map_size`² (coarse, so PCF's soft edge spans many pixels),
// its phong program with `defines`; written where the test can read it.
std::filesystem::path coarse_map_pipeline(const std::string& name, int map_size, const std::string& defines) {
    const std::filesystem::path file = std::filesystem::temp_directory_path() / ("eclat-" + name + ".json");
    std::ofstream(file) << R"({
  "resources": {
    "shadow": {"format": "depth32f", "size": [)"
                        << map_size << ", " << map_size << R"(], "layers": 4},
    "hdr": {"format": "rgba16f", "scale": 1.0}, "depth": {"format": "depth32f", "scale": 1.0}
  },
  "programs": {
    "shadow": {"vertex": "phong.vert", "fragment": "shadow.frag"},
    "phong": {"vertex": "phong.vert", "fragment": "phong.frag", "defines": {)"
                        << defines << R"(}},
    "tonemap": {"vertex": "fullscreen.vert", "fragment": "tonemap.frag"}
  },
  "passes": [
    {"name": "shadow-map", "type": "scene", "program": "shadow", "view": "lights", "filter": "shadowCasters",
     "depth": "shadow", "clear": {"depth": 1.0}, "state": {"depthTest": true, "depthWrite": true, "cull": "none"}},
    {"name": "forward", "type": "scene", "program": "phong", "read": [{"resource": "shadow", "sampler": "u_shadow_maps"}],
     "color": ["hdr"], "depth": "depth", "clear": {"color": [0, 0, 0, 1], "depth": 1.0},
     "state": {"depthTest": true, "depthWrite": true, "cull": "back"}},
    {"name": "tonemap", "type": "fullscreen", "program": "tonemap", "read": ["hdr"], "color": ["$output"]}
  ],
  "linearOutput": "hdr"
})";
    return file;
}

// The 2D maps' PCF takes its (2r+1)² bilinear taps in (r+1)² pairs (lighting.glsl): the image
// equals the tap-by-tap sum (ECLAT_PCF_REFERENCE) within 1/255 in linear light, for a sun
// (orthographic map) and a spot (perspective), on maps coarse enough that the soft edges cover
// many pixels. Pixels between lit and the ambient floor are counted so the comparison is not only
// of fully lit and fully dark ones; swapping the pair weights (f for 1 − f) fails it.
TEST(Shadows, PairedPcfTapsEqualTheTapByTapSum) {
    ShadowScene s = make_scene({sun_light({-1.0f, 0.3f, -1.2f}),
                                spot_light({0.3f, 1.2f, 1.8f}, {0.0f, -0.4f, 0.0f}, 40.0f, 55.0f)},
                               kFloatingBox, 0.5f);
    update_world_transforms(s.scene.world);
    auto render_pipeline = [&](const std::filesystem::path& pipeline) {
        OffscreenRequest request;
        request.size = kSize;
        request.want_linear = true;
        request.pipeline = pipeline;
        return shared_renderer().render(s.scene, request);
    };
    RenderedImage paired = render_pipeline(coarse_map_pipeline("pcf-paired", 64, ""));
    RenderedImage reference = render_pipeline(coarse_map_pipeline("pcf-reference", 64, R"("ECLAT_PCF_REFERENCE": "1")"));
    RenderedImage unshadowed = render_with(s, "forward", false);
    ASSERT_EQ(paired.linear_rgba.size(), reference.linear_rgba.size());
    int off = 0, soft = 0;
    for (int y = 0; y < kSize.y; ++y)
        for (int x = 0; x < kSize.x; ++x) {
            glm::vec3 a = linear_pixel(paired, x, y), b = linear_pixel(reference, x, y);
            glm::vec3 lit = linear_pixel(unshadowed, x, y);
            float d = std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
            if (d > 1.0f / 255.0f && off++ < 10)
                ADD_FAILURE() << "pixel (" << x << ", " << y << "): paired taps " << a.x << ", tap by tap " << b.x;
            // Partly shadowed (a soft edge, or one light of the two shadowed): below lit, above ambient.
            if (b.x < lit.x - 4.0f / 255.0f && b.x > kDiffuseOnly.ka * kMaterial.x * kAmbient.x + 4.0f / 255.0f) ++soft;
        }
    EXPECT_EQ(off, 0);
    EXPECT_GT(soft, 200) << "the soft edges must cover many pixels for the comparison to mean something";
}

// --no-shadows (FrameSettings::shadows = false) renders what lights that cast none render; with
// shadows on the same scene differs (the check can fail).
TEST(Shadows, NoShadowsEqualsLightsWithoutShadows) {
    const std::vector<TestLight> lights = {sun_light({-1.0f, 0.0f, -1.2f}), point_light({-0.9f, 0.0f, 1.4f})};
    ShadowScene casting = make_scene(lights, kFloatingBox, 0.5f);
    std::vector<TestLight> quiet = lights;
    for (TestLight& t : quiet) t.light.cast_shadows = false;
    ShadowScene not_casting = make_scene(quiet, kFloatingBox, 0.5f);
    RenderedImage off = render_with(casting, "forward", false), none = render_with(not_casting, "forward"),
                  on = render_with(casting, "forward");
    ASSERT_EQ(off.linear_rgba.size(), none.linear_rgba.size());
    float worst = 0.0f, shadow_difference = 0.0f;
    for (std::size_t i = 0; i < off.linear_rgba.size(); ++i) {
        worst = std::max(worst, std::abs(off.linear_rgba[i] - none.linear_rgba[i]));
        shadow_difference = std::max(shadow_difference, std::abs(on.linear_rgba[i] - none.linear_rgba[i]));
    }
    EXPECT_EQ(worst, 0.0f);
    EXPECT_GT(shadow_difference, 0.1f) << "shadows on should darken the footprints";
}

}  // namespace
}  // namespace eclat::test
