#include "graph/pass_graph_items.hpp"

#include <cctype>

#include "core/suggest.hpp"
#include "graph/graph_text.hpp"

namespace eclat::graph_detail {

void expect_keys(JsonObject& obj, std::initializer_list<const char*> keys) {
    for (const char* key : keys) obj.allow(key);
    obj.finish();
}

const Json& object_value(JsonObject& obj, const std::string& key) {
    const Json& value = obj.at(key);
    if (!value.is_object()) obj.fail(key, "expected an object, found " + json_type_name(value));
    return value;
}

std::vector<std::string> name_list(JsonObject& obj, const std::string& key, std::vector<SourceLocation>& where) {
    std::vector<std::string> names;
    if (!obj.has(key)) return names;
    const Json& list = obj.at(key);
    if (!list.is_array()) obj.fail(key, "expected an array of names, found " + json_type_name(list));
    for (std::size_t k = 0; k < list.size(); ++k) {
        std::string pointer = obj.pointer_of(key) + "/" + std::to_string(k);
        if (!list[k].is_string()) obj.doc().fail(pointer, "expected a name (string), found " + json_type_name(list[k]));
        if (list[k].get<std::string>().empty()) obj.doc().fail(pointer, "name must not be empty");
        names.push_back(list[k].get<std::string>());
        where.push_back(obj.doc().locate(pointer));
    }
    return names;
}

namespace {

glm::ivec2 pixel_size(JsonObject& obj, const std::string& key) {
    const Json& v = obj.at(key);
    if (!v.is_array() || v.size() != 2)
        obj.fail(key, "expected [width, height], found " +
                          (v.is_array() ? "an array of " + std::to_string(v.size()) : json_type_name(v)));
    glm::ivec2 size;
    for (int k = 0; k < 2; ++k) {
        std::string pointer = obj.pointer_of(key) + "/" + std::to_string(k);
        if (!v[k].is_number_integer())
            obj.doc().fail(pointer, "expected an integer, found " + (v[k].is_number() ? v[k].dump() : json_type_name(v[k])));
        long long n = v[k].get<long long>();
        if (n < 1 || n > kMaxTextureDimension)
            obj.doc().fail(pointer,
                           "value " + v[k].dump() + " is out of range [1, " + std::to_string(kMaxTextureDimension) + "]");
        size[k] = static_cast<int>(n);
    }
    return size;
}

std::map<std::string, std::string> parse_defines(JsonObject& obj) {
    std::map<std::string, std::string> defines;
    if (!obj.has("defines")) return defines;
    const Json& list = obj.at("defines");
    if (!list.is_object()) obj.fail("defines", "expected an object, found " + json_type_name(list));
    for (auto it = list.begin(); it != list.end(); ++it) {
        std::string pointer = obj.pointer_of("defines") + "/" + pointer_token(it.key());
        if (!is_identifier(it.key())) obj.doc().fail(pointer, "define name '" + it.key() + "' is not a GLSL identifier");
        const Json& v = it.value();
        std::string text;
        if (v.is_boolean()) text = v.get<bool>() ? "1" : "0";
        else if (v.is_number()) text = v.dump();
        else if (v.is_string()) text = v.get<std::string>();
        else obj.doc().fail(pointer, "expected a string, number or boolean, found " + json_type_name(v));
        if (text.find_first_of("\r\n") != std::string::npos) obj.doc().fail(pointer, "a define's value must be one line");
        defines[it.key()] = text;
    }
    return defines;
}

}  // namespace

bool is_identifier(const std::string& name) {
    if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
    for (char c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
    return true;
}

ResourceDesc parse_resource(const JsonDocument& doc, const std::string& name, const Json& value, const std::string& pointer) {
    if (name == kOutputResource) doc.fail(pointer, "'$output' is the final image; it is always there and cannot be declared");
    if (name.empty() || name[0] == '$') doc.fail(pointer, "resource names must be non-empty and not start with '$' (reserved)");
    JsonObject obj(doc, value, pointer);
    expect_keys(obj, {"format", "scale", "size", "relativeTo", "mips", "layers", "imported"});

    ResourceDesc r;
    r.name = name;
    std::string format = obj.string("format");
    auto parsed = parse_format(format);
    if (!parsed)
        obj.fail("format", "unknown format '" + format + "'" + did_you_mean(format, format_names()) +
                               "; expected one of: " + join(format_names()));
    r.format = *parsed;
    if (obj.has("scale") && obj.has("size"))
        obj.fail("size", "give either 'scale' (relative to the output) or 'size' (pixels), not both");
    r.scale = static_cast<float>(obj.number("scale", 1.0, 0.0, 16.0));
    if (r.scale <= 0.0f) obj.fail("scale", "scale must be greater than 0 (it multiplies the output size)");
    if (obj.has("size")) r.size = pixel_size(obj, "size");
    // Whether the named resource exists, and chains without cycles, is the compiler's check
    // (code-built descriptions need it too).
    if (obj.has("relativeTo")) {
        if (obj.has("size"))
            obj.fail("relativeTo",
                     "'relativeTo' gives the size that 'scale' multiplies; a resource with an absolute "
                     "'size' takes neither");
        r.relative_to = obj.string("relativeTo");
        if (r.relative_to.empty()) obj.fail("relativeTo", "name must not be empty");
        r.relative_to_where = doc.locate(obj.pointer_of("relativeTo"));
        if (r.relative_to == kOutputResource) r.relative_to.clear();  // the default, spelled out
    }
    r.mips = obj.integer("mips", 1, 1, 15);  // 15 levels take 16384 down to 1
    r.layers = obj.integer("layers", 1, 1, 2048);
    r.imported = obj.boolean("imported", false);
    r.where = doc.locate(pointer);
    return r;
}

ProgramDesc parse_program(const JsonDocument& doc, const std::string& name, const Json& value, const std::string& pointer) {
    JsonObject obj(doc, value, pointer);
    expect_keys(obj, {"vertex", "fragment", "tessControl", "tessEval", "geometry", "defines"});
    ProgramDesc p;
    p.name = name;
    auto stage = [&](const char* key, bool required) {
        if (!required && !obj.has(key)) return std::string{};
        std::string file = obj.string(key);
        if (file.empty()) obj.fail(key, std::string("'") + key + "' must name a shader file");
        return file;
    };
    p.vertex = stage("vertex", true);
    p.fragment = stage("fragment", true);
    p.tess_control = stage("tessControl", false);
    p.tess_eval = stage("tessEval", false);
    p.geometry = stage("geometry", false);
    if (p.tess_control.empty() != p.tess_eval.empty())
        obj.fail(p.tess_control.empty() ? "tessEval" : "tessControl", "tessellation needs both 'tessControl' and 'tessEval'");
    p.defines = parse_defines(obj);
    p.where = doc.locate(pointer);
    return p;
}

}  // namespace eclat::graph_detail
