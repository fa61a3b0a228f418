#include "render/program.hpp"

#include <vector>

#include "core/error.hpp"
#include "render/shader_source.hpp"

namespace eclat {

namespace {

std::size_t linked = 0;

std::string shader_log(GLuint shader) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
    return log;
}

GlShader compile_stage(GLenum stage, const std::string& file, const ProgramFiles& files) {
    ShaderSource source = assemble_shader(file, files.defines);
    GlShader shader(glCreateShader(stage));
    const char* text = source.text.c_str();
    glShaderSource(shader.get(), 1, &text, nullptr);
    glCompileShader(shader.get());
    GLint ok = GL_FALSE;
    glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
    if (!ok) {
        std::string log = translate_shader_log(shader_log(shader.get()), source);
        throw Error({source.files.front()}, "shader compile failed (program '" + files.name + "'):\n" + log);
    }
    return shader;
}

}  // namespace

GlProgram build_program(const ProgramFiles& files) {
    struct Stage {
        GLenum type;
        const std::string* file;
    };
    const Stage stages[] = {{GL_VERTEX_SHADER, &files.vertex},
                            {GL_TESS_CONTROL_SHADER, &files.tess_control},
                            {GL_TESS_EVALUATION_SHADER, &files.tess_eval},
                            {GL_GEOMETRY_SHADER, &files.geometry},
                            {GL_FRAGMENT_SHADER, &files.fragment}};
    std::vector<GlShader> compiled;
    for (const auto& s : stages)
        if (!s.file->empty()) compiled.push_back(compile_stage(s.type, *s.file, files));

    GlProgram program(glCreateProgram());
    for (const auto& shader : compiled) glAttachShader(program.get(), shader.get());
    glLinkProgram(program.get());
    GLint ok = GL_FALSE;
    glGetProgramiv(program.get(), GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetProgramiv(program.get(), GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
        glGetProgramInfoLog(program.get(), length, nullptr, log.data());
        throw Error({files.fragment.empty() ? files.vertex : files.fragment},
                    "shader link failed (program '" + files.name + "'): " + log.c_str());
    }
    for (const auto& shader : compiled) glDetachShader(program.get(), shader.get());
    ++linked;
    return program;
}

std::size_t linked_programs() { return linked; }

}  // namespace eclat
