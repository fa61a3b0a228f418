// The material parameter table (assets/material_params.hpp) and its glTF door
// (assets/gltf_material_params.hpp): each row reads and writes its own Material field and
// defaults to what a Material starts with; the scene schema and docs/materials.md say what the
// table says; ECLAT_materials_height and Blender extras are checked as a scene file is, with
// the same messages, and give the same Material for the same values.
#include "assets/material_params.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "assets/gltf_material_params.hpp"
#include "core/file_io.hpp"
#include "scene/scene_loader.hpp"

namespace fs = std::filesystem;
using eclat::Material;
using eclat::MaterialParam;
using eclat::ParamType;
using eclat::ParamValue;
using eclat::gltf_detail::ExtrasParams;

namespace {

const fs::path kSource(ECLAT_SOURCE_DIR);
const std::string kExtensionPointer = "/materials/0/extensions/ECLAT_materials_height";
const std::string kExtrasPointer = "/materials/0/extras";

// What the loader's fail does, less the line:col it looks up in the file's JSON.
const eclat::gltf_detail::Fail kFail = [](const std::string& pointer, const std::string& message) {
    throw eclat::Error({"model.gltf", 0, 0, pointer}, message);
};

tinygltf::Value object(std::initializer_list<std::pair<const std::string, tinygltf::Value>> members) {
    return tinygltf::Value(tinygltf::Value::Object(members));
}

// The message and pointer of the Error `read` throws (a failure if it throws none).
template <typename Read>
std::pair<std::string, std::string> error_of(Read&& read) {
    try {
        read();
    } catch (const eclat::Error& e) {
        return {e.where().pointer, e.message()};
    }
    ADD_FAILURE() << "no error";
    return {};
}

// A value of the row's type that differs from its default (and from any other row's test value).
ParamValue test_value(const MaterialParam& row, int salt) {
    switch (row.type) {
        case ParamType::number: {
            double v = std::isfinite(row.max) ? row.min + (row.max - row.min) * (0.25 + 0.01 * salt) : row.min + 0.3 + salt;
            return static_cast<float>(v);
        }
        case ParamType::choice: return ParamValue(std::in_place_type<int>, row.choices.back().value);
        case ParamType::boolean: return !std::get<bool>(row.fallback);
        case ParamType::rgb: return glm::vec3(0.1f * salt, 0.2f, 0.3f);
        case ParamType::rgba: return glm::vec4(0.1f * salt, 0.2f, 0.3f, 0.4f);
    }
    return {};
}

// ---- The table -----------------------------------------------------------------------------

TEST(MaterialParams, EveryDefaultIsWhatAMaterialStartsWith) {
    const Material fresh;
    for (const MaterialParam& row : eclat::material_params()) EXPECT_EQ(row.get(fresh), row.fallback) << row.field;
}

TEST(MaterialParams, EachRowSetsItsOwnFieldAndNoOther) {
    const auto rows = eclat::material_params();
    for (std::size_t i = 0; i < rows.size(); ++i) {
        Material m;
        const ParamValue v = test_value(rows[i], static_cast<int>(i));
        ASSERT_NE(v, rows[i].fallback) << rows[i].field;
        rows[i].set(m, v);
        for (std::size_t j = 0; j < rows.size(); ++j)
            EXPECT_EQ(rows[j].get(m), j == i ? v : rows[j].fallback)
                << "setting " << rows[i].field << " changed " << rows[j].field;
    }
    // Spot checks against the Material members by name, in case get and set agree on the wrong one.
    Material m;
    eclat::material_param("height_scale").set(m, 0.07f);
    eclat::material_param("phong.kd").set(m, 0.3f);
    eclat::material_param("displacement").set(m, ParamValue(std::in_place_type<int>, static_cast<int>(eclat::Displacement::off)));
    EXPECT_FLOAT_EQ(m.height_scale, 0.07f);
    EXPECT_FLOAT_EQ(m.phong.kd, 0.3f);
    EXPECT_EQ(m.displacement, eclat::Displacement::off);
    EXPECT_THROW(eclat::material_param("no_such_field"), std::out_of_range);
}

TEST(MaterialParams, FieldsAndEachDoorsKeysAreUnique) {
    std::set<std::string> fields, scene, extension, extras;
    for (const MaterialParam& row : eclat::material_params()) {
        EXPECT_TRUE(fields.insert(std::string(row.field)).second) << row.field;
        if (!row.scene_key.empty()) {
            EXPECT_TRUE(scene.insert(std::string(row.scene_group) + "/" + std::string(row.scene_key)).second) << row.scene_key;
        }
        if (!row.height_extension_key.empty()) {
            EXPECT_TRUE(extension.insert(std::string(row.height_extension_key)).second) << row.height_extension_key;
        }
        if (!row.extras_key.empty()) {
            EXPECT_TRUE(extras.insert(std::string(row.extras_key)).second) << row.extras_key;
        }
        if (row.type == ParamType::number) {
            EXPECT_LT(row.min, row.max) << row.field;
        }
        EXPECT_EQ(row.type == ParamType::choice, !row.choices.empty()) << row.field;
    }
}

// The glTF door reads scalars only; a colour row given a glTF key would need the element pointer.
TEST(MaterialParams, GltfDoorRowsAreScalars) {
    for (const MaterialParam& row : eclat::material_params())
        if (!row.height_extension_key.empty() || !row.extras_key.empty()) {
            EXPECT_TRUE(row.type == ParamType::number || row.type == ParamType::choice || row.type == ParamType::boolean)
                << row.field;
        }
}

// Every key a scene material (or a glTF override) accepts besides its textures is a row, with
// the schema's range, default and choices.
TEST(MaterialParams, SceneSchemaDescribesEverySceneRow) {
    const eclat::Json schema = eclat::Json::parse(eclat::read_text_file(kSource / "scenes" / "schema" / "scene.schema.json"));
    const eclat::Json& defs = schema.at("$defs");
    auto property = [&](const eclat::Json& object_schema, const std::string& key) -> const eclat::Json* {
        const eclat::Json& props = object_schema.at("properties");
        if (!props.contains(key)) return nullptr;
        const eclat::Json* p = &props.at(key);
        if (p->contains("$ref")) {
            const std::string ref = p->at("$ref").get<std::string>();
            return &defs.at(ref.substr(ref.rfind('/') + 1));
        }
        return p;
    };
    std::set<std::string> material_keys, override_keys;
    for (const MaterialParam& row : eclat::material_params()) {
        if (row.scene_key.empty()) continue;
        const std::string key(row.scene_key);
        const std::string top = row.scene_group.empty() ? key : std::string(row.scene_group);
        material_keys.insert(top);
        if (row.scene_override) override_keys.insert(top);
        for (const char* owner : {"material", "gltfMaterialOverride"}) {
            if (std::string(owner) == "gltfMaterialOverride" && !row.scene_override) continue;
            const eclat::Json* p = property(defs.at(owner), top);
            ASSERT_NE(p, nullptr) << owner << " has no " << top;
            if (!row.scene_group.empty()) p = property(*p, key);
            ASSERT_NE(p, nullptr) << owner << "/" << top << " has no " << key;
            switch (row.type) {
                case ParamType::number:
                    EXPECT_EQ(p->at("type"), "number") << key;
                    EXPECT_EQ(p->at("minimum").get<double>(), row.min) << key;
                    EXPECT_EQ(p->at("maximum").get<double>(), row.max) << key;
                    if (p->contains("default")) {
                        EXPECT_EQ(p->at("default").get<float>(), std::get<float>(row.fallback)) << key;
                    }
                    break;
                case ParamType::choice: {
                    EXPECT_EQ(p->at("enum").get<std::vector<std::string>>(), eclat::choice_names(row)) << key;
                    const std::vector<std::string> names = eclat::choice_names(row);
                    auto named = std::find(names.begin(), names.end(), p->at("default").get<std::string>());
                    ASSERT_NE(named, names.end()) << key;
                    EXPECT_EQ(row.choices[static_cast<std::size_t>(named - names.begin())].value, std::get<int>(row.fallback))
                        << key;
                    break;
                }
                case ParamType::boolean: EXPECT_EQ(p->at("type"), "boolean") << key; break;
                case ParamType::rgb: EXPECT_EQ(p, &defs.at("vec3")) << key; break;
                case ParamType::rgba: EXPECT_EQ(p, &defs.at("vec4")) << key; break;
            }
        }
    }
    // The other way round: what the schema allows that is no row is a texture (or override toggles).
    for (const auto& [key, value] : defs.at("material").at("properties").items())
        if (!material_keys.count(key)) {
            EXPECT_EQ(key.substr(key.size() - 7), "Texture") << key;
        }
    // An override takes every key a material takes, and the "maps" switches.
    for (const auto& [key, value] : defs.at("gltfMaterialOverride").at("properties").items())
        if (!override_keys.count(key)) {
            EXPECT_TRUE(key == "maps" || defs.at("material").at("properties").contains(key)) << key;
        }
}

TEST(MaterialParams, DocsListTheTableAsItIs) {
    const std::string docs = eclat::read_text_file(kSource / "docs" / "materials.md");
    EXPECT_NE(docs.find(eclat::material_params_markdown()), std::string::npos) << "docs/materials.md should contain, verbatim:\n"
                                                                               << eclat::material_params_markdown();
}

TEST(MaterialParams, ChoicesParseStraightToTheEnum) {
    const MaterialParam& alpha = eclat::material_param("alpha_mode");
    ParamValue v;
    EXPECT_EQ(eclat::check_param(alpha, eclat::Json("MASK"), v), "");
    EXPECT_EQ(std::get<int>(v), static_cast<int>(eclat::AlphaMode::mask));
    EXPECT_EQ(eclat::check_param(alpha, eclat::Json("BLND"), v),
              "unknown value 'BLND' (did you mean 'BLEND'?); expected one of: OPAQUE, MASK, BLEND");
    const MaterialParam& displacement = eclat::material_param("displacement");
    EXPECT_EQ(eclat::check_param(displacement, eclat::Json("tessellated"), v), "");
    EXPECT_EQ(std::get<int>(v), static_cast<int>(eclat::Displacement::tessellated));
    EXPECT_EQ(eclat::check_param(displacement, eclat::Json(2), v), "expected a string, found number");
    EXPECT_EQ(eclat::check_param(eclat::material_param("double_sided"), eclat::Json("yes"), v),
              "expected true or false, found string");
}

// ---- The glTF door -------------------------------------------------------------------------

TEST(GltfMaterialParams, HeightExtensionSetsScaleAndOffset) {
    Material m;
    eclat::gltf_detail::read_height_extension_params(object({{"heightTexture", object({{"index", tinygltf::Value(0)}})},
                                                             {"scale", tinygltf::Value(0.05)},
                                                             {"offset", tinygltf::Value(-2)}}),
                                                     kExtensionPointer, m, kFail);
    EXPECT_FLOAT_EQ(m.height_scale, 0.05f);
    EXPECT_FLOAT_EQ(m.height_offset, -2.0f);
    EXPECT_EQ(m.phong.ka, Material{}.phong.ka);
}

TEST(GltfMaterialParams, AbsentKeysKeepTheDefaults) {
    Material m;
    eclat::gltf_detail::read_height_extension_params(object({{"heightTexture", object({})}}), kExtensionPointer, m, kFail);
    eclat::gltf_detail::read_extras_params(object({{"unrelated", tinygltf::Value(std::string("x"))}}), kExtrasPointer,
                                           ExtrasParams::height, m, kFail);
    eclat::gltf_detail::read_extras_params(tinygltf::Value(), kExtrasPointer, ExtrasParams::phong, m, kFail);
    for (const MaterialParam& row : eclat::material_params()) EXPECT_EQ(row.get(m), row.fallback) << row.field;
}

TEST(GltfMaterialParams, AStringScaleIsAnErrorAtItsPointer) {
    Material m;
    auto [pointer, message] = error_of([&] {
        eclat::gltf_detail::read_height_extension_params(object({{"scale", tinygltf::Value(std::string("x"))}}),
                                                         kExtensionPointer, m, kFail);
    });
    EXPECT_EQ(pointer, "/materials/0/extensions/ECLAT_materials_height/scale");
    EXPECT_EQ(message, "expected a number, found string");
    auto offset = error_of([&] {
        eclat::gltf_detail::read_height_extension_params(object({{"offset", tinygltf::Value(true)}}), kExtensionPointer, m,
                                                         kFail);
    });
    EXPECT_EQ(offset.first, "/materials/0/extensions/ECLAT_materials_height/offset");
    EXPECT_EQ(offset.second, "expected a number, found boolean");
    EXPECT_FLOAT_EQ(m.height_scale, Material{}.height_scale);
}

TEST(GltfMaterialParams, OutOfRangeIsAnErrorNamingTheRange) {
    Material m;
    auto [pointer, message] = error_of([&] {
        eclat::gltf_detail::read_height_extension_params(object({{"scale", tinygltf::Value(2000)}}), kExtensionPointer, m, kFail);
    });
    EXPECT_EQ(pointer, "/materials/0/extensions/ECLAT_materials_height/scale");
    EXPECT_EQ(message, "value 2000 is out of range [-1000.0, 1000.0]");
    auto real = error_of([&] {
        eclat::gltf_detail::read_extras_params(object({{"height_offset", tinygltf::Value(-1000.5)}}), kExtrasPointer,
                                               ExtrasParams::height, m, kFail);
    });
    EXPECT_EQ(real.first, "/materials/0/extras/height_offset");
    EXPECT_EQ(real.second, "value -1000.5 is out of range [-1000.0, 1000.0]");
    auto shininess = error_of([&] {
        eclat::gltf_detail::read_extras_params(object({{"shininess", tinygltf::Value(-1)}}), kExtrasPointer, ExtrasParams::phong,
                                               m, kFail);
    });
    EXPECT_EQ(shininess.first, "/materials/0/extras/shininess");
    EXPECT_EQ(shininess.second, "value -1 is out of range [0.0, 10000.0]");
    // The range is closed: its ends are accepted.
    eclat::gltf_detail::read_height_extension_params(object({{"scale", tinygltf::Value(-1000)}}), kExtensionPointer, m, kFail);
    EXPECT_FLOAT_EQ(m.height_scale, -1000.0f);
}

TEST(GltfMaterialParams, ExtrasSetEachKeyOfTheirGroupOnly) {
    const tinygltf::Value extras = object({{"height_texture", tinygltf::Value(std::string("h.png"))},
                                           {"height_scale", tinygltf::Value(0.05)},
                                           {"height_offset", tinygltf::Value(0.5)},
                                           {"ka", tinygltf::Value(0.25)},
                                           {"kd", tinygltf::Value(1)},
                                           {"ks", tinygltf::Value(0.125)},
                                           {"shininess", tinygltf::Value(200)},
                                           {"blender_prop", tinygltf::Value(std::string("kept"))}});
    Material height;
    eclat::gltf_detail::read_extras_params(extras, kExtrasPointer, ExtrasParams::height, height, kFail);
    EXPECT_FLOAT_EQ(height.height_scale, 0.05f);
    EXPECT_FLOAT_EQ(height.height_offset, 0.5f);
    EXPECT_FLOAT_EQ(height.phong.ka, Material{}.phong.ka);
    Material phong;
    eclat::gltf_detail::read_extras_params(extras, kExtrasPointer, ExtrasParams::phong, phong, kFail);
    EXPECT_FLOAT_EQ(phong.phong.ka, 0.25f);
    EXPECT_FLOAT_EQ(phong.phong.kd, 1.0f);
    EXPECT_FLOAT_EQ(phong.phong.ks, 0.125f);
    EXPECT_FLOAT_EQ(phong.phong.shininess, 200.0f);
    EXPECT_FLOAT_EQ(phong.height_scale, Material{}.height_scale);
    // The extension has no Phong keys: a "ka" there is left alone, as any unknown key.
    Material ext;
    eclat::gltf_detail::read_height_extension_params(object({{"ka", tinygltf::Value(5)}}), kExtensionPointer, ext, kFail);
    EXPECT_FLOAT_EQ(ext.phong.ka, Material{}.phong.ka);
}

TEST(GltfMaterialParams, WrongTypeInExtrasNamesTheKey) {
    Material m;
    auto [pointer, message] = error_of([&] {
        eclat::gltf_detail::read_extras_params(object({{"ks", object({})}}), kExtrasPointer, ExtrasParams::phong, m, kFail);
    });
    EXPECT_EQ(pointer, "/materials/0/extras/ks");
    EXPECT_EQ(message, "expected a number, found object");
    auto height = error_of([&] {
        eclat::gltf_detail::read_extras_params(object({{"height_scale", tinygltf::Value(std::string("0.1"))}}), kExtrasPointer,
                                               ExtrasParams::height, m, kFail);
    });
    EXPECT_EQ(height.first, "/materials/0/extras/height_scale");
    EXPECT_EQ(height.second, "expected a number, found string");
}

// ---- Both doors alike ----------------------------------------------------------------------

class BothDoors : public ::testing::Test {
protected:
    BothDoors() {
        dir_ = fs::path(::testing::TempDir()) /
               (std::string("eclat_BothDoors_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }

    // The material "m" of a scene whose materials section is `material`.
    Material scene_material(const std::string& material) {
        const fs::path file = dir_ / "scene.json";
        std::ofstream(file) << "{\"materials\": {\"m\": " << material << "}}";
        eclat::Scene scene = eclat::load_scene(file);
        EXPECT_EQ(scene.materials.size(), 1u);
        return scene.materials.empty() ? Material{} : scene.materials[0];
    }

    // The scene's error message, less its "file:line:col: pointer: " prefix.
    std::string scene_error(const std::string& material, const std::string& pointer) {
        try {
            scene_material(material);
        } catch (const eclat::Error& e) {
            EXPECT_EQ(e.where().pointer, pointer);
            return e.message();
        }
        ADD_FAILURE() << "the scene loaded";
        return {};
    }

    fs::path dir_;
};

TEST_F(BothDoors, SameValuesGiveTheSameMaterial) {
    const Material from_scene = scene_material(
        R"({"heightScale": 0.05, "heightOffset": 0.5, "phong": {"ka": 0.25, "kd": 0.7, "ks": 0.125, "shininess": 64}})");
    Material from_extension, from_extras;
    eclat::gltf_detail::read_height_extension_params(object({{"scale", tinygltf::Value(0.05)}, {"offset", tinygltf::Value(0.5)}}),
                                                     kExtensionPointer, from_extension, kFail);
    const tinygltf::Value extras = object({{"height_scale", tinygltf::Value(0.05)},
                                           {"height_offset", tinygltf::Value(0.5)},
                                           {"ka", tinygltf::Value(0.25)},
                                           {"kd", tinygltf::Value(0.7)},
                                           {"ks", tinygltf::Value(0.125)},
                                           {"shininess", tinygltf::Value(64)}});
    eclat::gltf_detail::read_extras_params(extras, kExtrasPointer, ExtrasParams::height, from_extras, kFail);
    eclat::gltf_detail::read_extras_params(extras, kExtrasPointer, ExtrasParams::phong, from_extras, kFail);
    from_extension.phong = from_scene.phong;  // the extension carries no Phong keys
    for (const MaterialParam& row : eclat::material_params()) {
        if (row.field == "displacement" || row.type != ParamType::number) continue;
        EXPECT_EQ(row.get(from_extension), row.get(from_scene)) << row.field;
        EXPECT_EQ(row.get(from_extras), row.get(from_scene)) << row.field;
    }
    EXPECT_FLOAT_EQ(from_scene.height_scale, 0.05f);
    EXPECT_FLOAT_EQ(from_scene.phong.shininess, 64.0f);
}

TEST_F(BothDoors, SameBadValuesGiveTheSameMessage) {
    struct Case {
        std::string scene;   // a scene material
        std::string key;     // the parameter's scene key (its pointer under /materials/m)
        tinygltf::Value value;
    };
    const std::vector<Case> cases = {
        {R"({"heightScale": "x"})", "heightScale", tinygltf::Value(std::string("x"))},
        {R"({"heightScale": 2000})", "heightScale", tinygltf::Value(2000)},
        {R"({"heightScale": -1000.5})", "heightScale", tinygltf::Value(-1000.5)},
        {R"({"heightOffset": true})", "heightOffset", tinygltf::Value(true)},
        {R"({"heightOffset": [1]})", "heightOffset", tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(1)})},
    };
    for (const Case& c : cases) {
        const std::string scene = scene_error(c.scene, "/materials/m/" + c.key);
        const MaterialParam& row = c.key == "heightScale" ? eclat::material_param("height_scale")
                                                          : eclat::material_param("height_offset");
        Material m;
        auto extension = error_of([&] {
            eclat::gltf_detail::read_height_extension_params(object({{std::string(row.height_extension_key), c.value}}),
                                                             kExtensionPointer, m, kFail);
        });
        auto extras = error_of([&] {
            eclat::gltf_detail::read_extras_params(object({{std::string(row.extras_key), c.value}}), kExtrasPointer,
                                                   ExtrasParams::height, m, kFail);
        });
        EXPECT_FALSE(scene.empty()) << c.scene;
        EXPECT_EQ(extension.second, scene) << c.scene;
        EXPECT_EQ(extras.second, scene) << c.scene;
        EXPECT_EQ(extension.first, kExtensionPointer + "/" + std::string(row.height_extension_key));
        EXPECT_EQ(extras.first, kExtrasPointer + "/" + std::string(row.extras_key));
    }
    // A Phong key: the scene's phong.ks and the extras' ks.
    const std::string scene = scene_error(R"({"phong": {"ks": -0.5}})", "/materials/m/phong/ks");
    Material m;
    auto extras = error_of([&] {
        eclat::gltf_detail::read_extras_params(object({{"ks", tinygltf::Value(-0.5)}}), kExtrasPointer, ExtrasParams::phong, m,
                                               kFail);
    });
    EXPECT_EQ(extras.second, scene);
    EXPECT_EQ(scene, "value -0.5 is out of range [0.0, 1000.0]");
}

TEST(GltfMaterialParams, ValuesConvertToJsonAsTheyWereWritten) {
    EXPECT_EQ(eclat::gltf_detail::value_to_json(tinygltf::Value(3)).dump(), "3");
    EXPECT_EQ(eclat::gltf_detail::value_to_json(tinygltf::Value(2.5)).dump(), "2.5");
    EXPECT_EQ(eclat::gltf_detail::value_to_json(tinygltf::Value(std::string("x"))).dump(), "\"x\"");
    EXPECT_EQ(eclat::gltf_detail::value_to_json(object({{"a", tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(false)})}}))
                  .dump(),
              "{\"a\":[false]}");
    EXPECT_TRUE(eclat::gltf_detail::value_to_json(tinygltf::Value()).is_null());
}

}  // namespace
