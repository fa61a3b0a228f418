#pragma once
// GLSL source assembly with a small #include preprocessor. Each file gets a source-string
// number in `#line` directives so driver errors ("0:12(5): error ...", "0(12) : error ...")
// map back to our file and line.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace eclat {

struct ShaderSource {
    std::string text;                    // ready for glShaderSource
    std::vector<std::string> files;      // index = GLSL source-string number used in #line
};

// Directory of the shipped shaders: data_directory()/shaders.
std::filesystem::path shader_directory();

// Reads `path` (relative paths resolve against shader_directory()), expands #include "x"
// relative to the including file (confined to the roots of `path`, core/path_policy.hpp), and
// inserts `defines` after the #version line.
// Throws Error naming file:line for a missing include or an include cycle.
ShaderSource assemble_shader(const std::filesystem::path& path, const std::map<std::string, std::string>& defines);

// Rewrites a driver info log so every "N:LINE" / "N(LINE)" reference names our file:line.
std::string translate_shader_log(const std::string& log, const ShaderSource& source);

}  // namespace eclat
