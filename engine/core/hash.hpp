#pragma once
// FNV-1a 64: a hash that is the same on every machine and build (unlike std::hash), for shard
// assignment and for telling whether a file's bytes changed.
#include <cstdint>
#include <string_view>

namespace eclat {

inline std::uint64_t fnv1a64(std::string_view bytes) {
    std::uint64_t h = 14695981039346656037ull;  // the FNV offset basis
    for (unsigned char c : bytes) {
        h ^= c;
        h *= 1099511628211ull;  // the FNV prime
    }
    return h;
}

}  // namespace eclat
