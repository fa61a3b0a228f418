// load_scene: a scene using every key becomes the expected Scene; every kind of bad input is
// refused with file:line:col and the JSON pointer of the culprit; every shipped scene loads;
// scenes/schema/scene.schema.json describes exactly the keys the loader accepts.
#include "scene/scene_loader.hpp"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "core/json.hpp"
#include "core/transform.hpp"

namespace fs = std::filesystem;
namespace OIIO = OIIO_NAMESPACE;

using eclat::Entity;
using eclat::MapKind;
using eclat::Material;
using eclat::Scene;

namespace {

::testing::AssertionResult near3(glm::vec3 got, glm::vec3 want, float eps = 1e-5f) {
    if (glm::length(got - want) <= eps) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "got (" << got.x << ", " << got.y << ", " << got.z << "), want (" << want.x << ", "
                                         << want.y << ", " << want.z << ")";
}

// A scratch directory per test, holding the scene file and the images it names.
class SceneFiles : public ::testing::Test {
protected:
    SceneFiles() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::path(::testing::TempDir()) / (std::string("eclat_") + info->test_suite_name() + "_" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }

    fs::path write(const std::string& name, const std::string& text) {
        fs::path path = dir_ / name;
        fs::create_directories(path.parent_path());
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }

    // An image of `channels` channels of `type`, every component set to the type's mid value.
    fs::path image(const std::string& name, int channels, OIIO::TypeDesc type = OIIO::TypeDesc::UINT8, int size = 4) {
        fs::path path = dir_ / name;
        fs::create_directories(path.parent_path());
        std::vector<unsigned char> data(static_cast<std::size_t>(size) * size * channels * type.size(), 0x7f);
        if (type == OIIO::TypeDesc::FLOAT) {
            std::vector<float> f(static_cast<std::size_t>(size) * size * channels, 0.5f);
            std::memcpy(data.data(), f.data(), data.size());
        }
        auto out = OIIO::ImageOutput::create(path.string());
        EXPECT_TRUE(out && out->open(path.string(), OIIO::ImageSpec(size, size, channels, type)) &&
                    out->write_image(type, data.data()) && out->close())
            << path;
        return path;
    }

    Scene load(const std::string& text) { return eclat::load_scene(write("scene.json", text)); }

    // The message load_scene gives for `text` (a failure if it loads).
    std::string error(const std::string& text) {
        try {
            load(text);
        } catch (const eclat::Error& e) {
            return e.what();
        }
        ADD_FAILURE() << "the scene loaded";
        return {};
    }

    // "<scene file>:line:col" of the first character of `needle`, which must occur once in text.
    std::string at(const std::string& text, const std::string& needle) {
        std::size_t pos = text.find(needle);
        EXPECT_NE(pos, std::string::npos) << needle;
        EXPECT_EQ(text.find(needle, pos + 1), std::string::npos) << "'" << needle << "' is not unique";
        int line = 1, col = 1;
        for (std::size_t i = 0; i < pos && i < text.size(); ++i) {
            if (text[i] == '\n') {
                ++line;
                col = 1;
            } else {
                ++col;
            }
        }
        return (dir_ / "scene.json").string() + ":" + std::to_string(line) + ":" + std::to_string(col);
    }

    fs::path dir_;
};

Entity named(const Scene& scene, const std::string& name) {
    for (auto [e, n] : scene.world.view<eclat::Name>().each())
        if (n.value == name) return e;
    ADD_FAILURE() << "no entity named " << name;
    return Entity::null();
}

glm::vec3 world_position(const Scene& scene, Entity e) { return glm::vec3(scene.world.get<eclat::WorldTransform>(e).matrix[3]); }

// ---- A scene with every key --------------------------------------------------------------

using SceneLoaderDefaults = SceneFiles;

const char* kFullScene = R"({
  "$schema": "../schema/scene.schema.json",
  "description": "every key the loader knows",
  "pipeline": "pipelines/test.json",
  "camera": {"position": [1, 2, 5], "target": [0, 1, 0], "up": [0, 0, 1], "fovY": 60, "near": 0.5, "far": 50},
  "ambient": {"color": [0.2, 0.3, 0.4], "intensity": 0.75},
  "view": "base-color",
  "maps": {"occlusion": false, "normal": true, "height": false},
  "displacement": "tessellated",
  "materials": {
    "rock": {
      "baseColor": [0.9, 0.8, 0.7, 0.5],
      "baseColorTexture": "textures/base.png",
      "occlusionTexture": {"file": "textures/ao.png", "enabled": false, "wrap": "clamp", "filter": "nearest", "mipmaps": false},
      "normalTexture": {"file": "textures/normal.png", "uvSet": 0, "wrap": "mirror"},
      "heightTexture": "textures/height.png",
      "occlusionStrength": 0.6, "normalScale": -1.5, "heightScale": 0.05, "heightOffset": 0.5,
      "displacement": "off",
      "phong": {"ka": 0.2, "kd": 0.7, "ks": 0.3, "shininess": 64}
    },
    "second-uv": {
      "occlusionTexture": {"file": "textures/ao.png", "uvSet": 1},
      "baseColorTexture": "textures/../textures/base.png"
    }
  },
  "entities": [
    {"name": "parent", "mesh": {"shape": "uvsphere", "segments": 8, "rings": 4, "radius": 0.5}, "material": "rock",
     "transform": {"translation": [1, 2, 3], "rotation": [0, 0, 0.70710678, 0.70710678], "scale": 2},
     "children": [
       {"name": "child", "mesh": {"shape": "plane", "size": [2, 1], "subdivisions": 3},
        "transform": {"translation": [1, 0, 0], "rotationEuler": [0, 0, 90], "scale": [1, 1, 1]},
        "children": [{"name": "grandchild", "mesh": {"shape": "cube", "size": 0.5}, "transform": {"translation": [0, 0, 1]}}]}
     ]},
    {"name": "mirror", "mesh": {"shape": "mirrored-plane", "size": [1, 1], "subdivisions": 4}, "material": "rock"},
    {"name": "sun", "light": {"type": "directional", "color": [1, 0.9, 0.8], "intensity": 2, "direction": [0, -3, 4]}},
    {"name": "bulb", "light": {"type": "point", "color": [0.5, 0.5, 1], "intensity": 0.25}, "transform": {"translation": [0, 3, 0]}}
  ]
})";

class SceneLoaderFullScene : public SceneFiles {
protected:
    void SetUp() override {
        write("pipelines/test.json", "{}");
        image("textures/base.png", 4);
        image("textures/ao.png", 1);
        image("textures/normal.png", 3);
        image("textures/height.png", 1, OIIO::TypeDesc::UINT16);
        scene_ = load(kFullScene);
    }
    Scene scene_;
};

TEST_F(SceneLoaderFullScene, TopLevelSettings) {
    EXPECT_EQ(scene_.file.string(), (dir_ / "scene.json").string());
    EXPECT_EQ(scene_.pipeline.string(), (dir_ / "pipelines" / "test.json").string());
    EXPECT_TRUE(near3(scene_.camera.position, {1, 2, 5}));
    EXPECT_TRUE(near3(scene_.camera.target, {0, 1, 0}));
    EXPECT_TRUE(near3(scene_.camera.up, {0, 0, 1}));
    EXPECT_FLOAT_EQ(scene_.camera.fov_y_degrees, 60.0f);
    EXPECT_FLOAT_EQ(scene_.camera.near_plane, 0.5f);
    EXPECT_FLOAT_EQ(scene_.camera.far_plane, 50.0f);
    EXPECT_TRUE(near3(scene_.ambient.color, {0.2f, 0.3f, 0.4f}));
    EXPECT_FLOAT_EQ(scene_.ambient.intensity, 0.75f);
    EXPECT_EQ(scene_.view, eclat::ViewMode::base_color);
    EXPECT_FALSE(scene_.maps.occlusion);
    EXPECT_TRUE(scene_.maps.normal);
    EXPECT_FALSE(scene_.maps.height);
    EXPECT_EQ(scene_.displacement, eclat::Displacement::tessellated);
}

TEST_F(SceneLoaderFullScene, MaterialValuesAndMapSlots) {
    ASSERT_EQ(scene_.materials.size(), 3u);  // rock, second-uv, and the default for mesh-only entities
    const Material& rock = scene_.materials[0];
    EXPECT_EQ(rock.name, "rock");
    EXPECT_EQ(rock.base_color, glm::vec4(0.9f, 0.8f, 0.7f, 0.5f));
    EXPECT_FLOAT_EQ(rock.occlusion_strength, 0.6f);
    EXPECT_FLOAT_EQ(rock.normal_scale, -1.5f);
    EXPECT_FLOAT_EQ(rock.height_scale, 0.05f);
    EXPECT_FLOAT_EQ(rock.height_offset, 0.5f);
    EXPECT_EQ(rock.displacement, eclat::Displacement::off);
    EXPECT_FLOAT_EQ(rock.phong.ka, 0.2f);
    EXPECT_FLOAT_EQ(rock.phong.kd, 0.7f);
    EXPECT_FLOAT_EQ(rock.phong.ks, 0.3f);
    EXPECT_FLOAT_EQ(rock.phong.shininess, 64.0f);

    const auto& base = rock.map(MapKind::base_color);  // a plain path: every option at its default
    EXPECT_EQ(base.image, 0);
    EXPECT_EQ(base.uv_set, 0);
    EXPECT_TRUE(base.enabled);
    EXPECT_EQ(base.wrap, eclat::TextureWrap::repeat);
    EXPECT_EQ(base.filter, eclat::TextureFilter::linear);
    EXPECT_TRUE(base.mipmaps);

    const auto& ao = rock.map(MapKind::occlusion);
    EXPECT_EQ(ao.image, 1);
    EXPECT_FALSE(ao.enabled);
    EXPECT_EQ(ao.wrap, eclat::TextureWrap::clamp);
    EXPECT_EQ(ao.filter, eclat::TextureFilter::nearest);
    EXPECT_FALSE(ao.mipmaps);
    EXPECT_FALSE(rock.uses(MapKind::occlusion));  // bound but disabled

    const auto& normal = rock.map(MapKind::normal);
    EXPECT_EQ(normal.image, 2);
    EXPECT_EQ(normal.wrap, eclat::TextureWrap::mirror);
    EXPECT_EQ(normal.filter, eclat::TextureFilter::linear);
    EXPECT_TRUE(normal.mipmaps);
    EXPECT_TRUE(rock.uses(MapKind::normal));
    EXPECT_EQ(rock.map(MapKind::height).image, 3);
}

TEST_F(SceneLoaderFullScene, UvSetsAndSharedImages) {
    const Material& second = scene_.materials[1];
    EXPECT_EQ(second.name, "second-uv");
    EXPECT_EQ(second.map(MapKind::occlusion).uv_set, 1);
    EXPECT_EQ(second.map(MapKind::normal).image, -1);
    EXPECT_EQ(second.map(MapKind::height).image, -1);
    EXPECT_FALSE(second.uses(MapKind::height));
    // The same file (however the path is spelt) is decoded once and shared.
    EXPECT_EQ(second.map(MapKind::occlusion).image, 1);
    EXPECT_EQ(second.map(MapKind::base_color).image, 0);
    ASSERT_EQ(scene_.images.size(), 4u);
    ASSERT_EQ(scene_.image_files.size(), 4u);
    EXPECT_EQ(scene_.image_files[0], (dir_ / "textures" / "base.png").string());
    EXPECT_EQ(scene_.image_files[3], (dir_ / "textures" / "height.png").string());
    EXPECT_EQ(scene_.images[1].source_channels, 1);
    EXPECT_EQ(scene_.images[3].type, eclat::PixelType::u16);  // height maps may be 16-bit
    EXPECT_EQ(scene_.images[0].width, 4);
}

TEST_F(SceneLoaderFullScene, DefaultMaterialForMeshesWithoutOne) {
    const auto& child = scene_.world.get<eclat::MeshRenderer>(named(scene_, "child"));
    const auto& grandchild = scene_.world.get<eclat::MeshRenderer>(named(scene_, "grandchild"));
    EXPECT_EQ(child.material, 2u);
    EXPECT_EQ(grandchild.material, 2u);  // one default material, shared
    const Material& m = scene_.materials[2];
    EXPECT_EQ(m.name, "(default)");
    EXPECT_EQ(m.base_color, glm::vec4(1.0f));
    for (const auto& slot : m.maps) EXPECT_EQ(slot.image, -1);
    EXPECT_FLOAT_EQ(m.phong.kd, eclat::PhongParameters{}.kd);
    EXPECT_EQ(scene_.world.get<eclat::MeshRenderer>(named(scene_, "parent")).material, 0u);
}

TEST_F(SceneLoaderFullScene, MeshesFollowTheirShapeParameters) {
    auto mesh_of = [&](const char* name) -> const eclat::MeshData& {
        return scene_.meshes.at(scene_.world.get<eclat::MeshRenderer>(named(scene_, name)).mesh);
    };
    ASSERT_EQ(scene_.meshes.size(), 4u);
    EXPECT_EQ(mesh_of("parent").vertex_count(), 9u * 3 + 2 * 8);  // (segments+1)(rings-1) + 2 segments
    EXPECT_TRUE(near3(mesh_of("parent").bounds_max, {0.5f, 0.5f, 0.5f}, 1e-4f));
    EXPECT_EQ(mesh_of("child").vertex_count(), 16u);  // (3+1)^2
    EXPECT_TRUE(near3(mesh_of("child").bounds_max, {1.0f, 0.5f, 0.0f}));
    EXPECT_EQ(mesh_of("grandchild").vertex_count(), 24u);
    EXPECT_TRUE(near3(mesh_of("grandchild").bounds_max, {0.25f, 0.25f, 0.25f}));
    EXPECT_TRUE(near3(mesh_of("mirror").bounds_min, {-0.5f, -0.5f, 0.0f}));
    for (const auto& mesh : scene_.meshes) EXPECT_TRUE(mesh.uv1.empty());  // procedural: one UV set
}

TEST_F(SceneLoaderFullScene, HierarchyAndWorldTransforms) {
    const auto& world = scene_.world;
    EXPECT_EQ(world.alive(), 6u);
    Entity parent = named(scene_, "parent"), child = named(scene_, "child"), grandchild = named(scene_, "grandchild");
    EXPECT_FALSE(eclat::parent_of(world, parent));
    EXPECT_EQ(eclat::parent_of(world, child), parent);
    EXPECT_EQ(eclat::parent_of(world, grandchild), child);
    EXPECT_EQ(eclat::children_of(world, parent), std::vector<Entity>{child});

    const auto& t = world.get<eclat::Transform>(parent);
    EXPECT_TRUE(near3(t.translation, {1, 2, 3}));
    EXPECT_TRUE(near3(t.scale, {2, 2, 2}));  // a number scales uniformly
    // [x, y, z, w] = a quarter turn about +Z.
    EXPECT_TRUE(near3(t.rotation * glm::vec3(1, 0, 0), {0, 1, 0}));

    // parent = T(1,2,3) Rz(90°) S(2); child = T(1,0,0) Rz(90°); grandchild = T(0,0,1).
    EXPECT_TRUE(near3(world_position(scene_, parent), {1, 2, 3}));
    EXPECT_TRUE(near3(world_position(scene_, child), {1, 4, 3}));
    EXPECT_TRUE(near3(world_position(scene_, grandchild), {1, 4, 5}));
    // The child's local x axis, turned twice and scaled by 2, points along -X.
    EXPECT_TRUE(near3(glm::vec3(world.get<eclat::WorldTransform>(child).matrix[0]), {-2, 0, 0}));

    EXPECT_EQ(world.get<eclat::SourceRef>(grandchild).pointer, "/entities/0/children/0/children/0");
    EXPECT_EQ(world.get<eclat::SourceRef>(grandchild).file, (dir_ / "scene.json").string());
}

TEST_F(SceneLoaderFullScene, LightsWithNormalisedDirection) {
    const auto& sun = scene_.world.get<eclat::Light>(named(scene_, "sun"));
    EXPECT_EQ(sun.type, eclat::LightType::directional);
    EXPECT_TRUE(near3(sun.color, {1, 0.9f, 0.8f}));
    EXPECT_FLOAT_EQ(sun.intensity, 2.0f);
    EXPECT_TRUE(near3(sun.direction, {0, -0.6f, 0.8f}));
    Entity bulb_entity = named(scene_, "bulb");
    const auto& bulb = scene_.world.get<eclat::Light>(bulb_entity);
    EXPECT_EQ(bulb.type, eclat::LightType::point);
    EXPECT_FLOAT_EQ(bulb.intensity, 0.25f);
    EXPECT_TRUE(near3(world_position(scene_, bulb_entity), {0, 3, 0}));
    EXPECT_FALSE(scene_.world.has<eclat::MeshRenderer>(bulb_entity));
    EXPECT_EQ(scene_.world.size<eclat::Light>(), 2u);
}

TEST_F(SceneLoaderDefaults, EmptySceneGetsDefaults) {
    Scene scene = load("{}");
    EXPECT_EQ(scene.pipeline.string(), eclat::default_pipeline_path().string());
    EXPECT_TRUE(near3(scene.camera.position, eclat::CameraSettings{}.position));
    EXPECT_EQ(scene.view, eclat::ViewMode::lit);
    EXPECT_FALSE(scene.displacement.has_value());
    EXPECT_TRUE(scene.maps.occlusion && scene.maps.normal && scene.maps.height);
    EXPECT_TRUE(scene.materials.empty());
    EXPECT_EQ(scene.world.alive(), 0u);
}

// ---- Errors: file:line:col, pointer, message ----------------------------------------------

using SceneLoaderErrors = SceneFiles;

TEST_F(SceneLoaderErrors, SyntaxErrorNamesFileLineAndColumn) {
    const std::string text = "{\n  \"camera\": {\"fovY\": 45,}\n}";
    EXPECT_EQ(error(text).rfind(at(text, "}\n}") + ": JSON syntax error", 0), 0u) << error(text);
}

TEST_F(SceneLoaderErrors, UnknownKeyWithDidYouMean) {
    const std::string text = "{\n  \"camera\": {\"position\": [0, 0, 3],\n    \"fovy\": 45}\n}";
    EXPECT_EQ(error(text), at(text, "45}") + ": /camera/fovy: unknown key 'fovy' (did you mean 'fovY'?)");
}

TEST_F(SceneLoaderErrors, MisspeltOptionalKeysGetDidYouMean) {
    // Keys the loader only looks for when present are suggested too.
    const std::string top = "{\"camrea\": {}}";
    EXPECT_EQ(error(top), at(top, "{}") + ": /camrea: unknown key 'camrea' (did you mean 'camera'?)");
    const std::string entity = "{\"entities\": [{\"mesh\": {\"shape\": \"cube\"}, \"materail\": \"m\"}]}";
    EXPECT_EQ(error(entity), at(entity, "\"m\"") + ": /entities/0/materail: unknown key 'materail' (did you mean 'material'?)");
    const std::string material = "{\"materials\": {\"m\": {\"phnog\": {\"ka\": 1}}}}";
    EXPECT_EQ(error(material), at(material, "{\"ka") + ": /materials/m/phnog: unknown key 'phnog' (did you mean 'phong'?)");
}

TEST_F(SceneLoaderErrors, KeyOfAnotherShapeIsUnknown) {
    const std::string text = "{\"entities\": [{\"mesh\": {\"shape\": \"cube\", \"segments\": 3}}]}";
    EXPECT_EQ(error(text), at(text, "3}") + ": /entities/0/mesh/segments: unknown key 'segments'");
}

TEST_F(SceneLoaderErrors, WrongTypeNamesExpectedAndFound) {
    const std::string text = "{\n  \"entities\": [\n    {\"mesh\": {\"shape\": \"uvsphere\", \"segments\": \"many\"}}\n  ]\n}";
    EXPECT_EQ(error(text), at(text, "\"many\"") + ": /entities/0/mesh/segments: expected an integer, found string");
    const std::string scale = "{\"materials\": {\"m\": {\"heightScale\": \"0.2\"}}}";
    EXPECT_EQ(error(scale), at(scale, "\"0.2\"") + ": /materials/m/heightScale: expected a number, found string");
    const std::string list = "{\"entities\": {}}";
    EXPECT_EQ(error(list), at(list, "{}") + ": /entities: expected an array of entities, found object");
}

TEST_F(SceneLoaderErrors, OutOfRangeNamesTheRange) {
    const std::string text = "{\"camera\": {\"position\": [0, 0, 3], \"fovY\": 500}}";
    EXPECT_EQ(error(text), at(text, "500") + ": /camera/fovY: value 500 is out of range [1.0, 179.0]");
    const std::string strength = "{\"materials\": {\"m\": {\"occlusionStrength\": 1.5}}}";
    EXPECT_EQ(error(strength).rfind(at(strength, "1.5") + ": /materials/m/occlusionStrength: value 1.5 is out of range", 0), 0u)
        << error(strength);
}

TEST_F(SceneLoaderErrors, VectorElementOfWrongTypeNamesTheElement) {
    const std::string text = "{\"camera\": {\"position\": [0, 0, \"3\"]}}";
    EXPECT_EQ(error(text), at(text, "\"3\"") + ": /camera/position/2: expected a number, found string");
}

TEST_F(SceneLoaderErrors, UnknownMaterialWithDidYouMean) {
    const std::string text =
        "{\n  \"materials\": {\"rock\": {}, \"metal\": {}},\n"
        "  \"entities\": [{\"mesh\": {\"shape\": \"cube\"}, \"material\": \"rokc\"}]\n}";
    EXPECT_EQ(error(text), at(text, "\"rokc\"") + ": /entities/0/material: unknown material 'rokc' (did you mean 'rock'?)");
}

TEST_F(SceneLoaderErrors, MaterialWithoutMesh) {
    const std::string text = "{\"materials\": {\"m\": {}}, \"entities\": [{\"material\": \"m\"}]}";
    EXPECT_EQ(error(text), at(text, "\"m\"}") + ": /entities/0/material: a material needs a mesh on the same entity");
}

TEST_F(SceneLoaderErrors, UnknownShapeWithDidYouMeanAndChoices) {
    const std::string text = "{\"entities\": [{\"mesh\": {\"shape\": \"sphere\"}}]}";
    EXPECT_EQ(error(text), at(text, "\"sphere\"") +
                               ": /entities/0/mesh/shape: unknown value 'sphere' (did you mean 'uvsphere'?); expected one "
                               "of: uvsphere, plane, cube, mirrored-plane");
}

TEST_F(SceneLoaderErrors, MissingShapeOrLightTypeIsReportedAsMissing) {
    const std::string mesh = "{\"entities\": [{\"mesh\": {\"size\": 1}}]}";
    EXPECT_EQ(error(mesh), at(mesh, "{\"size") + ": /entities/0/mesh: missing required key 'shape'");
    const std::string light = "{\"entities\": [{\"light\": {\"intensity\": 1}}]}";
    EXPECT_EQ(error(light), at(light, "{\"intensity") + ": /entities/0/light: missing required key 'type'");
}

TEST_F(SceneLoaderErrors, OddSubdivisionsOfAMirroredPlane) {
    const std::string text = "{\"entities\": [{\"mesh\": {\"shape\": \"mirrored-plane\", \"subdivisions\": 3}}]}";
    EXPECT_EQ(error(text).rfind(at(text, "3}") + ": /entities/0/mesh/subdivisions: a mirrored plane needs an even number", 0), 0u)
        << error(text);
}

TEST_F(SceneLoaderErrors, RotationAndRotationEulerTogether) {
    const std::string text = "{\"entities\": [{\"transform\": {\"rotation\": [0, 0, 0, 1], \"rotationEuler\": [0, 90, 0]}}]}";
    EXPECT_EQ(error(text), at(text, "[0, 90") +
                               ": /entities/0/transform/rotationEuler: give either 'rotation' (quaternion) or "
                               "'rotationEuler' (degrees), not both");
}

TEST_F(SceneLoaderErrors, ZeroLengthQuaternion) {
    const std::string text = "{\"entities\": [{\"transform\": {\"rotation\": [0, 0, 0, 0]}}]}";
    EXPECT_EQ(error(text),
              at(text, "[0, 0, 0, 0]") + ": /entities/0/transform/rotation: quaternion [x, y, z, w] has zero length");
}

TEST_F(SceneLoaderErrors, ZeroLengthLightDirection) {
    const std::string text = "{\"entities\": [\n  {\"light\": {\"type\": \"directional\", \"direction\": [0, 0, 0]}}\n]}";
    EXPECT_EQ(error(text), at(text, "[0, 0, 0]") + ": /entities/0/light/direction: direction has zero length");
}

TEST_F(SceneLoaderErrors, PointLightHasNoDirection) {
    const std::string text = "{\"entities\": [{\"light\": {\"type\": \"point\", \"direction\": [0, 0, 1]}}]}";
    EXPECT_EQ(error(text), at(text, "[0, 0, 1]") + ": /entities/0/light/direction: unknown key 'direction'");
}

TEST_F(SceneLoaderErrors, CameraTargetEqualsPosition) {
    const std::string text = "{\"camera\": {\"position\": [1, 2, 3], \"target\": [1, 2, 3]}}";
    EXPECT_EQ(error(text), at(text, "[1, 2, 3]}") + ": /camera/target: camera target equals its position");
}

TEST_F(SceneLoaderErrors, FarPlaneNotBeyondNear) {
    const std::string text = "{\"camera\": {\"near\": 5, \"far\": 2}}";
    EXPECT_EQ(error(text), at(text, "2}") + ": /camera/far: far plane must be beyond the near plane");
}

TEST_F(SceneLoaderErrors, MissingTextureNamesTheTextureKey) {
    const std::string text = "{\n  \"materials\": {\"m\": {\"baseColorTexture\": \"nope.png\"}},\n  \"entities\": []\n}";
    EXPECT_EQ(error(text), at(text, "\"nope.png\"") + ": /materials/m/baseColorTexture: " + (dir_ / "nope.png").string() +
                               ": image file not found");
    const std::string object = "{\"materials\": {\"m\": {\"normalTexture\": {\"wrap\": \"clamp\", \"file\": \"sub/n.png\"}}}}";
    EXPECT_EQ(error(object), at(object, "\"sub/n.png\"") + ": /materials/m/normalTexture/file: " +
                                 (dir_ / "sub" / "n.png").string() + ": image file not found");
}

TEST_F(SceneLoaderErrors, UnreadableImageNamesTheTextureKey) {
    write("fake.png", "not a png");
    const std::string text = "{\"materials\": {\"m\": {\"occlusionTexture\": \"fake.png\"}}}";
    std::string message = error(text);
    EXPECT_EQ(message.rfind(at(text, "\"fake.png\"") + ": /materials/m/occlusionTexture: " + (dir_ / "fake.png").string() +
                                ": cannot read image",
                            0),
              0u)
        << message;
}

TEST_F(SceneLoaderErrors, TextureObjectWithoutFile) {
    const std::string text = "{\"materials\": {\"m\": {\"heightTexture\": {\"uvSet\": 0}}}}";
    EXPECT_EQ(error(text), at(text, "{\"uvSet") + ": /materials/m/heightTexture: missing required key 'file'");
}

TEST_F(SceneLoaderErrors, SingleChannelNormalMapIsRefused) {
    image("grey.png", 1);
    const std::string text = "{\n  \"materials\": {\"m\": {\"normalTexture\": \"grey.png\"}}\n}";
    EXPECT_EQ(error(text), at(text, "\"grey.png\"") + ": /materials/m/normalTexture: " + (dir_ / "grey.png").string() +
                               ": a normal map needs RGB (tangent-space xyz), this image has 1 channel(s)");
}

TEST_F(SceneLoaderErrors, ImageFitForOneMapIsStillCheckedForAnother) {
    // One grey file is a fine occlusion map, but not a normal map: the error names the normal map.
    image("grey.png", 1);
    const std::string text =
        "{\"materials\": {\"a\": {\"occlusionTexture\": \"grey.png\"}, \"b\": {\"normalTexture\": {\"file\": \"./grey.png\"}}}}";
    std::string message = error(text);
    EXPECT_EQ(message.rfind(at(text, "\"./grey.png\"") + ": /materials/b/normalTexture/file: ", 0), 0u) << message;
}

TEST_F(SceneLoaderErrors, SixteenBitBaseColourIsRefused) {
    image("rgb16.png", 3, OIIO::TypeDesc::UINT16);
    const std::string text = "{\"materials\": {\"m\": {\"baseColorTexture\": \"rgb16.png\"}}}";
    EXPECT_EQ(error(text), at(text, "\"rgb16.png\"") + ": /materials/m/baseColorTexture: " + (dir_ / "rgb16.png").string() +
                               ": a colour texture (base colour, emissive) must be 8-bit sRGB, this one has 16-bit pixels");
}

TEST_F(SceneLoaderErrors, FloatBaseColourIsRefused) {
    image("hdr.exr", 3, OIIO::TypeDesc::FLOAT);
    const std::string text = "{\"materials\": {\"m\": {\"baseColorTexture\": \"hdr.exr\"}}}";
    std::string message = error(text);
    EXPECT_NE(message.find("/materials/m/baseColorTexture: "), std::string::npos) << message;
    EXPECT_NE(message.find("floating-point pixels"), std::string::npos) << message;
}

TEST_F(SceneLoaderErrors, UvSetOneOnAProceduralMeshNamesTheEntitysMaterial) {
    image("ao.png", 1);
    const std::string text =
        "{\n  \"materials\": {\"m\": {\"occlusionTexture\": {\"file\": \"ao.png\", \"uvSet\": 1}}},\n"
        "  \"entities\": [{\"name\": \"a\"}, {\"mesh\": {\"shape\": \"uvsphere\"}, \"material\": \"m\"}]\n}";
    EXPECT_EQ(error(text), at(text, "\"m\"}") +
                               ": /entities/1/material: material 'm' samples its occlusionTexture with uvSet 1, but this "
                               "mesh has only one UV set (see /materials/m)");
}

TEST_F(SceneLoaderErrors, UvSetOutOfRange) {
    const std::string text = "{\"materials\": {\"m\": {\"normalTexture\": {\"file\": \"n.png\", \"uvSet\": 2}}}}";
    EXPECT_EQ(error(text), at(text, "2}") + ": /materials/m/normalTexture/uvSet: value 2 is out of range [0, 1]");
}

TEST_F(SceneLoaderErrors, PipelineNotFoundNamesPipeline) {
    const std::string text = "{\n  \"pipeline\": \"no-such-pipeline.json\"\n}";
    EXPECT_EQ(error(text),
              at(text, "\"no-such") + ": /pipeline: pipeline file not found: " + (dir_ / "no-such-pipeline.json").string());
}

TEST_F(SceneLoaderErrors, MissingSceneFileIsNamed) {
    fs::path missing = dir_ / "absent.json";
    try {
        eclat::load_scene(missing);
        FAIL() << "loaded";
    } catch (const eclat::Error& e) {
        EXPECT_EQ(std::string(e.what()), missing.string() + ": file not found");
    }
}

// ---- Shipped scenes ------------------------------------------------------------------------

TEST(SceneLoaderShipped, EveryShippedSceneLoads) {
    const fs::path root = fs::path(ECLAT_SOURCE_DIR) / "scenes";
    int loaded = 0;
    for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
        if (it->is_directory() && (it->path() == root / "pipelines" || it->path() == root / "schema")) {
            it.disable_recursion_pending();
            continue;
        }
        if (!it->is_regular_file() || it->path().extension() != ".json") continue;
        SCOPED_TRACE(it->path().string());
        try {
            Scene scene = eclat::load_scene(it->path());
            EXPECT_GT(scene.world.alive(), 0u);
        } catch (const eclat::Error& e) {
            ADD_FAILURE() << e.what();
        }
        ++loaded;
    }
    EXPECT_GE(loaded, 10);  // scenes/showcase.json and scenes/lab/*.json at the time of writing
}

// ---- The JSON Schema matches the loader ----------------------------------------------------

// The keys the loader accepts in each object, read off scene_loader.cpp. When a key is added to
// the loader, add it here and to scenes/schema/scene.schema.json.
const std::set<std::string> kTopLevelKeys = {"$schema",  "description", "include", "pipeline",        "camera",    "cameras",
                                             "ambient",  "view",        "maps",    "displacement",    "materials", "entities",
                                             "exposure", "tonemap",     "shadows", "exposure_camera", "look"};
const std::set<std::string> kMaterialKeys = {
    "baseColor",   "baseColorTexture", "occlusionTexture", "normalTexture", "heightTexture", "occlusionStrength", "normalScale",
    "heightScale", "heightOffset",     "displacement",     "phong",         "emissive",      "emissiveTexture"};
const std::map<std::string, std::set<std::string>> kOtherObjectKeys = {
    {"camera", {"position", "target", "up", "fovY", "near", "far"}},
    {"ambient", {"color", "intensity"}},
    {"exposure_camera", {"aperture", "shutter", "iso"}},
    {"maps", {"occlusion", "normal", "height"}},
    {"phong", {"ka", "kd", "ks", "shininess"}},
    {"textureObject", {"file", "uvSet", "enabled", "wrap", "filter", "mipmaps"}},
    {"entity", {"name", "transform", "mesh", "material", "light", "children", "gltf", "scene", "overrides", "animation"}},
    {"overrides", {"materials", "nodes"}},
    {"nodeOverride", {"transform", "visible", "material"}},
    {"gltfAnimation", {"clip", "time"}},
    {"transform", {"translation", "rotation", "rotationEuler", "scale"}},
    {"uvsphereMesh", {"shape", "segments", "rings", "radius"}},
    {"planeMesh", {"shape", "size", "subdivisions"}},
    {"cubeMesh", {"shape", "size"}},
    {"directionalLight", {"type", "color", "intensity", "direction", "castShadows"}},
    {"pointLight", {"type", "color", "intensity", "castShadows"}},
    {"spotLight", {"type", "color", "intensity", "direction", "innerConeDegrees", "outerConeDegrees", "castShadows"}},
};

class SceneLoaderSchema : public ::testing::Test {
protected:
    void SetUp() override {
        doc_ = eclat::JsonDocument::load(fs::path(ECLAT_SOURCE_DIR) / "scenes" / "schema" / "scene.schema.json");
    }
    const eclat::Json& def(const std::string& name) { return doc_.root().at("$defs").at(name); }
    static std::set<std::string> property_names(const eclat::Json& object_schema) {
        std::set<std::string> names;
        for (const auto& [key, value] : object_schema.at("properties").items()) names.insert(key);
        return names;
    }
    static std::vector<std::string> strings(const eclat::Json& list) { return list.get<std::vector<std::string>>(); }
    eclat::JsonDocument doc_ = eclat::JsonDocument::parse("{}", "");
};

TEST_F(SceneLoaderSchema, IsDraft2020_12AndClosed) {
    EXPECT_EQ(doc_.root().at("$schema"), "https://json-schema.org/draft/2020-12/schema");
    EXPECT_EQ(doc_.root().at("type"), "object");
    EXPECT_EQ(doc_.root().at("additionalProperties"), false);
}

TEST_F(SceneLoaderSchema, TopLevelPropertiesEqualTheLoadersKeys) { EXPECT_EQ(property_names(doc_.root()), kTopLevelKeys); }

TEST_F(SceneLoaderSchema, MaterialPropertiesEqualTheLoadersKeys) {
    EXPECT_EQ(property_names(def("material")), kMaterialKeys);
    EXPECT_EQ(def("material").at("additionalProperties"), false);
    // An override takes every key a material takes, and the "maps" switches.
    std::set<std::string> override_keys = kMaterialKeys;
    override_keys.insert("maps");
    EXPECT_EQ(property_names(def("gltfMaterialOverride")), override_keys);
}

TEST_F(SceneLoaderSchema, NestedObjectPropertiesEqualTheLoadersKeys) {
    for (const auto& [name, keys] : kOtherObjectKeys) {
        SCOPED_TRACE(name);
        EXPECT_EQ(property_names(def(name)), keys);
        EXPECT_EQ(def(name).at("additionalProperties"), false);
    }
}

TEST_F(SceneLoaderSchema, EnumsEqualTheLoadersChoices) {
    EXPECT_EQ(strings(def("viewMode").at("enum")), eclat::view_mode_names());
    EXPECT_EQ(strings(def("displacement").at("enum")), (std::vector<std::string>{"vertex", "tessellated", "off"}));
    EXPECT_EQ(strings(def("mesh").at("properties").at("shape").at("enum")),
              (std::vector<std::string>{"uvsphere", "plane", "cube", "mirrored-plane"}));
    EXPECT_EQ(strings(def("light").at("properties").at("type").at("enum")),
              (std::vector<std::string>{"directional", "point", "spot"}));
    EXPECT_EQ(strings(def("textureObject").at("properties").at("wrap").at("enum")),
              (std::vector<std::string>{"repeat", "clamp", "mirror"}));
    EXPECT_EQ(strings(def("textureObject").at("properties").at("filter").at("enum")),
              (std::vector<std::string>{"linear", "nearest"}));
}

TEST_F(SceneLoaderSchema, RangesMatchTheLoader) {
    auto range = [&](const std::string& object, const std::string& key) {
        const eclat::Json& p = def(object).at("properties").at(key);
        return std::pair{p.at("minimum").get<double>(), p.at("maximum").get<double>()};
    };
    EXPECT_EQ(range("camera", "fovY"), (std::pair{1.0, 179.0}));
    EXPECT_EQ(range("material", "occlusionStrength"), (std::pair{0.0, 1.0}));
    EXPECT_EQ(range("material", "normalScale"), (std::pair{-100.0, 100.0}));
    EXPECT_EQ(range("textureObject", "uvSet"), (std::pair{0.0, 1.0}));
    EXPECT_EQ(range("uvsphereMesh", "segments"), (std::pair{3.0, 4096.0}));
    EXPECT_EQ(range("uvsphereMesh", "rings"), (std::pair{2.0, 4096.0}));
    EXPECT_EQ(range("phong", "shininess"), (std::pair{0.0, 1e4}));
    EXPECT_EQ(range("ambient", "intensity"), (std::pair{0.0, 1e6}));
}

}  // namespace

// ---- Display settings and the shadow switch (issue 10) --------------------------------------

using SceneLoaderDisplay = SceneFiles;

TEST_F(SceneLoaderDisplay, ExposureTonemapAndShadowsAreRead) {
    Scene scene = load(R"({"exposure": -1.5, "tonemap": "agx", "shadows": false})");
    ASSERT_TRUE(scene.display.exposure.has_value());
    EXPECT_FLOAT_EQ(*scene.display.exposure, -1.5f);
    EXPECT_EQ(scene.display.tonemap, eclat::ToneMapper::agx);
    EXPECT_FALSE(scene.shadows);
    // A physical camera: f/8, 1/125 s, ISO 100 is EV100 log2(64 · 125) = 12.966, so 9.1526 − 12.966 stops.
    Scene camera = load(R"({"exposure_camera": {"aperture": 8, "shutter": 0.008, "iso": 100}})");
    EXPECT_NEAR(camera.display.exposure.value_or(0.0f), std::log2(683.0 / 1.2) - std::log2(64.0 / 0.008), 1e-5);
    Scene plain = load("{}");  // unset: the pass graph decides; shadows on
    EXPECT_FALSE(plain.display.exposure.has_value());
    EXPECT_FALSE(plain.display.tonemap.has_value());
    EXPECT_TRUE(plain.shadows);
}

// "look" (Filmic's, graph/tone_mapping.hpp) goes with "tonemap": read with filmic, refused at
// /look beside another curve or when it is no look of Filmic's.
TEST_F(SceneLoaderDisplay, LookIsReadWithFilmicAndRefusedWithoutIt) {
    Scene scene = load(R"({"tonemap": "filmic", "look": "high-contrast"})");
    EXPECT_EQ(scene.display.look, eclat::FilmicLook::high_contrast);
    EXPECT_EQ(scene.display.look_where.pointer, "/look");
    Scene alone = load(R"({"look": "Very Low Contrast"})");  // the pass graph's curve may be filmic
    EXPECT_EQ(alone.display.look, eclat::FilmicLook::very_low_contrast);
    EXPECT_FALSE(alone.display.tonemap.has_value());
    const std::string other = R"({"tonemap": "aces", "look": "High Contrast"})";
    EXPECT_EQ(error(other).rfind(at(other, "\"High Contrast\"") + ": /look: ", 0), 0u) << error(other);
    const std::string unknown = R"({"tonemap": "filmic", "look": "Punchy"})";
    EXPECT_EQ(error(unknown).rfind(at(unknown, "\"Punchy\"") + ": /look: unknown Filmic look", 0), 0u) << error(unknown);
}

TEST_F(SceneLoaderDisplay, BadValuesNameThePlace) {
    const std::string curve = R"({"tonemap": "filmick"})";
    EXPECT_EQ(error(curve).rfind(at(curve, "\"filmick\"") + ": /tonemap: ", 0), 0u) << error(curve);
    const std::string stops = R"({"exposure": 99})";
    EXPECT_EQ(error(stops).rfind(at(stops, "99") + ": /exposure: value 99 is out of range", 0), 0u) << error(stops);
}
