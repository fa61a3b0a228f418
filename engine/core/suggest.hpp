#pragma once
// "Did you mean" for misspelt names: the closest candidate by edit distance, if close enough.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace eclat {

std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to `name`, when its distance is small relative to the name's length.
std::optional<std::string> closest_match(std::string_view name, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "" — ready to append to a message.
std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace eclat
