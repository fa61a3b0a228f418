// The C++ mirror of the uniform blocks (render/frame/shader_interface.hpp) against what the driver
// made of shaders/include/interface.glsl: the engine's phong program (plain and tessellated) is
// asked for every member of the Frame and Object blocks, its offset, type and array size, and
// each block's size and binding. A member added on one side only, a reordering, or an ivec4
// mirrored as a vec4 fails here instead of drawing garbage.
#include <gtest/gtest.h>

#include <cctype>
#include <cstddef>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "assets/material.hpp"
#include "graph/pass_graph_parse.hpp"
#include "graph/view_mode.hpp"
#include "render/gl_object.hpp"
#include "render/gpu_mesh.hpp"
#include "render/program.hpp"
#include "render/renderer.hpp"
#include "render/shader_source.hpp"
#include "render/frame/shader_interface.hpp"
#include "render_fixture.hpp"

namespace eclat::test {
namespace {

template <typename T>
constexpr GLenum gl_type();
template <>
constexpr GLenum gl_type<glm::mat4>() {
    return GL_FLOAT_MAT4;
}
template <>
constexpr GLenum gl_type<glm::vec4>() {
    return GL_FLOAT_VEC4;
}
template <>
constexpr GLenum gl_type<glm::ivec4>() {
    return GL_INT_VEC4;
}

// One active uniform of a block as C++ lays it out.
struct Field {
    std::string name;   // as GL names it: "u_lights[2].spot", "u_material_maps[0].uv_transform[0]"
    std::size_t offset;
    GLenum type;
    int array_size;
    int array_stride = 0;  // bytes between elements, as the C++ array has them
};

template <typename T>
Field field(std::string name, std::size_t offset) {
    return {std::move(name), offset, gl_type<T>(), 1};
}
template <typename T, std::size_t N>
Field array_field(std::string name, std::size_t offset, const T (&)[N]) {
    return {std::move(name), offset, gl_type<T>(), static_cast<int>(N), static_cast<int>(sizeof(T))};
}

std::vector<Field> frame_fields() {
    const FrameBlock b{};
    std::vector<Field> f = {
        field<glm::mat4>("u_view", offsetof(FrameBlock, view)),
        field<glm::mat4>("u_projection", offsetof(FrameBlock, projection)),
        field<glm::vec4>("u_ambient", offsetof(FrameBlock, ambient)),
        field<glm::ivec4>("u_frame_params", offsetof(FrameBlock, params)),
        field<glm::vec4>("u_viewport", offsetof(FrameBlock, viewport)),
    };
    for (int i = 0; i < kMaxLights; ++i) {
        const std::string light = "u_lights[" + std::to_string(i) + "].";
        const std::size_t base = offsetof(FrameBlock, lights) + static_cast<std::size_t>(i) * sizeof(LightBlock);
        f.push_back(field<decltype(b.lights[0].position)>(light + "position", base + offsetof(LightBlock, position)));
        f.push_back(field<decltype(b.lights[0].color)>(light + "color", base + offsetof(LightBlock, color)));
        f.push_back(field<decltype(b.lights[0].spot)>(light + "spot", base + offsetof(LightBlock, spot)));
        f.push_back(field<decltype(b.lights[0].params)>(light + "params", base + offsetof(LightBlock, params)));
    }
    f.push_back(field<decltype(b.display)>("u_display", offsetof(FrameBlock, display)));
    f.push_back(array_field("u_shadow_matrices[0]", offsetof(FrameBlock, shadow_matrices), b.shadow_matrices));
    f.push_back(array_field("u_shadow_params[0]", offsetof(FrameBlock, shadow_params), b.shadow_params));
    f.push_back(array_field("u_point_shadow_params[0]", offsetof(FrameBlock, point_shadow_params), b.point_shadow_params));
    return f;
}

std::vector<Field> object_fields() {
    const ObjectBlock b{};
    std::vector<Field> f = {
        field<glm::mat4>("u_model_view", offsetof(ObjectBlock, model_view)),
        field<glm::mat4>("u_normal_matrix", offsetof(ObjectBlock, normal_matrix)),
        field<glm::vec4>("u_base_color_factor", offsetof(ObjectBlock, base_color_factor)),
        field<glm::vec4>("u_phong", offsetof(ObjectBlock, phong)),
        field<glm::vec4>("u_map_params", offsetof(ObjectBlock, map_params)),
        field<glm::ivec4>("u_mode", offsetof(ObjectBlock, mode)),
        field<glm::vec4>("u_specular", offsetof(ObjectBlock, specular)),
        field<glm::vec4>("u_emissive", offsetof(ObjectBlock, emissive)),
    };
    for (int k = 0; k < kMapCount; ++k) {
        const std::string map = "u_material_maps[" + std::to_string(k) + "].";
        const std::size_t base = offsetof(ObjectBlock, maps) + static_cast<std::size_t>(k) * sizeof(MapBlock);
        f.push_back(field<decltype(b.maps[0].state)>(map + "state", base + offsetof(MapBlock, state)));
        f.push_back(array_field(map + "uv_transform[0]", base + offsetof(MapBlock, uv_transform), b.maps[0].uv_transform));
    }
    f.push_back(field<glm::ivec4>("u_deform", offsetof(ObjectBlock, deform)));
    return f;
}

void expect_block(GLuint program, const char* block, GLuint binding, std::size_t size, const std::vector<Field>& fields) {
    SCOPED_TRACE(block);
    const GLuint index = glGetUniformBlockIndex(program, block);
    ASSERT_NE(index, GL_INVALID_INDEX);
    GLint data_size = 0, active = 0, bound = -1;
    glGetActiveUniformBlockiv(program, index, GL_UNIFORM_BLOCK_DATA_SIZE, &data_size);
    glGetActiveUniformBlockiv(program, index, GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS, &active);
    glGetActiveUniformBlockiv(program, index, GL_UNIFORM_BLOCK_BINDING, &bound);
    EXPECT_EQ(static_cast<std::size_t>(data_size), size);
    EXPECT_EQ(static_cast<GLuint>(bound), binding);
    // std140 keeps every member active, so the count says no GLSL member is missing here.
    EXPECT_EQ(static_cast<std::size_t>(active), fields.size());

    std::vector<const GLchar*> names;
    for (const Field& f : fields) names.push_back(f.name.c_str());
    std::vector<GLuint> indices(fields.size(), GL_INVALID_INDEX);
    glGetUniformIndices(program, static_cast<GLsizei>(names.size()), names.data(), indices.data());
    for (std::size_t i = 0; i < fields.size(); ++i) ASSERT_NE(indices[i], GL_INVALID_INDEX) << fields[i].name;
    auto query = [&](GLenum what) {
        std::vector<GLint> out(fields.size(), -1);
        glGetActiveUniformsiv(program, static_cast<GLsizei>(indices.size()), indices.data(), what, out.data());
        return out;
    };
    const std::vector<GLint> offsets = query(GL_UNIFORM_OFFSET), types = query(GL_UNIFORM_TYPE), sizes = query(GL_UNIFORM_SIZE),
                             blocks = query(GL_UNIFORM_BLOCK_INDEX), strides = query(GL_UNIFORM_ARRAY_STRIDE);
    for (std::size_t i = 0; i < fields.size(); ++i) {
        SCOPED_TRACE(fields[i].name);
        EXPECT_EQ(static_cast<GLuint>(blocks[i]), index);
        EXPECT_EQ(static_cast<std::size_t>(offsets[i]), fields[i].offset);
        EXPECT_EQ(static_cast<GLenum>(types[i]), fields[i].type);
        EXPECT_EQ(sizes[i], fields[i].array_size);
        // C++ arrays of vec4 and mat4 are tight as well: std140's stride is the element's size.
        if (fields[i].array_size > 1) {
            EXPECT_EQ(strides[i], fields[i].array_stride);
        }
    }
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(ShaderInterface, PhongProgramBlocksMatchTheCppMirror) {
    shared_renderer();  // makes the headless context current
    const PassGraph graph = load_pass_graph(default_pipeline_path());
    const ProgramDesc* phong = graph.find_program("phong");
    ASSERT_NE(phong, nullptr);
    auto locate = [&](const std::string& f) { return f.empty() ? f : resolve_shader_path(f, graph.file); };
    for (bool tessellated : {false, true}) {
        SCOPED_TRACE(tessellated ? "tessellated" : "plain");
        ProgramFiles files{phong->name,   locate(phong->vertex), "", "", locate(phong->geometry), locate(phong->fragment),
                           phong->defines};
        if (tessellated) {
            files.tess_control = locate(phong->tess_control);
            files.tess_eval = locate(phong->tess_eval);
            files.defines["ECLAT_TESSELLATION"] = "1";
        }
        GlProgram program = build_program(files);
        expect_block(program.get(), "Frame", kFrameBlockBinding, sizeof(FrameBlock), frame_fields());
        expect_block(program.get(), "Object", kObjectBlockBinding, sizeof(ObjectBlock), object_fields());
    }
}

// interface.glsl's integer #defines, by name (VIEW_LIT → 0).
std::map<std::string, long> glsl_defines() {
    std::ifstream in(shader_directory() / "include" / "interface.glsl");
    std::map<std::string, long> defines;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string directive, name, value;
        if (!(words >> directive >> name >> value) || directive != "#define") continue;
        if (!std::isdigit(static_cast<unsigned char>(value[0]))) continue;  // not a number: a guard, a macro
        defines[name] = std::stol(value);
    }
    return defines;
}

// The GLSL constants the C++ side writes into the blocks and binds to units: every view mode
// (its --view name upper-cased), map kind, texture unit, vertex input, displacement and alpha
// mode. A value renumbered on one side only draws the wrong thing without any GL error.
TEST(ShaderInterface, GlslDefinesMatchTheCppConstants) {
    const auto defines = glsl_defines();
    auto expect = [&](const std::string& name, long value) {
        auto found = defines.find(name);
        ASSERT_NE(found, defines.end()) << name << " is not #defined in interface.glsl";
        EXPECT_EQ(found->second, value) << name;
    };
    const auto& views = view_mode_names();
    for (std::size_t i = 0; i < views.size(); ++i) {
        std::string name = "VIEW_";
        for (char c : views[i]) name += c == '-' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        expect(name, static_cast<long>(*parse_view_mode(views[i])));
    }
    std::size_t view_defines = 0;
    for (const auto& [name, value] : defines) view_defines += name.rfind("VIEW_", 0) == 0 ? 1 : 0;
    EXPECT_EQ(view_defines, views.size()) << "a VIEW_ define without a view mode, or the reverse";

    expect("MAX_LIGHTS", kMaxLights);
    expect("MAP_COUNT", kMapCount);
    const char* maps[kMapCount] = {"BASE_COLOR", "OCCLUSION", "NORMAL", "HEIGHT", "EMISSIVE"};
    for (int k = 0; k < kMapCount; ++k) {
        expect(std::string("MAP_") + maps[k], k);
        expect(std::string("UNIT_") + maps[k], static_cast<long>(kUnitBaseColor) + k);
    }
    expect("UNIT_PASS_INPUT0", kUnitPassInput0);
    expect("UNIT_SHADOW_MAPS", kUnitShadowMaps);
    expect("UNIT_POINT_SHADOW_MAPS", kUnitPointShadowMaps);
    expect("MAX_SHADOWED_LIGHTS", kMaxShadowedLights);
    expect("DISPLACEMENT_OFF", static_cast<long>(Displacement::off));
    expect("DISPLACEMENT_VERTEX", static_cast<long>(Displacement::vertex));
    expect("DISPLACEMENT_TESSELLATED", static_cast<long>(Displacement::tessellated));
    expect("ALPHA_OPAQUE", static_cast<long>(AlphaMode::opaque));
    expect("ALPHA_MASK", static_cast<long>(AlphaMode::mask));
    expect("ALPHA_BLEND", static_cast<long>(AlphaMode::blend));
    expect("ATTR_POSITION", attribute::position);
    expect("ATTR_NORMAL", attribute::normal);
    expect("ATTR_TANGENT", attribute::tangent);
    expect("ATTR_UV0", attribute::uv0);
    expect("ATTR_UV1", attribute::uv1);
    expect("ATTR_COLOR", attribute::color);
    expect("ATTR_INSTANCE0", attribute::instance0);
    expect("UNIT_JOINT_MATRICES", kUnitJointMatrices);
    expect("UNIT_MORPH_TARGETS", kUnitMorphTargets);
    expect("ATTR_JOINTS0", attribute::joints0);
    expect("ATTR_WEIGHTS0", attribute::weights0);
    expect("ATTR_JOINTS1", attribute::joints1);
    expect("ATTR_WEIGHTS1", attribute::weights1);
    expect("ATTR_DISPLACEMENT_NORMAL", attribute::displacement_normal);
}

}  // namespace
}  // namespace eclat::test
