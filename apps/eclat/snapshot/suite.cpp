#include "snapshot/suite.hpp"

#include <cctype>

#include "core/json.hpp"

namespace eclat::cli {

namespace {
struct Setting {
    std::string key;
    const Json* value;
    std::string pointer;
};

// Keys of a case object that are not case options.
bool is_reserved(const std::string& key) { return key == "name" || key == "subject" || key == "matrix" || key == "why"; }

// The text a matrix value adds to a case name: "normal", "fxaa=off", a path's stem.
std::string name_part(const Json& value) {
    std::string text;
    if (value.is_string()) {
        text = value.get<std::string>();
        if (text.find('/') != std::string::npos) text = std::filesystem::path(text).stem().string();
    } else if (value.is_array()) {
        for (const auto& v : value) text += (text.empty() ? "" : "+") + name_part(v);
    } else {
        text = value.dump();
    }
    for (char& c : text)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '=' || c == '+' || c == '.')) c = '_';
    return text;
}

// The matrix of `object` (if any) as its rows: every combination of one value per key, keys in
// name order.
std::vector<std::vector<Setting>> expand_matrix(const JsonDocument& doc, JsonObject& object) {
    std::vector<std::vector<Setting>> rows{{}};
    if (!object.has("matrix")) return rows;
    JsonObject matrix = object.object("matrix");
    for (const auto& [key, values] : matrix.json().items()) {
        matrix.allow(key);
        const std::string pointer = matrix.pointer_of(key);
        if (!values.is_array() || values.empty())
            doc.fail(pointer, "a matrix key takes a non-empty array of values, got " + json_type_name(values));
        std::vector<std::vector<Setting>> next;
        for (const auto& row : rows)
            for (std::size_t i = 0; i < values.size(); ++i) {
                std::vector<Setting> r = row;
                r.push_back({key, &values[i], pointer + "/" + std::to_string(i)});
                next.push_back(std::move(r));
            }
        rows = std::move(next);
    }
    return rows;
}

void apply_keys(const JsonDocument& doc, JsonObject& object, CaseOptions& options, const std::filesystem::path& dir) {
    for (const auto& [key, value] : object.json().items()) {
        if (is_reserved(key)) continue;
        object.allow(key);
        apply_case_key(options, key, value, doc, object.pointer_of(key), dir);
    }
}
}  // namespace

std::vector<SnapshotCase> load_suite(const std::filesystem::path& file, const std::string& prefix, const CaseOptions& base) {
    JsonDocument doc = JsonDocument::load(file);
    const std::filesystem::path dir = file.parent_path();
    JsonObject root(doc, doc.root(), "");
    CaseOptions suite_options = base;
    if (root.has("options")) {
        JsonObject options = root.object("options");
        apply_keys(doc, options, suite_options, dir);
        options.finish();
    }
    std::vector<std::vector<Setting>> suite_matrix = expand_matrix(doc, root);
    const Json& cases = root.at("cases");
    if (!cases.is_array()) doc.fail("/cases", "expected an array of cases, got " + json_type_name(cases));
    root.allow("why");
    root.finish();

    std::vector<SnapshotCase> out;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const std::string pointer = "/cases/" + std::to_string(i);
        if (!cases[i].is_object()) doc.fail(pointer, "expected a case object, got " + json_type_name(cases[i]));
        JsonObject c(doc, cases[i], pointer);
        std::string subject_text = c.string("subject");
        std::filesystem::path subject = std::filesystem::path(subject_text).is_relative()
                                            ? (dir / subject_text).lexically_normal()
                                            : std::filesystem::path(subject_text);
        std::string name = c.string("name", std::filesystem::path(subject_text).stem().string());
        if (name.empty() || name.find("..") != std::string::npos || name.front() == '/')
            c.fail("name", "a case name must be a non-empty relative name without '..'");
        CaseOptions case_options = suite_options;
        apply_keys(doc, c, case_options, dir);
        std::vector<std::vector<Setting>> case_matrix = expand_matrix(doc, c);
        c.allow("why");
        c.finish();
        const SourceLocation where = doc.locate(pointer);
        for (const auto& suite_row : suite_matrix)
            for (const auto& case_row : case_matrix) {
                SnapshotCase sc;
                sc.name = prefix.empty() ? name : prefix + "/" + name;
                sc.subject = subject;
                sc.origin = format_location(where);
                sc.options = case_options;
                for (const auto* row : {&suite_row, &case_row})
                    for (const Setting& s : *row) {
                        apply_case_key(sc.options, s.key, *s.value, doc, s.pointer, dir);
                        sc.name += "." + s.key + "-" + name_part(*s.value);
                    }
                out.push_back(std::move(sc));
            }
    }
    return out;
}

}  // namespace eclat::cli
