#pragma once
// JSON Pointer (RFC 6901) reference tokens, unescaped (~1 → /, ~0 → ~): what the scene loader's
// error locator and the editor's patch splicing both walk.
#include <string>
#include <vector>

namespace eclat {

// "" → no tokens (the whole document); "/a/b~1c" → {"a", "b/c"}; "/" → {""}.
std::vector<std::string> split_pointer(const std::string& pointer);

}  // namespace eclat
