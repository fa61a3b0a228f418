// Frustum culling, automatic instancing and state sorting leave the image as it was: the same
// scene rendered with each draw-list stage on and with all off, byte for byte; the GL draw calls
// drop to one per visible (mesh, material) pair; and a shadow caster outside the camera's view
// still shadows what the camera sees (shadow passes cull against the light's frustum).
#include "render_fixture.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include "render/frame/draw_list.hpp"
#include "render/frame/frame_builder.hpp"
#include "render/passes/mesh_draw.hpp"

namespace eclat::test {
namespace {

constexpr glm::ivec2 kSize{160, 120};

Material phong_material(glm::vec3 color, AlphaMode alpha = AlphaMode::opaque) {
    Material m;
    m.base_color = glm::vec4(color, alpha == AlphaMode::blend ? 0.5f : 1.0f);
    m.alpha_mode = alpha;
    return m;
}

Entity place(Scene& scene, std::uint32_t mesh, std::uint32_t material, glm::vec3 at, float turn_degrees, float scale) {
    Entity e = scene.world.create();
    Transform& t = scene.world.emplace<Transform>(e);
    t.translation = at;
    t.rotation = glm::angleAxis(glm::radians(turn_degrees), glm::normalize(glm::vec3(0.3f, 1.0f, 0.2f)));
    t.scale = glm::vec3(scale);
    scene.world.emplace<WorldTransform>(e);
    scene.world.emplace<MeshRenderer>(e, MeshRenderer{mesh, material});
    return e;
}

// A 9 × 9 grid of cubes and spheres (two meshes, three opaque materials) under a turned group,
// a few blended cubes, a sun casting shadows; the camera sees part of the grid.
Scene field_scene(int* visible_pairs = nullptr) {
    Scene scene = empty_scene();
    scene.meshes.push_back(make_cube(0.8f));
    scene.meshes.push_back(make_uv_sphere(16, 8, 0.45f));
    for (glm::vec3 c : {glm::vec3(0.8f, 0.3f, 0.2f), glm::vec3(0.2f, 0.6f, 0.3f), glm::vec3(0.3f, 0.4f, 0.8f)})
        scene.materials.push_back(phong_material(c));
    scene.materials.push_back(phong_material({0.9f, 0.9f, 0.2f}, AlphaMode::blend));
    Entity group = scene.world.create();
    scene.world.emplace<Transform>(group).rotation = glm::angleAxis(glm::radians(15.0f), glm::vec3(0, 1, 0));
    scene.world.emplace<WorldTransform>(group);
    for (int i = 0; i < 81; ++i) {
        const int x = i % 9 - 4, z = i / 9 - 4;
        Entity e = place(scene, static_cast<std::uint32_t>(i % 2), static_cast<std::uint32_t>((i / 2) % 3),
                         glm::vec3(1.3f * x, 0.0f, 1.3f * z), 11.0f * static_cast<float>(i),
                         0.7f + 0.05f * static_cast<float>(i % 5));
        set_parent(scene.world, e, group);
    }
    for (int i = 0; i < 4; ++i) place(scene, 0, 3, glm::vec3(-1.5f + i, 1.0f, 1.0f - 0.7f * i), 20.0f * i, 0.6f);
    Light sun;
    sun.type = LightType::directional;
    sun.direction = glm::normalize(glm::vec3(-0.3f, -1.0f, -0.4f));
    sun.cast_shadows = true;
    add_light(scene, sun);
    scene.camera.position = {2.0f, 3.0f, 6.0f};
    scene.camera.target = {1.0f, 0.0f, 0.0f};
    scene.camera.fov_y_degrees = 40.0f;
    scene.ambient.intensity = 0.3f;
    if (visible_pairs) {
        update_world_transforms(scene.world);
        DrawList list;
        DrawListOptions options;
        const glm::mat4 projection = camera_projection(scene.camera, kSize);
        options.projection = &projection;
        options.instance = true;
        build_draw_list(scene, DrawFilter::all, camera_view(scene.camera), scene.meshes.size(), options, list);
        *visible_pairs = static_cast<int>(list.items.size());
    }
    return scene;
}

RenderedImage render_with(Scene& scene, bool cull, bool instance, bool sort, bool shadows = true) {
    update_world_transforms(scene.world);
    OffscreenRequest request;
    request.size = kSize;
    request.frame.cull = cull;
    request.frame.auto_instance = instance;
    request.frame.sort_draws = sort;
    request.frame.shadows = shadows;
    return shared_renderer().render(scene, request);
}

std::size_t differing_bytes(const RenderedImage& a, const RenderedImage& b) {
    EXPECT_EQ(a.rgba8.size(), b.rgba8.size());
    std::size_t n = 0;
    for (std::size_t i = 0; i < std::min(a.rgba8.size(), b.rgba8.size()); ++i) n += a.rgba8[i] != b.rgba8[i] ? 1 : 0;
    return n;
}

TEST(ScaleRender, EachDrawListStageLeavesTheImageUnchanged) {
    Scene scene = field_scene();
    const RenderedImage reference = render_with(scene, false, false, false);
    // The scene must show something for the comparison to mean anything: count lit pixels.
    std::size_t lit = 0;
    for (std::size_t i = 0; i < reference.rgba8.size(); i += 4) lit += reference.rgba8[i] + reference.rgba8[i + 1] > 20 ? 1 : 0;
    ASSERT_GT(lit, static_cast<std::size_t>(kSize.x * kSize.y / 4));
    EXPECT_EQ(differing_bytes(reference, render_with(scene, true, false, false)), 0u) << "culling";
    EXPECT_EQ(differing_bytes(reference, render_with(scene, false, true, false)), 0u) << "instancing";
    EXPECT_EQ(differing_bytes(reference, render_with(scene, false, false, true)), 0u) << "sorting";
    EXPECT_EQ(differing_bytes(reference, render_with(scene, true, true, true)), 0u) << "all three";
}

TEST(ScaleRender, DrawCallsDropToOnePerVisiblePair) {
    int visible_items = 0;
    Scene scene = field_scene(&visible_items);
    // 2 meshes × 3 opaque materials: six pairs, plus each visible blended cube alone.
    ASSERT_GE(visible_items, 6);
    ASSERT_LE(visible_items, 6 + 4);
    auto calls = [&](bool cull, bool instance) {
        const std::uint64_t before = mesh_draw_calls();
        render_with(scene, cull, instance, true, false);  // no shadow pass: the camera's draws alone
        return mesh_draw_calls() - before;
    };
    EXPECT_EQ(calls(false, false), 85u);  // every entity
    const std::uint64_t culled = calls(true, false);
    EXPECT_LT(culled, 85u);
    EXPECT_GT(culled, static_cast<std::uint64_t>(visible_items));
    EXPECT_EQ(calls(true, true), static_cast<std::uint64_t>(visible_items));
}

// A box high above the camera's view casts its shadow onto a plane the camera sees: culling the
// camera pass leaves it out, the shadow pass (culled to the light's own frustum) keeps it.
TEST(ScaleRender, ACasterOutsideTheViewStillCastsItsShadow) {
    Scene scene = empty_scene();
    scene.meshes.push_back(make_plane(8.0f, 8.0f, 1));
    scene.meshes.push_back(make_cube(1.0f));
    scene.materials.push_back(phong_material({0.8f, 0.8f, 0.8f}));
    Entity plane = scene.world.create();
    scene.world.emplace<Transform>(plane);
    scene.world.emplace<WorldTransform>(plane);
    scene.world.emplace<MeshRenderer>(plane, MeshRenderer{0, 0});
    Entity box = place(scene, 1, 0, {0.0f, 0.0f, 6.0f}, 0.0f, 1.0f);  // the plane faces +z
    Light sun;
    sun.type = LightType::directional;
    sun.direction = glm::vec3(0, 0, -1);
    sun.cast_shadows = true;
    add_light(scene, sun);
    // Looking straight at the plane from 3 m: the view is a few metres across, the box 3 m
    // behind the eye.
    scene.camera.position = {0.0f, 0.0f, 3.0f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.camera.fov_y_degrees = 60.0f;
    scene.ambient.intensity = 0.2f;
    update_world_transforms(scene.world);

    // The camera's own list leaves the box out.
    DrawList list;
    DrawListOptions options;
    const glm::mat4 projection = camera_projection(scene.camera, kSize);
    options.projection = &projection;
    build_draw_list(scene, DrawFilter::all, camera_view(scene.camera), scene.meshes.size(), options, list);
    ASSERT_EQ(list.items.size(), 1u);
    EXPECT_EQ(list.items[0].entity, plane);
    (void)box;

    const RenderedImage culled = render_with(scene, true, true, true);
    const RenderedImage unculled = render_with(scene, false, false, false);
    EXPECT_EQ(differing_bytes(culled, unculled), 0u);
    // The shadow: the centre (under the box) darker than a corner (outside the 1 m footprint).
    const glm::vec3 centre = pixel(culled, kSize.x / 2, kSize.y / 2), corner = pixel(culled, 5, 5);
    EXPECT_LT(centre.g + 30.0f, corner.g) << "centre " << centre.g << ", corner " << corner.g;
}

}  // namespace
}  // namespace eclat::test
