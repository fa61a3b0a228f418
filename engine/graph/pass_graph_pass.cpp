// parse_pass: one entry of "passes". Its slots are only named here; whether they exist and
// what the pass type accepts in them is the compiler's check (graph_checks.cpp).
#include <cctype>

#include "core/suggest.hpp"
#include "graph/graph_text.hpp"
#include "graph/pass_types.hpp"
#include "graph/pass_graph_items.hpp"

namespace eclat::graph_detail {

namespace {

ViewRef parse_view(JsonObject& obj) {
    std::string text = obj.string("view");
    if (text == "camera") return {};
    if (text == "lights") return {ViewRef::Kind::light, -1};
    const std::string prefix = "light:";
    std::string digits = text.starts_with(prefix) ? text.substr(prefix.size()) : "";
    bool is_index = !digits.empty() && digits.size() <= 4;
    for (char c : digits) is_index = is_index && std::isdigit(static_cast<unsigned char>(c));
    if (!is_index)
        obj.fail("view", "expected \"camera\", \"lights\" or \"light:N\" (N = a light's index), found \"" + text + "\"");
    return {ViewRef::Kind::light, std::stoi(digits)};
}

RasterState parse_state(JsonObject& pass, RasterState state) {
    if (!pass.has("state")) return state;
    JsonObject obj = pass.object("state");
    expect_keys(obj, {"depthTest", "depthWrite", "cull", "blend"});
    state.depth_test = obj.boolean("depthTest", state.depth_test);
    state.depth_write = obj.boolean("depthWrite", state.depth_write);
    static const std::vector<std::string> culls{"back", "front", "none"};
    static const std::vector<std::string> blends{"none", "alpha", "additive"};
    const std::string current_cull = culls[static_cast<int>(state.cull)];
    const std::string current_blend = blends[static_cast<int>(state.blend)];
    std::string cull = obj.choice("cull", current_cull, culls);
    std::string blend = obj.choice("blend", current_blend, blends);
    state.cull = cull == "back" ? Cull::back : cull == "front" ? Cull::front : Cull::none;
    state.blend = blend == "alpha" ? Blend::alpha : blend == "additive" ? Blend::additive : Blend::none;
    return state;
}

// GLSL reserves names starting with "gl_" and names containing "__"; a sampler so named would
// fail to compile far from the pipeline file, so it is refused here.
bool is_sampler_name(const std::string& name) {
    return is_identifier(name) && !name.starts_with("gl_") && name.find("__") == std::string::npos;
}

// "read": names, or {"resource": name, "sampler": uniform} objects, freely mixed.
void parse_reads(JsonObject& obj, PassDesc& p) {
    if (!obj.has("read")) return;
    const JsonDocument& doc = obj.doc();
    const Json& list = obj.at("read");
    if (!list.is_array())
        obj.fail("read", "expected an array of names or {\"resource\", \"sampler\"} objects, found " + json_type_name(list));
    for (std::size_t k = 0; k < list.size(); ++k) {
        std::string pointer = obj.pointer_of("read") + "/" + std::to_string(k);
        const Json& entry = list[k];
        if (entry.is_string()) {
            if (entry.get<std::string>().empty()) doc.fail(pointer, "name must not be empty");
            p.read.push_back(entry.get<std::string>());
            p.read_samplers.emplace_back();
            p.where.read.push_back(doc.locate(pointer));
            p.where.read_samplers.emplace_back();
            continue;
        }
        if (!entry.is_object())
            doc.fail(pointer,
                     "expected a name (string) or {\"resource\": ..., \"sampler\": ...}, found " + json_type_name(entry));
        JsonObject read(doc, entry, pointer);
        expect_keys(read, {"resource", "sampler"});
        std::string resource = read.string("resource");
        if (resource.empty()) read.fail("resource", "name must not be empty");
        std::string sampler = read.string("sampler");
        if (!is_sampler_name(sampler))
            read.fail("sampler", "sampler " + graph_detail::quoted(sampler) +
                                     " is not a GLSL identifier (letters, digits and '_', not starting with a digit; "
                                     "'gl_' and '__' are reserved)");
        for (std::size_t j = 0; j < p.read_samplers.size(); ++j)
            if (p.read_samplers[j] == sampler)
                read.fail("sampler", "sampler " + graph_detail::quoted(sampler) + " is already bound to read[" +
                                         std::to_string(j) + "]; each input needs its own uniform");
        p.read.push_back(resource);
        p.read_samplers.push_back(sampler);
        p.where.read.push_back(doc.locate(read.pointer_of("resource")));
        p.where.read_samplers.push_back(doc.locate(read.pointer_of("sampler")));
    }
}

// "draw" and "filter" choose which meshes a mesh-drawing pass submits, and how.
void parse_mesh_options(JsonObject& obj, const PassType& type, PassDesc& p) {
    p.draw = type.default_draw;
    auto only_mesh_passes = [&](const char* key) {
        if (!type.draws_meshes)
            obj.fail(key, "only " + mesh_pass_type_names() + " passes draw meshes, so only they take '" + key + "'");
    };
    if (obj.has("draw")) {
        only_mesh_passes("draw");
        p.draw = obj.choice("draw", "triangles", {"triangles", "points"}) == "points" ? DrawMode::points : DrawMode::triangles;
    }
    if (obj.has("filter")) {
        only_mesh_passes("filter");
        const std::vector<std::string> names = draw_filter_names();
        std::string filter = obj.choice("filter", "all", names);
        for (std::size_t k = 0; k < names.size(); ++k)
            if (names[k] == filter) p.filter = static_cast<DrawFilter>(k);
        p.where.filter = obj.doc().locate(obj.pointer_of("filter"));
    }
}

}  // namespace

PassDesc parse_pass(const JsonDocument& doc, const Json& value, const std::string& pointer) {
    JsonObject obj(doc, value, pointer);
    expect_keys(obj, {"name", "type", "program", "read", "color", "depth", "clear", "state", "enabled", "view", "draw", "filter",
                      "views"});
    PassDesc p;
    p.where.pass = doc.locate(pointer);
    auto where_of = [&](const char* key) { return doc.locate(obj.pointer_of(key)); };

    p.name = obj.string("name");
    if (p.name.empty()) obj.fail("name", "a pass name must not be empty");
    p.where.name = where_of("name");
    p.type = obj.string("type");
    const PassType* type = find_pass_type(p.type);
    if (!type)
        obj.fail("type", "unknown pass type '" + p.type + "'" + did_you_mean(p.type, pass_type_names()) +
                             "; expected one of: " + join(pass_type_names()));
    p.where.type = where_of("type");
    p.program = obj.string("program", "");
    if (obj.has("program")) p.where.program = where_of("program");

    parse_reads(obj, p);
    p.color = name_list(obj, "color", p.where.color);
    if (p.color.size() > static_cast<std::size_t>(kMaxColorAttachments))
        obj.fail("color", "at most " + std::to_string(kMaxColorAttachments) + " color attachments, found " +
                              std::to_string(p.color.size()));
    p.depth = obj.string("depth", "");
    if (obj.has("depth")) {
        if (p.depth.empty()) obj.fail("depth", "name must not be empty");
        p.where.depth = where_of("depth");
    }

    if (obj.has("clear")) {
        JsonObject clear = obj.object("clear");
        expect_keys(clear, {"color", "depth"});
        if (clear.has("color")) {
            p.clear_color = clear.vec4("color", {});
            p.where.clear_color = doc.locate(clear.pointer_of("color"));
        }
        if (clear.has("depth")) {
            p.clear_depth = static_cast<float>(clear.number("depth", 0.0, 1.0));
            p.where.clear_depth = doc.locate(clear.pointer_of("depth"));
        }
    }
    p.state = parse_state(obj, type->default_state);
    p.enabled = obj.boolean("enabled", true);
    parse_mesh_options(obj, *type, p);
    // The names are checked by compile() (check_names), so code-built descriptions are checked too.
    p.only_in_views = name_list(obj, "views", p.where.views);
    if (obj.has("views") && p.only_in_views.empty()) obj.fail("views", "list at least one view, or leave 'views' out");
    if (!p.only_in_views.empty() && (p.clear_color || p.clear_depth))
        obj.fail("views",
                 "a pass that runs only in some views must not clear: when skipped, its targets must still "
                 "hold what earlier passes drew");
    if (obj.has("view")) {
        if (!type->uses_view) obj.fail("view", "a '" + p.type + "' pass draws no scene, so it takes no 'view'");
        p.view = parse_view(obj);
    }
    return p;
}

}  // namespace eclat::graph_detail
