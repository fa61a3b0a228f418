#pragma once
// File access with errors that name the file, and atomic saves (write a sibling, then rename)
// so a failed or interrupted write never leaves a partial file under the user's name.
#include <filesystem>
#include <functional>
#include <string>

namespace eclat {

// Refuses a file larger than the limit file_bytes (core/limits.hpp), before anything is read.
void check_file_size(const std::filesystem::path& path);

// Reads the whole file (check_file_size() first).
std::string read_text_file(const std::filesystem::path& path);

// ".PNG" → ".png": file types are chosen by extension, whatever its case.
std::string lowercase_extension(const std::filesystem::path& path);

// A temporary sibling of `target` that keeps its extension (writers pick formats by it).
std::filesystem::path temporary_sibling(const std::filesystem::path& target);

// Calls write(tmp) with a temporary path next to `target`, then renames it over `target`.
// If write throws, the temporary is removed and `target` is left untouched.
void write_atomically(const std::filesystem::path& target, const std::function<void(const std::filesystem::path& tmp)>& write);

void write_text_file_atomically(const std::filesystem::path& target, const std::string& text);

}  // namespace eclat
