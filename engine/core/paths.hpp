#pragma once
#include <filesystem>

namespace eclat {
// Root of Éclat's shipped data (shaders/, scenes/pipelines/, assets/): $ECLAT_DATA_DIR if set,
// else the source tree the binary was built from.
std::filesystem::path data_directory();
}  // namespace eclat
