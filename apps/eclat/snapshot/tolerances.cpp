#include "snapshot/tolerances.hpp"

#include "core/json.hpp"

namespace eclat::cli {

namespace {
CompareTolerance read_tolerance(JsonObject o, CompareTolerance base) {
    base.threshold = o.number("threshold", base.threshold, 0.0, 1.0);
    base.max_failing_fraction = o.number("maxFailingFraction", base.max_failing_fraction, 0.0, 1.0);
    base.metric = static_cast<CompareMetric>(o.choice_index("metric", static_cast<int>(base.metric), {"threshold", "yee"}));
    o.allow("why");  // a reviewer's note on a loosened tolerance
    o.finish();
    return base;
}

void read_map(const JsonDocument& doc, JsonObject& root, const std::string& key, const CompareTolerance& base,
              std::map<std::string, CompareTolerance>& out) {
    if (!root.has(key)) return;
    JsonObject entries = root.object(key);
    for (const auto& [name, value] : entries.json().items()) {
        entries.allow(name);
        if (!value.is_object()) doc.fail(entries.pointer_of(name), "expected an object, got " + json_type_name(value));
        out[name] = read_tolerance(JsonObject(doc, value, entries.pointer_of(name)), base);
    }
    entries.finish();
}
}  // namespace

Tolerances load_tolerances(const std::filesystem::path& file) {
    Tolerances t;
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return t;
    JsonDocument doc = JsonDocument::load(file);
    JsonObject root(doc, doc.root(), "");
    if (root.has("default")) t.fallback = read_tolerance(root.object("default"), t.fallback);
    read_map(doc, root, "folders", t.fallback, t.per_folder);
    read_map(doc, root, "scenes", t.fallback, t.per_case);
    root.finish();
    return t;
}

CompareTolerance Tolerances::for_case(const std::string& name, const CaseOptions& options) const {
    CompareTolerance tolerance = fallback;
    if (auto it = per_case.find(name); it != per_case.end()) {
        tolerance = it->second;
    } else {
        std::size_t best = 0;
        for (const auto& [folder, value] : per_folder)
            if (name.size() > folder.size() && name.compare(0, folder.size(), folder) == 0 && name[folder.size()] == '/' &&
                folder.size() >= best) {
                best = folder.size();
                tolerance = value;
            }
    }
    if (!options.metric.empty()) tolerance.metric = parse_metric(options.metric);
    if (!options.threshold.empty()) tolerance.threshold = std::stod(options.threshold);
    if (!options.max_failing_fraction.empty()) tolerance.max_failing_fraction = std::stod(options.max_failing_fraction);
    return tolerance;
}

}  // namespace eclat::cli
