#include "graph/pass_graph_parse.hpp"

#include <set>

#include "core/json.hpp"
#include "core/limits.hpp"
#include "core/path_policy.hpp"
#include "graph/camera_exposure.hpp"
#include "graph/graph_text.hpp"
#include "graph/pass_graph_items.hpp"
#include "graph/tone_mapping.hpp"

namespace eclat {

using namespace graph_detail;

namespace {

namespace fs = std::filesystem;

// The same file however it is named ("a/../b.json", "./b.json"), to recognise include cycles.
std::string file_key(const fs::path& path) {
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(fs::absolute(path, ec), ec);
    return (ec ? path.lexically_normal() : canonical).string();
}

class PipelineReader {
public:
    PassGraph read_root(const JsonDocument& doc) {
        desc_.file = doc.file();
        paths_ = PathPolicy::for_file(doc.file());
        read(doc);
        return std::move(desc_);
    }

private:
    void read(const JsonDocument& doc) {
        std::string key = file_key(doc.file());
        bool is_root = chain_.empty();
        chain_.push_back({key, doc.file()});
        merged_.insert(key);

        JsonObject root(doc, doc.root(), "");
        // "$schema" lets editors find the JSON Schema; the engine ignores it.
        expect_keys(root, {"$schema", "include", "resources", "programs", "passes", "linearOutput", "views", "exposure",
                           "tonemap", "exposure_camera", "look"});
        if (root.has("include")) read_includes(doc, root);
        if (root.has("resources")) read_resources(doc, root);
        if (root.has("programs")) read_programs(doc, root);
        if (is_root || root.has("passes")) read_passes(doc, root, is_root);
        if (root.has("views")) {
            // The including file's list wins: a pipeline says what it can show as a whole.
            desc_.views = name_list(root, "views", desc_.views_where);
        }
        if (root.has("linearOutput")) {
            desc_.linear_output = root.string("linearOutput");
            if (desc_.linear_output.empty()) root.fail("linearOutput", "name must not be empty");
            desc_.linear_output_where = doc.locate("/linearOutput");
        }
        // The display defaults; the including file's value wins (read after its includes).
        if (root.has("exposure"))
            desc_.display.exposure = static_cast<float>(root.number("exposure", -kMaxExposureStops, kMaxExposureStops));
        if (root.has("exposure_camera")) desc_.display.exposure = read_exposure_camera(root);
        read_tonemap_and_look(root, desc_.display);
        chain_.pop_back();
    }

    void read_includes(const JsonDocument& doc, JsonObject& root) {
        std::vector<SourceLocation> where;
        std::vector<std::string> names = name_list(root, "include", where);
        for (std::size_t k = 0; k < names.size(); ++k) {
            std::string pointer = "/include/" + std::to_string(k);
            // Confined to the root file's roots (core/path_policy.hpp), checked before it is opened.
            ResolvedPath resolved = paths_.resolve(fs::path(doc.file()).parent_path(), names[k]);
            if (!resolved.refusal.empty()) doc.fail(pointer, resolved.refusal);
            const fs::path& path = resolved.path;
            std::error_code ec;
            if (!fs::is_regular_file(path, ec)) doc.fail(pointer, "included file not found: " + path.string());
            std::string key = file_key(path);
            for (const auto& link : chain_) {
                if (link.key != key) continue;
                std::string cycle;
                for (const auto& l : chain_) cycle += l.file + " -> ";
                doc.fail(pointer, "include cycle: " + cycle + path.string());
            }
            if (merged_.count(key)) continue;  // shared by two includes: merge it once
            read(JsonDocument::load(path));
        }
    }

    void read_resources(const JsonDocument& doc, JsonObject& root) {
        const Json& resources = object_value(root, "resources");
        if (desc_.resources.size() + resources.size() > limit(Limit::resources))
            root.fail("resources",
                      "the graph would have " + over_limit(Limit::resources, desc_.resources.size() + resources.size()));
        for (auto it = resources.begin(); it != resources.end(); ++it) {
            std::string pointer = "/resources/" + pointer_token(it.key());
            if (const ResourceDesc* earlier = desc_.find_resource(it.key()))
                doc.fail(pointer, "resource '" + it.key() + "' is already defined at " + short_location(earlier->where));
            desc_.resources.push_back(parse_resource(doc, it.key(), it.value(), pointer));
        }
    }

    void read_programs(const JsonDocument& doc, JsonObject& root) {
        const Json& programs = object_value(root, "programs");
        for (auto it = programs.begin(); it != programs.end(); ++it) {
            std::string pointer = "/programs/" + pointer_token(it.key());
            if (const ProgramDesc* earlier = desc_.find_program(it.key()))
                doc.fail(pointer, "program '" + it.key() + "' is already defined at " + short_location(earlier->where));
            desc_.programs.push_back(parse_program(doc, it.key(), it.value(), pointer));
        }
    }

    void read_passes(const JsonDocument& doc, JsonObject& root, bool is_root) {
        const Json& passes = root.at("passes");
        if (!passes.is_array()) root.fail("passes", "expected an array of passes, found " + json_type_name(passes));
        if (is_root) desc_.passes_where = doc.locate("/passes");
        if (desc_.passes.size() + passes.size() > limit(Limit::passes))
            root.fail("passes", "the graph would have " + over_limit(Limit::passes, desc_.passes.size() + passes.size()));
        for (std::size_t k = 0; k < passes.size(); ++k)
            desc_.passes.push_back(parse_pass(doc, passes[k], "/passes/" + std::to_string(k)));
    }

    struct Link {
        std::string key;   // canonical path, to recognise a file however it is named
        std::string file;  // as named, for messages
    };
    PassGraph desc_;
    PathPolicy paths_;
    std::vector<Link> chain_;       // the include chain being read, root first
    std::set<std::string> merged_;  // every file read so far
};

}  // namespace

PassGraph load_pass_graph(const std::filesystem::path& path) { return PipelineReader().read_root(JsonDocument::load(path)); }

PassGraph parse_pass_graph(std::string text, std::string file_name) {
    return PipelineReader().read_root(JsonDocument::parse(std::move(text), std::move(file_name)));
}

}  // namespace eclat
