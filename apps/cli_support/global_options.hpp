#pragma once
// The options every Éclat executable takes before or after its verb: --allow-path DIR (repeatable)
// and --limits FILE. `eclat` and `eclat-editor` both read files that other files name, all
// confined and limited the same way (docs/security.md, docs/limits.md).
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace eclat::cli {

struct GlobalOptions {
    std::vector<std::string> allowed;
    std::string limits_file;
};
void add_global_options(CLI::App& app, GlobalOptions& options);
// Sets the path policy's extra roots and loads the limits file (throws Error for a bad one).
void apply_global_options(const GlobalOptions& options);

}  // namespace eclat::cli
