// The frame builder without GL: lights in scene order, shadow layers ("lights", light:N, the
// limit), cube faces, glTF's
// spot cone, shadow views that contain the scene, draw lists (filters, blended far to near after
// opaque), and the ObjectBlock a material, the map switches and the displacement choice give.
#include "render/frame/frame_builder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include <glm/gtc/matrix_transform.hpp>

#include "core/transform.hpp"
#include "render/frame/draw_list.hpp"
#include "render/frame/lights.hpp"
#include "render/frame/object_block.hpp"
#include "render/frame/shadow_fit.hpp"
#include "scene/bounds.hpp"

using namespace eclat;

namespace {

constexpr glm::ivec2 kOutput{640, 480};

Entity add_light(Scene& scene, Light light, const glm::mat4& world = glm::mat4(1.0f)) {
    Entity e = scene.world.create();
    scene.world.emplace<Light>(e, light);
    scene.world.emplace<WorldTransform>(e, WorldTransform{world});
    return e;
}

Light directional(glm::vec3 colour, bool shadows = false) {
    Light l;
    l.type = LightType::directional;
    l.color = colour;
    l.direction = {0.0f, -1.0f, 0.0f};
    l.cast_shadows = shadows;
    return l;
}

Light spot(float inner, float outer, bool shadows = false) {
    Light l;
    l.type = LightType::spot;
    l.inner_cone = inner;
    l.outer_cone = outer;
    l.direction = {0.0f, -1.0f, 0.0f};
    l.cast_shadows = shadows;
    return l;
}

// A unit cube mesh (bounds only: the frame builder reads nothing else of a mesh).
std::uint32_t add_cube_mesh(Scene& scene) {
    MeshData mesh;
    mesh.bounds_min = glm::vec3(-0.5f);
    mesh.bounds_max = glm::vec3(0.5f);
    scene.meshes.push_back(mesh);
    return static_cast<std::uint32_t>(scene.meshes.size() - 1);
}

std::uint32_t add_material(Scene& scene, AlphaMode alpha) {
    Material m;
    m.alpha_mode = alpha;
    scene.materials.push_back(m);
    return static_cast<std::uint32_t>(scene.materials.size() - 1);
}

Entity add_mesh(Scene& scene, std::uint32_t mesh, std::uint32_t material, glm::vec3 at) {
    Entity e = scene.world.create();
    scene.world.emplace<MeshRenderer>(e, MeshRenderer{mesh, material});
    scene.world.emplace<WorldTransform>(e, WorldTransform{glm::translate(glm::mat4(1.0f), at)});
    return e;
}

}  // namespace

TEST(FrameBuilder, LightsArePackedInSceneOrder) {
    Scene scene;
    scene.camera.position = {0, 0, 5};
    // Entity creation order is scene order; ECS views walk their set back to front.
    for (int i = 0; i < 4; ++i) add_light(scene, directional(glm::vec3(static_cast<float>(i + 1))));
    Frame frame = build_frame(scene, FrameSettings{}, kOutput, std::nullopt);
    EXPECT_EQ(frame.camera.params.y, 4);
    for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(frame.camera.lights[i].color.r, static_cast<float>(i + 1)) << i;
    // Directional: w = 0 and xyz points towards the light, in view space (camera looks down -Z,
    // so world -Y stays -Y and "towards the light" is +Y).
    EXPECT_EQ(frame.camera.lights[0].position, glm::vec4(0, 1, 0, 0));
}

TEST(FrameBuilder, MoreLightsThanTheBlockHoldsAreCut) {
    Scene scene;
    for (int i = 0; i < kMaxLights + 3; ++i) add_light(scene, directional(glm::vec3(static_cast<float>(i))));
    Frame frame = build_frame(scene, FrameSettings{}, kOutput, std::nullopt);
    EXPECT_EQ(frame.camera.params.y, kMaxLights);
    EXPECT_FLOAT_EQ(frame.camera.lights[kMaxLights - 1].color.r, static_cast<float>(kMaxLights - 1));
}

TEST(FrameBuilder, LightNCountsShadowMapCastersInSceneOrder) {
    Scene scene;
    Light point;
    point.type = LightType::point;
    point.cast_shadows = true;  // 0: light:0, a cube
    add_light(scene, point, glm::translate(glm::mat4(1.0f), glm::vec3(0, 2, 0)));
    add_light(scene, directional(glm::vec3(1), false));                                             // 1: casts none
    add_light(scene, spot(0.2f, 0.5f, true), glm::translate(glm::mat4(1.0f), glm::vec3(0, 4, 0)));  // 2: light:1
    add_light(scene, directional(glm::vec3(1), true));                                              // 3: light:2
    const auto lights = collect_lights(scene);
    ASSERT_EQ(lights.size(), 4u);
    EXPECT_EQ(shadow_caster(lights, 4, 0), 0);
    EXPECT_EQ(shadow_caster(lights, 4, 1), 2);
    EXPECT_EQ(shadow_caster(lights, 4, 2), 3);
    EXPECT_EQ(shadow_caster(lights, 4, 3), -1);
    EXPECT_EQ(shadow_caster(lights, 3, 2), -1);  // only the first `usable` lights count
    EXPECT_EQ(shadow_casters(lights, 4), (std::vector<int>{0, 2, 3}));

    add_mesh(scene, add_cube_mesh(scene), add_material(scene, AlphaMode::opaque), glm::vec3(0));
    // light:N: that light alone, in layer 0.
    for (int n : {1, 2}) {
        Frame frame = build_frame(scene, FrameSettings{}, kOutput, ShadowPassRequest{n, {1024, 1024}, 4, 512});
        ASSERT_EQ(frame.shadow_renders.size(), 1u) << n;
        const ShadowRender& r = frame.shadow_renders[0];
        EXPECT_FALSE(r.cube);
        EXPECT_EQ(r.layer, 0);
        for (int i = 0; i < 4; ++i) EXPECT_EQ(frame.camera.lights[i].params.z, i == n + 1 ? 0.0f : -1.0f) << n << " " << i;
        EXPECT_EQ(frame.camera.shadow_params[0].x, n == 2 ? kShadowDepthBias : 0.0f);  // the spot's bias is a distance
        // The shadow matrix takes view space to the rendered map's texture space ([0,1]³).
        const glm::vec4 world_point(0.3f, 0.2f, -0.1f, 1.0f);
        glm::vec4 clip = r.block.projection * r.block.view * world_point;
        glm::vec4 tex = frame.camera.shadow_matrices[0] * frame.camera.view * world_point;
        EXPECT_NEAR(tex.x / tex.w, 0.5f * clip.x / clip.w + 0.5f, 1e-5f);
        EXPECT_NEAR(tex.z / tex.w, 0.5f * clip.z / clip.w + 0.5f, 1e-5f);
        EXPECT_EQ(r.block.params, frame.camera.params);
    }
    // "lights": every caster, the 2D layers in scene order, then the point light's six faces.
    Frame all = build_frame(scene, FrameSettings{}, kOutput, ShadowPassRequest{-1, {1024, 1024}, 4, 512});
    ASSERT_EQ(all.shadow_renders.size(), 8u);
    EXPECT_EQ(all.shadow_cubes, 1);
    EXPECT_EQ(all.dropped_shadows, 0);
    for (std::size_t i = 0; i < 8; ++i) {
        EXPECT_EQ(all.shadow_renders[i].cube, i >= 2) << i;
        EXPECT_EQ(all.shadow_renders[i].layer, i < 2 ? static_cast<int>(i) : static_cast<int>(i) - 2) << i;
    }
    EXPECT_EQ(all.camera.lights[0].params.z, 0.0f);  // cube 0
    EXPECT_EQ(all.camera.lights[1].params.z, -1.0f);
    EXPECT_EQ(all.camera.lights[2].params.z, 0.0f);  // layer 0
    EXPECT_EQ(all.camera.lights[3].params.z, 1.0f);  // layer 1
    EXPECT_EQ(all.camera.shadow_params[0].w, 1.0f);  // the spot's map is a perspective
    EXPECT_EQ(all.camera.shadow_params[1].w, 0.0f);  // the sun's orthographic
    EXPECT_GT(all.camera.point_shadow_params[0].y, all.camera.point_shadow_params[0].x);

    Frame none = build_frame(scene, FrameSettings{}, kOutput, ShadowPassRequest{3, {1024, 1024}, 4, 512});
    EXPECT_TRUE(none.shadow_renders.empty());
    for (int i = 0; i < 4; ++i) EXPECT_EQ(none.camera.lights[i].params.z, -1.0f);
    FrameSettings off;
    off.shadows = false;
    EXPECT_TRUE(build_frame(scene, off, kOutput, ShadowPassRequest{-1, {1024, 1024}, 4, 512}).shadow_renders.empty());
}

// Four shadowed lights a frame: a fifth caster is dropped (counted, so the renderer warns), and a
// 2D array with fewer layers drops the sun and spot lights it has no room for.
TEST(FrameBuilder, ShadowMapsStopAtTheLimit) {
    Scene scene;
    for (int i = 0; i < kMaxShadowedLights + 1; ++i) add_light(scene, directional(glm::vec3(1), true));
    add_mesh(scene, add_cube_mesh(scene), add_material(scene, AlphaMode::opaque), glm::vec3(0));
    Frame frame = build_frame(scene, FrameSettings{}, kOutput, ShadowPassRequest{-1, {256, 256}, 8, 128});
    EXPECT_EQ(frame.shadow_renders.size(), static_cast<std::size_t>(kMaxShadowedLights));
    EXPECT_EQ(frame.dropped_shadows, 1);
    EXPECT_EQ(frame.camera.lights[kMaxShadowedLights].params.z, -1.0f);
    Frame two = build_frame(scene, FrameSettings{}, kOutput, ShadowPassRequest{-1, {256, 256}, 2, 128});
    EXPECT_EQ(two.shadow_renders.size(), 2u);
    EXPECT_EQ(two.dropped_shadows, kMaxShadowedLights - 1);
}

TEST(FrameBuilder, SpotConeFollowsGltfAngularAttenuation) {
    const float inner = 0.3f, outer = 0.6f;
    LightBlock block = pack_light(spot(inner, outer), glm::mat4(1.0f), glm::mat4(1.0f));
    // KHR_lights_punctual: scale = 1 / max(0.001, cos(inner) - cos(outer)), offset = -cos(outer) * scale.
    const float scale = 1.0f / std::max(0.001f, std::cos(inner) - std::cos(outer));
    EXPECT_FLOAT_EQ(block.spot.w, scale);
    EXPECT_FLOAT_EQ(block.params.x, -std::cos(outer) * scale);
    auto attenuation = [&](float angle) {
        float t = std::clamp(std::cos(angle) * block.spot.w + block.params.x, 0.0f, 1.0f);
        return t * t;
    };
    EXPECT_NEAR(attenuation(outer), 0.0f, 1e-5f);
    EXPECT_NEAR(attenuation(inner), 1.0f, 1e-5f);
    EXPECT_EQ(attenuation(outer + 0.1f), 0.0f);
    EXPECT_EQ(attenuation(0.0f), 1.0f);
    EXPECT_EQ(glm::vec3(block.spot), glm::vec3(0, -1, 0));  // the cone axis, view space
    EXPECT_EQ(block.position.w, 1.0f);

    // Equal cones would divide by zero: the 0.001 floor keeps the scale finite.
    LightBlock hard = pack_light(spot(0.5f, 0.5f), glm::mat4(1.0f), glm::mat4(1.0f));
    EXPECT_FLOAT_EQ(hard.spot.w, 1000.0f);
    // Other lights are no spots.
    EXPECT_EQ(pack_light(directional(glm::vec3(1)), glm::mat4(1.0f), glm::mat4(1.0f)).spot.w, 0.0f);
}

TEST(FrameBuilder, PointAndSpotPositionsAreInViewSpace) {
    Light point;
    point.type = LightType::point;
    point.range = 7.0f;
    const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
    LightBlock block = pack_light(point, glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3)), view);
    EXPECT_EQ(block.position, glm::vec4(1, 2, -2, 1));
    EXPECT_EQ(block.params.y, 7.0f);
}

namespace {

// Every corner of `b` through `view_projection` lands inside the clip volume.
void expect_contains(const glm::mat4& view_projection, const Bounds& b) {
    for (int c = 0; c < 8; ++c) {
        glm::vec3 corner((c & 1) ? b.hi.x : b.lo.x, (c & 2) ? b.hi.y : b.lo.y, (c & 4) ? b.hi.z : b.lo.z);
        glm::vec4 clip = view_projection * glm::vec4(corner, 1.0f);
        glm::vec3 ndc = glm::vec3(clip) / clip.w;
        for (int k = 0; k < 3; ++k) {
            EXPECT_GE(ndc[k], -1.0f) << "corner " << c << " axis " << k;
            EXPECT_LE(ndc[k], 1.0f) << "corner " << c << " axis " << k;
        }
    }
}

}  // namespace

TEST(ShadowFit, DirectionalOrthoBoxContainsTheSceneBounds) {
    Bounds bounds;
    bounds.lo = {-3.0f, -0.5f, -1.0f};
    bounds.hi = {5.0f, 2.0f, 4.0f};
    bounds.empty = false;
    for (glm::vec3 direction : {glm::vec3(0, -1, 0), glm::vec3(1, -1, -0.5f), glm::vec3(0, 0, -1)}) {
        Light light = directional(glm::vec3(1), true);
        light.direction = direction;
        auto view = fit_light_view(light, glm::mat4(1.0f), bounds, {2048, 1024});
        ASSERT_TRUE(view);
        expect_contains(view->projection * view->view, bounds);
        // One texel of the longer edge across the box's width (the bounding sphere's diameter).
        EXPECT_FLOAT_EQ(view->texel_world, 2.0f * bounds.radius() / 2048.0f);
        // The light looks along its direction.
        glm::vec3 forward = -glm::vec3(glm::transpose(glm::mat3(view->view))[2]);
        EXPECT_NEAR(glm::dot(forward, glm::normalize(direction)), 1.0f, 1e-5f);
    }
}

TEST(ShadowFit, SpotFrustumContainsTheSceneBoundsAndNoShadowMapOtherwise) {
    Bounds bounds;
    bounds.lo = {-1.0f, 0.0f, -1.0f};
    bounds.hi = {1.0f, 1.0f, 1.0f};
    bounds.empty = false;
    const glm::mat4 above = glm::translate(glm::mat4(1.0f), glm::vec3(0, 6, 0));
    auto view = fit_light_view(spot(0.4f, 0.8f, true), above, bounds, {512, 512});
    ASSERT_TRUE(view);
    expect_contains(view->projection * view->view, bounds);

    EXPECT_FALSE(fit_light_view(spot(0.4f, 0.8f, false), above, bounds, {512, 512}));
    Light point;
    point.type = LightType::point;
    point.cast_shadows = true;
    EXPECT_FALSE(fit_light_view(point, above, bounds, {512, 512}));  // a cube: fit_cube_view
    EXPECT_FALSE(fit_light_view(directional(glm::vec3(1), true), glm::mat4(1.0f), Bounds{}, {512, 512}));
}

// A point light's faces: each looks from the light along one view-space axis in GL's cube-face
// order, so a point d along that axis lands at the face's centre, d in front; the far plane lies
// beyond every point of the bounds.
TEST(ShadowFit, CubeFacesLookAlongTheViewAxesFromTheLight) {
    Bounds bounds;
    bounds.lo = {-1.0f, 0.0f, -1.0f};
    bounds.hi = {1.0f, 1.0f, 1.0f};
    bounds.empty = false;
    Light point;
    point.type = LightType::point;
    point.cast_shadows = true;
    const glm::vec3 light_position(0.5f, 3.0f, 0.2f);
    const glm::mat4 camera = glm::lookAt(glm::vec3(4, 5, 6), glm::vec3(0), glm::vec3(0, 1, 0));
    auto cube = fit_cube_view(point, glm::translate(glm::mat4(1.0f), light_position), bounds, camera);
    ASSERT_TRUE(cube);
    const glm::vec3 light_view = glm::vec3(camera * glm::vec4(light_position, 1.0f));
    const glm::mat4 world_from_view = glm::inverse(camera);
    const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int f = 0; f < 6; ++f) {
        glm::vec4 eye = cube->face_views[static_cast<std::size_t>(f)] *
                        (world_from_view * glm::vec4(light_view + 2.0f * axes[f], 1.0f));
        EXPECT_NEAR(eye.x, 0.0f, 1e-4f) << f;
        EXPECT_NEAR(eye.y, 0.0f, 1e-4f) << f;
        EXPECT_NEAR(eye.z, -2.0f, 1e-4f) << f;
    }
    // GL reads the +x face at s = −z/|x|, t = −y/|x| (the spec's cube-map table), and a face
    // camera renders s along its eye x and t along its eye y: view-space −z must land at eye +x,
    // −y at eye +y.
    glm::vec4 right = cube->face_views[0] * (world_from_view * glm::vec4(light_view + glm::vec3(2, 0, -1), 1.0f));
    glm::vec4 down = cube->face_views[0] * (world_from_view * glm::vec4(light_view + glm::vec3(2, -1, 0), 1.0f));
    EXPECT_GT(right.x, 0.5f);
    EXPECT_GT(down.y, 0.5f);
    for (int i = 0; i < 8; ++i) {
        glm::vec3 corner((i & 1) ? bounds.hi.x : bounds.lo.x, (i & 2) ? bounds.hi.y : bounds.lo.y,
                         (i & 4) ? bounds.hi.z : bounds.lo.z);
        EXPECT_LT(glm::length(corner - light_position), cube->far_plane);
    }
    EXPECT_GT(cube->near_plane, 0.0f);
    EXPECT_FALSE(fit_cube_view(spot(0.4f, 0.8f, true), glm::mat4(1.0f), bounds, camera));
}

TEST(DrawList, OpaqueInWorldOrderThenBlendedFarthestFirst) {
    Scene scene;
    const auto cube = add_cube_mesh(scene);
    const auto opaque = add_material(scene, AlphaMode::opaque), masked = add_material(scene, AlphaMode::mask),
               blended = add_material(scene, AlphaMode::blend);
    // Camera at the origin looking down -Z: depth = z of the translation.
    Entity near_blend = add_mesh(scene, cube, blended, {0, 0, -2});
    Entity o1 = add_mesh(scene, cube, opaque, {0, 0, -9});
    Entity far_blend = add_mesh(scene, cube, blended, {0, 0, -8});
    Entity m1 = add_mesh(scene, cube, masked, {0, 0, -1});
    Entity mid_blend = add_mesh(scene, cube, blended, {0, 0, -5});

    // World order: what the World's view of MeshRenderer and WorldTransform visits.
    std::vector<Entity> world_order;
    scene.world.view<MeshRenderer, WorldTransform>().each([&](Entity e, const MeshRenderer& r, const WorldTransform&) {
        if (r.material != blended) world_order.push_back(e);
    });
    ASSERT_EQ(world_order.size(), 2u);

    auto list = build_draw_list(scene, DrawFilter::all, glm::mat4(1.0f), scene.meshes.size());
    ASSERT_EQ(list.size(), 5u);
    EXPECT_EQ(list[0].entity, world_order[0]);
    EXPECT_EQ(list[1].entity, world_order[1]);
    EXPECT_TRUE((list[0].entity == o1 && list[1].entity == m1) || (list[0].entity == m1 && list[1].entity == o1));
    EXPECT_EQ(list[2].entity, far_blend);
    EXPECT_EQ(list[3].entity, mid_blend);
    EXPECT_EQ(list[4].entity, near_blend);
    EXPECT_FLOAT_EQ(list[2].depth, -8.0f);
    EXPECT_EQ(list[4].model_view, glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -2)));

    // Meshes not uploaded (index past mesh_count) and missing materials are left out.
    EXPECT_TRUE(build_draw_list(scene, DrawFilter::all, glm::mat4(1.0f), 0).empty());
    scene.world.get<MeshRenderer>(o1).material = 99;
    EXPECT_EQ(build_draw_list(scene, DrawFilter::all, glm::mat4(1.0f), 1).size(), 4u);
}

TEST(DrawList, EachFilterPicksItsAlphaModes) {
    Scene scene;
    const auto cube = add_cube_mesh(scene);
    add_mesh(scene, cube, add_material(scene, AlphaMode::opaque), {0, 0, -1});
    add_mesh(scene, cube, add_material(scene, AlphaMode::mask), {0, 0, -2});
    add_mesh(scene, cube, add_material(scene, AlphaMode::blend), {0, 0, -3});
    auto modes = [&](DrawFilter filter) {
        std::multiset<AlphaMode> got;
        for (const DrawItem& d : build_draw_list(scene, filter, glm::mat4(1.0f), 1))
            got.insert(scene.materials[d.renderer->material].alpha_mode);
        return got;
    };
    using M = std::multiset<AlphaMode>;
    EXPECT_EQ(modes(DrawFilter::all), (M{AlphaMode::opaque, AlphaMode::mask, AlphaMode::blend}));
    EXPECT_EQ(modes(DrawFilter::opaque), (M{AlphaMode::opaque}));
    EXPECT_EQ(modes(DrawFilter::masked), (M{AlphaMode::mask}));
    EXPECT_EQ(modes(DrawFilter::blended), (M{AlphaMode::blend}));
    EXPECT_EQ(modes(DrawFilter::opaque_and_masked), (M{AlphaMode::opaque, AlphaMode::mask}));
    EXPECT_EQ(modes(DrawFilter::shadow_casters), (M{AlphaMode::opaque, AlphaMode::mask}));
}

namespace {

Material fully_mapped() {
    Material m;
    for (int k = 0; k < kMapCount; ++k) {
        m.maps[k].image = k;
        m.maps[k].uv_set = k % 2;
        m.maps[k].uv_transform[0] = {2.0f, 0.0f, 0.25f * static_cast<float>(k)};
    }
    m.base_color = {0.5f, 0.25f, 1.0f, 0.75f};
    m.phong = {0.2f, 0.7f, 0.3f, 16.0f};
    m.occlusion_strength = 0.5f;
    m.normal_scale = 2.0f;
    m.height_scale = 0.1f;
    m.height_offset = 0.4f;
    m.alpha_mode = AlphaMode::mask;
    m.alpha_cutoff = 0.3f;
    m.emissive = {1.0f, 0.5f, 0.0f};
    m.specular_tint = 0.8f;
    m.displacement = Displacement::tessellated;
    return m;
}

constexpr MapSwitches kAllOn{true, true, true, true, true};

}  // namespace

TEST(ObjectBlock, MaterialFieldsAndMatrices) {
    const Material m = fully_mapped();
    const glm::mat4 mv = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3)), glm::vec3(2, 1, 1));
    ObjectDraw d = pack_object_block(m, mv, kAllOn, std::nullopt, false);
    const ObjectBlock& b = d.block;
    EXPECT_EQ(b.model_view, mv);
    // Normals scale by the inverse: x shrinks by 2.
    EXPECT_FLOAT_EQ(b.normal_matrix[0][0], 0.5f);
    EXPECT_EQ(b.normal_matrix[3], glm::vec4(0, 0, 0, 1));
    EXPECT_EQ(b.base_color_factor, m.base_color);
    EXPECT_EQ(b.phong, glm::vec4(0.2f, 0.7f, 0.3f, 16.0f));
    EXPECT_EQ(b.map_params, glm::vec4(0.5f, 2.0f, 0.1f, 0.4f));
    // Every map its own slot: x = on, y = UV set.
    const int uv_sets[kMapCount] = {0, 1, 0, 1, 0};
    for (int k = 0; k < kMapCount; ++k) EXPECT_EQ(b.maps[k].state, glm::ivec4(1, uv_sets[k], 0, 0)) << k;
    EXPECT_EQ(b.mode, glm::ivec4(static_cast<int>(Displacement::tessellated), static_cast<int>(AlphaMode::mask), 0, 0));
    EXPECT_EQ(b.emissive, glm::vec4(1.0f, 0.5f, 0.0f, 0.3f));
    EXPECT_EQ(b.specular, glm::vec4(0.8f, 0, 0, 0));
    for (int k = 0; k < kMapCount; ++k) {
        EXPECT_EQ(b.maps[k].uv_transform[0], glm::vec4(2.0f, 0.0f, 0.25f * static_cast<float>(k), 0.0f)) << k;
        EXPECT_EQ(b.maps[k].uv_transform[1], glm::vec4(0, 1, 0, 0)) << k;
    }
    EXPECT_EQ(d.bound, kAllOn);
    EXPECT_EQ(d.displacement, Displacement::tessellated);
    EXPECT_EQ(pack_object_block(m, mv, kAllOn, std::nullopt, true).block.mode.z, 1);
}

TEST(ObjectBlock, SwitchesAndDisabledMapsTurnMapsOff) {
    Material m = fully_mapped();
    // Scene and frame toggles AND: occlusion off in the scene, normal off in the frame.
    MapToggles scene_maps, frame_maps;
    scene_maps.occlusion = false;
    frame_maps.normal = false;
    const MapSwitches switches = frame_map_switches(scene_maps, frame_maps);
    EXPECT_EQ(switches, (MapSwitches{true, false, false, true, true}));
    m.map(MapKind::emissive).enabled = false;  // the material's own switch
    ObjectDraw d = pack_object_block(m, glm::mat4(1.0f), switches, std::nullopt, false);
    const int on[kMapCount] = {1, 0, 0, 1, 0};
    for (int k = 0; k < kMapCount; ++k) EXPECT_EQ(d.block.maps[k].state.x, on[k]) << k;
    EXPECT_EQ(d.bound, (MapSwitches{true, false, false, true, false}));
    // Emissive on, in its own slot with its own UV set.
    m.map(MapKind::emissive).enabled = true;
    m.map(MapKind::emissive).uv_set = 1;
    const ObjectBlock b = pack_object_block(m, glm::mat4(1.0f), switches, std::nullopt, false).block;
    EXPECT_EQ(b.maps[static_cast<int>(MapKind::emissive)].state, glm::ivec4(1, 1, 0, 0));
    EXPECT_EQ(b.mode.w, 0);
}

TEST(ObjectBlock, DisplacementOverrideNeedsAHeightMap) {
    Material m = fully_mapped();
    m.displacement = Displacement::vertex;
    EXPECT_EQ(pack_object_block(m, glm::mat4(1.0f), kAllOn, std::nullopt, false).block.mode.x,
              static_cast<int>(Displacement::vertex));
    ObjectDraw over = pack_object_block(m, glm::mat4(1.0f), kAllOn, Displacement::tessellated, false);
    EXPECT_EQ(over.block.mode.x, static_cast<int>(Displacement::tessellated));
    EXPECT_EQ(over.displacement, Displacement::tessellated);
    // Height switched off: no displacement whatever was asked.
    MapSwitches no_height = kAllOn;
    no_height[static_cast<std::size_t>(MapKind::height)] = false;
    ObjectDraw off = pack_object_block(m, glm::mat4(1.0f), no_height, Displacement::tessellated, false);
    EXPECT_EQ(off.block.mode.x, static_cast<int>(Displacement::off));
    EXPECT_EQ(off.displacement, Displacement::off);
}

TEST(FrameBuilder, DisplacementAndMapChoicesOfTheFrame) {
    Scene scene;
    scene.displacement = Displacement::vertex;
    scene.maps.height = false;
    FrameSettings settings;
    EXPECT_EQ(build_frame(scene, settings, kOutput, std::nullopt).displacement, Displacement::vertex);
    settings.displacement = Displacement::off;  // the frame's override wins over the scene's
    Frame frame = build_frame(scene, settings, kOutput, std::nullopt);
    EXPECT_EQ(frame.displacement, Displacement::off);
    EXPECT_EQ(frame.maps, (MapSwitches{true, true, true, false, true}));
    scene.displacement.reset();
    settings.displacement.reset();
    EXPECT_FALSE(build_frame(scene, settings, kOutput, std::nullopt).displacement);
}

TEST(FrameBuilder, CameraAndFrameParameters) {
    Scene scene;
    scene.camera.position = {1, 2, 3};
    scene.camera.target = {1, 2, 0};
    scene.ambient = {{0.5f, 0.5f, 1.0f}, 2.0f};
    FrameSettings settings;
    settings.view = ViewMode::normal;
    settings.tessellation_edge_pixels = 12.0f;
    Frame frame = build_frame(scene, settings, kOutput, std::nullopt);
    EXPECT_EQ(frame.camera.view, glm::lookAt(glm::vec3(1, 2, 3), glm::vec3(1, 2, 0), glm::vec3(0, 1, 0)));
    EXPECT_EQ(frame.camera.projection, glm::perspective(glm::radians(45.0f), 640.0f / 480.0f, 0.05f, 100.0f));
    EXPECT_EQ(frame.camera.ambient, glm::vec4(1, 1, 2, 1));
    EXPECT_EQ(frame.camera.params, glm::ivec4(static_cast<int>(ViewMode::normal), 0, 1, 0));
    EXPECT_EQ(frame.camera.viewport, glm::vec4(640, 480, 12.0f, settings.tbn_line_length));

    scene.camera.orthographic = true;
    scene.camera.ortho_half_height = 2.0f;
    glm::mat4 ortho = camera_projection(scene.camera, kOutput);
    // The half height maps to the top of the image, the aspect widens x.
    EXPECT_FLOAT_EQ(ortho[1][1], 0.5f);
    EXPECT_FLOAT_EQ(ortho[0][0], 0.5f * 480.0f / 640.0f);
}
