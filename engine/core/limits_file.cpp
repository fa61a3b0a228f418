#include "core/limits_file.hpp"

#include <utility>

#include "core/json.hpp"
#include "core/limits.hpp"
#include "core/suggest.hpp"

namespace eclat {

void load_limits(const std::filesystem::path& file) {
    const JsonDocument doc = JsonDocument::load(file);
    if (!doc.root().is_object())
        doc.fail("", "expected an object of limits ({\"image_edge\": 32768, ...}), found " + json_type_name(doc.root()));
    std::vector<std::string> names;
    for (const auto& row : limit_table()) names.push_back(row.name);
    std::vector<std::pair<Limit, std::uint64_t>> changes;
    for (const auto& [key, value] : doc.root().items()) {
        const std::string pointer = "/" + pointer_token(key);
        const LimitRow* row = nullptr;
        for (const auto& r : limit_table())
            if (key == r.name) row = &r;
        if (!row) doc.fail(pointer, "unknown limit '" + key + "'" + did_you_mean(key, names) + " (docs/limits.md lists them)");
        if (!value.is_number_unsigned() || value.get<std::uint64_t>() < 1)
            doc.fail(pointer, "expected a whole number >= 1, found " + value.dump());
        if (value.get<std::uint64_t>() > limit_ceiling(row->limit))
            doc.fail(pointer, "expected at most " + std::to_string(limit_ceiling(row->limit)) + " for " + row->name + " (" +
                                  row->bounds + "), found " + value.dump());
        changes.emplace_back(row->limit, value.get<std::uint64_t>());
    }
    for (const auto& [l, v] : changes) set_limit(l, v);
}

}  // namespace eclat
