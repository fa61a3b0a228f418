#pragma once
#include <string>

namespace eclat {
// "renderer | version" of the current GL context.
std::string current_gl_description();
// Routes KHR_debug messages of the current context to stderr (errors only unless verbose).
void install_gl_debug_log(bool verbose);
}  // namespace eclat
