#include "core/paths.hpp"

#include <cstdlib>

namespace eclat {
std::filesystem::path data_directory() {
    if (const char* env = std::getenv("ECLAT_DATA_DIR"); env && *env) return env;
    return ECLAT_DATA_DIR;
}
}  // namespace eclat
