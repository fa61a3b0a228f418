#include "graph/tone_mapping.hpp"

namespace eclat {

const std::vector<std::string>& tone_mapper_names() {
    static const std::vector<std::string> names = {"none", "neutral", "aces", "agx"};
    return names;
}

std::optional<ToneMapper> parse_tone_mapper(const std::string& name) {
    const auto& names = tone_mapper_names();
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return static_cast<ToneMapper>(i);
    return std::nullopt;
}

std::string tone_mapper_name(ToneMapper mapper) { return tone_mapper_names().at(static_cast<std::size_t>(mapper)); }

bool tone_mapper_is_analytic(ToneMapper mapper) {
    switch (mapper) {
        case ToneMapper::none:
        case ToneMapper::neutral:
        case ToneMapper::aces:
        case ToneMapper::agx: return true;
    }
    return false;
}

DisplaySettings layered(const DisplaySettings& over, const DisplaySettings& under) {
    DisplaySettings d = under;
    if (over.exposure) d.exposure = over.exposure;
    if (over.tonemap) d.tonemap = over.tonemap;
    return d;
}

}  // namespace eclat
