#include "global_options.hpp"

#include "core/limits_file.hpp"
#include "core/path_policy.hpp"

namespace eclat::cli {

void add_global_options(CLI::App& app, GlobalOptions& o) {
    app.add_option("--allow-path", o.allowed,
                   "Also read files in DIR (repeatable): files that scenes, glTF and pass graphs name must lie in "
                   "the project of the file given, in Eclat's shaders and pass graphs, or in such a folder "
                   "(docs/security.md)")
        ->type_name("DIR");
    app.add_option("--limits", o.limits_file,
                   "Resource limits for this run: a JSON object such as {\"image_edge\": 32768}; names and defaults "
                   "in docs/limits.md")
        ->type_name("FILE");
}

void apply_global_options(const GlobalOptions& o) {
    set_allowed_paths(o.allowed);
    if (!o.limits_file.empty()) load_limits(o.limits_file);
}

}  // namespace eclat::cli
