#pragma once
// Which cases this run takes: --filter GLOB on case names, then --shard K/N by a hash of the
// name, so the N jobs of a CI matrix cover every case exactly once whatever order they run in.
#include <cstdint>
#include <string>

namespace eclat::cli {

struct Shard {
    int index = 1;  // K, from 1
    int count = 1;  // N
};

// "2/4" → {2, 4}; throws Error for anything else (K outside 1..N).
Shard parse_shard(const std::string& text);

// FNV-1a 64 of the name: the same on every machine and build, unlike std::hash.
std::uint64_t name_hash(const std::string& name);
bool in_shard(const std::string& name, const Shard& shard);

// fnmatch(3) glob without FNM_PATHNAME, so '*' also crosses '/' ("lab/*", "*helmet*").
bool matches_filter(const std::string& name, const std::string& glob);

}  // namespace eclat::cli
