#pragma once
// Field-by-field comparison of two scenes (the editor's world patched in place vs. loaded from the
// same text): every entity's Transform, WorldTransform, Light, MeshRenderer, Name and SourceRef,
// every material (each row of the parameter table, each map slot), the camera, the named cameras
// and the ambient light. Floats compare exactly: both sides read the same text with the same
// readers and propagate with the same function.
#include <gtest/gtest.h>

#include <string>

#include "assets/material_params.hpp"
#include "core/transform.hpp"
#include "scene/scene.hpp"

namespace eclat::edit_test {

inline std::string where(const World& w, Entity e) {
    const SourceRef* s = w.try_get<SourceRef>(e);
    return s ? s->file + " " + s->pointer : "entity " + std::to_string(e.bits());
}

template <class T, class Eq>
void expect_same_components(const Scene& a, const Scene& b, const char* what, Eq eq) {
    std::size_t count_a = 0, count_b = 0;
    a.world.view<T>().each([&](Entity e, const T& ca) {
        ++count_a;
        const T* cb = b.world.valid(e) ? b.world.try_get<T>(e) : nullptr;
        if (!cb) {
            ADD_FAILURE() << what << " of " << where(a.world, e) << " missing in the rebuilt scene";
            return;
        }
        EXPECT_TRUE(eq(ca, *cb)) << what << " of " << where(a.world, e) << " differs from the rebuilt scene's";
    });
    b.world.view<T>().each([&](Entity, const T&) { ++count_b; });
    EXPECT_EQ(count_a, count_b) << what << " components";
}

inline bool same_slot(const TextureSlot& a, const TextureSlot& b) {
    return a.image == b.image && a.uv_set == b.uv_set && a.enabled == b.enabled && a.wrap == b.wrap && a.wrap_t == b.wrap_t &&
           a.filter == b.filter && a.mipmaps == b.mipmaps && a.uv_transform[0] == b.uv_transform[0] &&
           a.uv_transform[1] == b.uv_transform[1];
}

inline bool same_camera(const CameraSettings& a, const CameraSettings& b) {
    return a.position == b.position && a.target == b.target && a.up == b.up && a.fov_y_degrees == b.fov_y_degrees &&
           a.near_plane == b.near_plane && a.far_plane == b.far_plane && a.orthographic == b.orthographic &&
           a.ortho_half_height == b.ortho_half_height && a.aspect_ratio == b.aspect_ratio;
}

inline void expect_same_scene(const Scene& patched, const Scene& rebuilt) {
    EXPECT_EQ(patched.world.alive(), rebuilt.world.alive());
    expect_same_components<Transform>(patched, rebuilt, "Transform", [](const Transform& a, const Transform& b) {
        return a.translation == b.translation && a.rotation == b.rotation && a.scale == b.scale && a.matrix == b.matrix;
    });
    expect_same_components<WorldTransform>(patched, rebuilt, "WorldTransform",
                                           [](const WorldTransform& a, const WorldTransform& b) { return a.matrix == b.matrix; });
    expect_same_components<Light>(patched, rebuilt, "Light", [](const Light& a, const Light& b) {
        return a.type == b.type && a.color == b.color && a.intensity == b.intensity && a.direction == b.direction &&
               a.inverse_square == b.inverse_square && a.range == b.range && a.inner_cone == b.inner_cone &&
               a.outer_cone == b.outer_cone && a.cast_shadows == b.cast_shadows;
    });
    expect_same_components<MeshRenderer>(patched, rebuilt, "MeshRenderer", [](const MeshRenderer& a, const MeshRenderer& b) {
        return a.mesh == b.mesh && a.material == b.material;
    });
    expect_same_components<Name>(patched, rebuilt, "Name", [](const Name& a, const Name& b) { return a.value == b.value; });
    expect_same_components<SourceRef>(patched, rebuilt, "SourceRef", [](const SourceRef& a, const SourceRef& b) {
        return a.file == b.file && a.pointer == b.pointer;
    });

    ASSERT_EQ(patched.materials.size(), rebuilt.materials.size());
    for (std::size_t i = 0; i < patched.materials.size(); ++i) {
        const Material& a = patched.materials[i];
        const Material& b = rebuilt.materials[i];
        EXPECT_EQ(a.name, b.name) << "material " << i;
        for (const MaterialParam& row : material_params())
            EXPECT_TRUE(row.get(a) == row.get(b)) << "material '" << a.name << "': " << row.name << " differs";
        for (int k = 0; k < kMapCount; ++k)
            EXPECT_TRUE(same_slot(a.maps[k], b.maps[k])) << "material '" << a.name << "' map " << k;
    }
    EXPECT_TRUE(same_camera(patched.camera, rebuilt.camera)) << "the camera differs";
    ASSERT_EQ(patched.cameras.size(), rebuilt.cameras.size());
    for (std::size_t i = 0; i < patched.cameras.size(); ++i) {
        EXPECT_EQ(patched.cameras[i].name, rebuilt.cameras[i].name);
        EXPECT_TRUE(same_camera(patched.cameras[i].settings, rebuilt.cameras[i].settings)) << patched.cameras[i].name;
    }
    EXPECT_EQ(patched.ambient.color, rebuilt.ambient.color);
    EXPECT_EQ(patched.ambient.intensity, rebuilt.ambient.intensity);
    EXPECT_EQ(patched.file_materials, rebuilt.file_materials);
}

}  // namespace eclat::edit_test
