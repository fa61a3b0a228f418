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

// How a durable atomic write goes: the temporary is fsynced before the rename and the folder
// after it, so a crash (or power loss) leaves the old file or the new one, never a torn one.
// The new file keeps the permissions of the one it replaces. `before_rename` runs once the
// temporary is complete and synced (a test holds a save there to kill it).
struct DurableWrite {
    std::function<void(const std::filesystem::path& tmp)> before_rename;
};
void write_text_file_durably(const std::filesystem::path& target, const std::string& text, const DurableWrite& how = {});

// Removes the temporaries temporary_sibling() made for `target` in processes that are no longer
// running (a save killed between write and rename); returns how many it removed.
std::size_t remove_stale_temporaries(const std::filesystem::path& target);

}  // namespace eclat
