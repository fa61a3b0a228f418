#pragma once
// Compiles and links a GLSL program from our shader files; a compile or link error becomes an
// Error whose text names our shader file and line (through the #include map).
#include <cstddef>
#include <map>
#include <string>

#include "render/gl_object.hpp"

namespace eclat {

struct ProgramFiles {
    std::string name;  // for messages: the pipeline's program name
    std::string vertex, tess_control, tess_eval, geometry, fragment;  // empty = stage absent
    std::map<std::string, std::string> defines;
};

GlProgram build_program(const ProgramFiles& files);

// Programs build_program() has linked in this process: tests read the difference around a frame.
std::size_t linked_programs();

}  // namespace eclat
