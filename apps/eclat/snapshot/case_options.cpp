#include "snapshot/case_options.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "core/suggest.hpp"

namespace eclat::cli {

namespace {
// Options whose value is a file: a suite names them relative to itself, not to the shell.
const std::vector<std::string> kPathOptions = {"pipeline"};
}  // namespace

void add_case_options(CLI::App& cmd, CaseOptions& o) {
    cmd.add_option("--size", o.size, "Render size WIDTHxHEIGHT")
        ->capture_default_str()
        ->check(
            [](const std::string& text) {
                try {
                    parse_size(text);
                    return std::string();
                } catch (const Error& e) {
                    return e.message();
                }
            },
            "WIDTHxHEIGHT");
    add_frame_options(cmd, o.frame);
    add_pipeline_options(cmd, o.pipeline);
    add_camera_options(cmd, o.camera);
    add_animation_options(cmd, o.animation);
    add_display_options(cmd, o.display);
    cmd.add_option("--metric", o.metric, "Comparison: threshold (per-channel difference) or yee (perceptual, OpenImageIO)")
        ->check(CLI::IsMember({"threshold", "yee"}));
    cmd.add_option("--threshold", o.threshold, "Per-channel difference a pixel may have, in [0, 1] (threshold metric)")
        ->check(CLI::Range(0.0, 1.0));
    cmd.add_option("--max-failing-fraction", o.max_failing_fraction, "Fraction of pixels that may fail, in [0, 1]")
        ->check(CLI::Range(0.0, 1.0));
}

std::vector<std::string> case_option_names() {
    CaseOptions scratch;
    CLI::App app;
    add_case_options(app, scratch);
    std::vector<std::string> names;
    for (const CLI::Option* opt : app.get_options())
        for (const std::string& name : opt->get_lnames())
            if (name != "help") names.push_back(name);
    return names;
}

void apply_case_key(CaseOptions& o, const std::string& key, const Json& value, const JsonDocument& doc,
                    const std::string& pointer, const std::filesystem::path& base_dir) {
    const std::vector<std::string> names = case_option_names();
    if (std::find(names.begin(), names.end(), key) == names.end())
        doc.fail(pointer, "unknown case option '" + key + "'" + did_you_mean(key, names));

    const bool is_path = std::find(kPathOptions.begin(), kPathOptions.end(), key) != kPathOptions.end();
    auto text_of = [&](const Json& v, const std::string& where) -> std::string {
        if (v.is_string()) {
            std::string s = v.get<std::string>();
            if (is_path && !s.empty() && std::filesystem::path(s).is_relative()) s = (base_dir / s).lexically_normal().string();
            return s;
        }
        if (v.is_number()) return v.dump();
        if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
        doc.fail(where, "expected a string, number or boolean for '" + key + "', got " + json_type_name(v));
    };
    // CLI11 takes its arguments last to first.
    std::vector<std::string> args;
    const std::string flag = "--" + key;
    if (value.is_array()) {
        for (std::size_t i = 0; i < value.size(); ++i) {
            args.push_back(flag);
            args.push_back(text_of(value[i], pointer + "/" + std::to_string(i)));
        }
    } else if (value.is_boolean()) {
        args.push_back(flag + "=" + text_of(value, pointer));
    } else {
        args.push_back(flag);
        args.push_back(text_of(value, pointer));
    }
    std::reverse(args.begin(), args.end());

    CLI::App app;
    add_case_options(app, o);
    app.allow_extras(false);
    try {
        app.parse(args);
        check_case_options(o);
    } catch (const CLI::ParseError& e) {
        doc.fail(pointer, std::string(e.what()));
    } catch (const Error& e) {
        doc.fail(pointer, e.message());
    }
}

void check_case_options(const CaseOptions& o) {
    parse_size(o.size);
    if (!o.frame.view.empty()) parse_view(o.frame.view);
    OffscreenRequest scratch;
    apply_pipeline_options(o.pipeline, scratch);  // --pass NAME=on|off
    animation_time(o.animation);                   // --time: a finite number
}

}  // namespace eclat::cli
