// The light-view pass's depth array stays a 1×1 placeholder until a frame casts a shadow
// (render_targets.hpp): frames that cast none (and bind the placeholder for their readers) must
// leave no trace, so a renderer's first shadowed frame after them equals the first frame of a
// renderer that casts from the start, at the first size and after a resize (which makes the
// placeholder again). That the map is then allocated, cleared and drawn at its declared size
// is what the analytic footprints of shadows_test.cpp check (without the framebuffer rebuild
// after the swap every plane pixel there comes out shadowed).
#include "render_fixture.hpp"

namespace eclat::test {
namespace {

Scene box_over_plane(bool casts) {
    Scene scene = empty_scene();
    scene.ambient = {glm::vec3(0.3f), 1.0f};
    Material m;
    m.base_color = glm::vec4(0.8f, 0.5f, 0.3f, 1.0f);
    add_mesh(scene, make_plane(6.0f, 6.0f), m);
    add_mesh(scene, make_cube(0.4f), m, glm::vec3(0.0f, 0.0f, 0.5f));
    Light sun;
    sun.type = LightType::directional;
    sun.direction = glm::normalize(glm::vec3(-1.0f, 0.0f, -1.2f));
    sun.cast_shadows = casts;
    add_light(scene, sun);
    Light point;
    point.type = LightType::point;
    point.intensity = 0.5f;
    point.cast_shadows = casts;
    add_light(scene, point, glm::vec3(-0.9f, 0.0f, 1.4f));
    update_world_transforms(scene.world);
    return scene;
}

RenderedImage draw(OffscreenRenderer& renderer, Scene& scene, const std::string& pipeline, glm::ivec2 size) {
    OffscreenRequest request;
    request.size = size;
    request.pipeline = source_path("scenes/pipelines/" + pipeline + ".json");
    return renderer.render(scene, request);
}

class ShadowMapPlaceholder : public ::testing::TestWithParam<std::string> {};

TEST_P(ShadowMapPlaceholder, FirstShadowAfterShadowlessFramesEqualsAFreshRenderer) {
    const std::string pipeline = GetParam();
    Scene quiet = box_over_plane(false), casting = box_over_plane(true);
    OffscreenRenderer& fresh = shared_renderer();
    OffscreenRenderer late;
    for (glm::ivec2 size : {glm::ivec2(160, 120), glm::ivec2(129, 97)}) {
        SCOPED_TRACE(testing::Message() << pipeline << " at " << size.x << "x" << size.y);
        const RenderedImage without = draw(late, quiet, pipeline, size);
        (void)draw(late, quiet, pipeline, size);  // a second shadowless frame keeps the placeholder
        const RenderedImage shadowed = draw(late, casting, pipeline, size);
        const RenderedImage reference = draw(fresh, casting, pipeline, size);
        ASSERT_EQ(shadowed.rgba8.size(), reference.rgba8.size());
        EXPECT_TRUE(shadowed.rgba8 == reference.rgba8) << "the late renderer's first shadowed frame differs";
        EXPECT_FALSE(without.rgba8 == shadowed.rgba8) << "the shadows drew nothing (the check could not fail)";
    }
}

INSTANTIATE_TEST_SUITE_P(Pipelines, ShadowMapPlaceholder, ::testing::Values("forward", "deferred"),
                         [](const auto& param_info) { return param_info.param; });

}  // namespace
}  // namespace eclat::test
