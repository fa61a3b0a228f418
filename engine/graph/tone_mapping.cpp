#include "graph/tone_mapping.hpp"

#include <algorithm>
#include <cctype>

#include "core/json.hpp"

namespace eclat {

const std::vector<std::string>& tone_mapper_names() {
    static const std::vector<std::string> names = {"none", "neutral", "aces", "agx", "filmic"};
    return names;
}

std::optional<ToneMapper> parse_tone_mapper(const std::string& name) {
    const auto& names = tone_mapper_names();
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return static_cast<ToneMapper>(i);
    return std::nullopt;
}

std::string tone_mapper_name(ToneMapper mapper) { return tone_mapper_names().at(static_cast<std::size_t>(mapper)); }

const std::vector<std::string>& filmic_look_names() {
    static const std::vector<std::string> names = {
        "None",          "Very Low Contrast", "Low Contrast", "Medium Low Contrast", "Medium Contrast", "Medium High Contrast",
        "High Contrast", "Very High Contrast"};
    return names;
}

std::string filmic_look_name(FilmicLook look) { return filmic_look_names().at(static_cast<std::size_t>(look)); }

namespace {
// "Filmic - High Contrast" / "High Contrast" / "high-contrast" → "high-contrast".
std::string look_key(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return c == ' ' ? '-' : static_cast<char>(std::tolower(c)); });
    for (const char* prefix : {"filmic---", "filmic-"})
        if (text.rfind(prefix, 0) == 0) return text.substr(std::string(prefix).size());
    return text;
}
}  // namespace

std::optional<FilmicLook> parse_filmic_look(const std::string& text) {
    const std::string key = look_key(text);
    const auto& names = filmic_look_names();
    for (std::size_t i = 0; i < names.size(); ++i)
        if (look_key(names[i]) == key) return static_cast<FilmicLook>(i);
    return std::nullopt;
}

std::string filmic_look_choices() {
    std::string list;
    for (const auto& name : filmic_look_names()) list += (list.empty() ? "" : ", ") + ("'" + name + "'");
    return list + " (also \"Filmic - NAME\" as Blender 2.8x said, or lower case with hyphens: high-contrast)";
}

DisplaySettings layered(const DisplaySettings& over, const DisplaySettings& under) {
    DisplaySettings d = under;
    if (over.exposure) d.exposure = over.exposure;
    if (over.tonemap) {
        d.tonemap = over.tonemap;
        d.look = over.look;
        d.look_where = over.look_where;
    } else if (over.look) {
        d.look = over.look;
        d.look_where = over.look_where;
    }
    return d;
}

void read_tonemap_and_look(JsonObject& root, DisplaySettings& display) {
    if (!root.has("tonemap") && !root.has("look")) return;
    DisplaySettings own;
    if (root.has("tonemap")) own.tonemap = parse_tone_mapper(root.choice("tonemap", "none", tone_mapper_names()));
    if (root.has("look")) {
        const std::string text = root.string("look");
        own.look = parse_filmic_look(text);
        if (!own.look) root.fail("look", "unknown Filmic look '" + text + "'; expected one of " + filmic_look_choices());
        own.look_where = root.doc().locate(root.pointer_of("look"));
        if (own.tonemap && *own.tonemap != ToneMapper::filmic && *own.look != FilmicLook::none)
            root.fail("look", "look '" + filmic_look_name(*own.look) + "' is a look of the Filmic view: it needs \"tonemap\": " +
                                  "\"filmic\", not \"" + tone_mapper_name(*own.tonemap) + "\"");
    }
    display = layered(own, display);
}

FilmicLook effective_look(const DisplaySettings& display) {
    const FilmicLook look = display.look.value_or(FilmicLook::none);
    const ToneMapper mapper = display.tonemap.value_or(ToneMapper::none);
    if (look != FilmicLook::none && mapper != ToneMapper::filmic)
        throw Error(display.look_where, "look '" + filmic_look_name(look) +
                                            "' is a look of the Filmic view: it needs tonemap filmic (" +
                                            "the tone mapper in effect is '" + tone_mapper_name(mapper) + "')");
    return look;
}

}  // namespace eclat
