#pragma once
// --limits FILE (core/limits.hpp holds the table). Apart from limits.cpp because it reads JSON,
// and JSON reading (core/json → core/file_io) checks the limit file_bytes.
#include <filesystem>

namespace eclat {

// Reads a --limits file: a JSON object whose keys are the table's names and whose values are
// whole numbers ≥ 1 (and at most limit_ceiling()). Throws Error naming the file, line:col and the pointer of an unknown key
// (with a did-you-mean) or a bad value. Nothing changes unless the whole file is valid.
void load_limits(const std::filesystem::path& file);

}  // namespace eclat
