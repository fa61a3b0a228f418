#pragma once
// The options of one snapshot case, shared by the command line and suite files: a suite key is
// the long flag name without "--" ("size", "view", "no-ao", "pass", "threshold"), and a case
// reads its keys through the same CLI11 definitions as `eclat snapshot` itself, so a flag added
// to add_case_options() is a suite key at once, with the same checks and messages.
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli_common.hpp"
#include "core/json.hpp"

namespace eclat::cli {

struct CaseOptions {
    std::string size = "480x270";
    FrameOptions frame;
    PipelineOptions pipeline;
    // Comparison: "" leaves the value to the tolerance files (GOLDENS/tolerance.json).
    std::string metric;  // "threshold" or "yee"
    std::string threshold;
    std::string max_failing_fraction;
    // Options another issue adds join here: their struct as a member, their add_..._options()
    // call in add_case_options(), their apply call where the case builds its request (and, when
    // they edit the scene, their values in scene_variant(), case_runner.cpp).
    CameraOptions camera;        // --camera
    AnimationOptions animation;  // --animation, --time
    DisplayOptions display;      // --exposure, --tonemap, --no-shadows
};

// Registers every case option on `cmd` (the snapshot verb, or a scratch app reading a suite).
void add_case_options(CLI::App& cmd, CaseOptions& options);

// Applies one suite key (`pointer` names it in `doc`) to `options` through the flags above.
// Strings, numbers, booleans (true → the flag, false → --flag=false) and arrays (a repeated
// flag) are accepted; an unknown key or a value the flag refuses throws Error at the pointer.
// Path-valued options (--pipeline) resolve relative to `base_dir`, the suite's folder.
void apply_case_key(CaseOptions& options, const std::string& key, const Json& value, const JsonDocument& doc,
                    const std::string& pointer, const std::filesystem::path& base_dir);

// The checks CLI11 leaves to the verb (--view's name, --pass's form, --size), run when a case
// is read so a typo in a suite stops the run at its place instead of failing one case; throws Error.
void check_case_options(const CaseOptions& options);

// The long names of every case option ("size", "view", ...): suite keys, and did-you-mean candidates.
std::vector<std::string> case_option_names();

}  // namespace eclat::cli
