#include "snapshot/selection.hpp"

#include <fnmatch.h>

#include <regex>

#include "core/error.hpp"
#include "core/hash.hpp"

namespace eclat::cli {

Shard parse_shard(const std::string& text) {
    static const std::regex re(R"((\d{1,6})/(\d{1,6}))");
    std::smatch m;
    if (!std::regex_match(text, m, re)) throw Error("--shard: expected K/N such as 2/4, got '" + text + "'");
    Shard s{std::stoi(m[1]), std::stoi(m[2])};
    if (s.count < 1 || s.index < 1 || s.index > s.count)
        throw Error("--shard: K must be in 1..N (K counts from 1), got '" + text + "'");
    return s;
}

std::uint64_t name_hash(const std::string& name) { return fnv1a64(name); }

bool in_shard(const std::string& name, const Shard& shard) {
    return static_cast<int>(name_hash(name) % static_cast<std::uint64_t>(shard.count)) == shard.index - 1;
}

bool matches_filter(const std::string& name, const std::string& glob) {
    return glob.empty() || ::fnmatch(glob.c_str(), name.c_str(), 0) == 0;
}

}  // namespace eclat::cli
