#include "snapshot/cases.hpp"

#include <algorithm>
#include <map>

#include "core/error.hpp"
#include "core/file_io.hpp"
#include "snapshot/suite.hpp"

namespace eclat::cli {

namespace {
constexpr std::string_view kSuiteSuffix = ".snapshots.json";

enum class Kind { none, scene, gltf, suite };

Kind kind_of(const std::filesystem::path& path) {
    if (is_suite_file(path)) return Kind::suite;
    const std::string ext = lowercase_extension(path);
    if (ext == ".json") return Kind::scene;
    if (ext == ".gltf" || ext == ".glb") return Kind::gltf;
    return Kind::none;
}

// "a/b.snapshots.json" → "a/b"; "a/b.glb" → "a/b".
std::string strip_extension(const std::filesystem::path& relative) {
    std::string text = relative.generic_string();
    if (is_suite_file(relative)) return text.substr(0, text.size() - kSuiteSuffix.size());
    std::filesystem::path p = relative;
    return p.replace_extension().generic_string();
}

void add_subject(std::vector<SnapshotCase>& out, const std::filesystem::path& file, const std::string& name, Kind kind,
                 const CaseOptions& base) {
    if (kind == Kind::suite) {
        std::vector<SnapshotCase> cases = load_suite(file, name, base);
        out.insert(out.end(), std::make_move_iterator(cases.begin()), std::make_move_iterator(cases.end()));
        return;
    }
    out.push_back({name, file, file.string(), base});
}
}  // namespace

bool is_suite_file(const std::filesystem::path& path) {
    const std::string leaf = path.filename().string();
    return leaf.size() > kSuiteSuffix.size() &&
           leaf.compare(leaf.size() - kSuiteSuffix.size(), kSuiteSuffix.size(), kSuiteSuffix) == 0;
}

std::vector<SnapshotCase> collect_cases(const std::vector<std::string>& inputs, const CaseOptions& base) {
    std::vector<SnapshotCase> cases;
    for (const auto& input : inputs) {
        std::filesystem::path root(input);
        std::error_code ec;
        if (std::filesystem::is_regular_file(root, ec)) {
            Kind kind = kind_of(root);
            if (kind == Kind::none)
                throw Error({input}, "not a snapshot subject: expected a scene (.json), a glTF file (.gltf, .glb) or a suite (" +
                                         std::string(kSuiteSuffix) + ")");
            add_subject(cases, root, strip_extension(root.filename()), kind, base);
            continue;
        }
        if (!std::filesystem::is_directory(root, ec)) throw Error({input}, "no such scene file or folder");
        // pipelines/ and schema/ hold other kinds of JSON; dot-files are temporaries of atomic saves.
        std::vector<std::pair<std::string, std::filesystem::path>> found;
        for (auto it = std::filesystem::recursive_directory_iterator(root); it != std::filesystem::recursive_directory_iterator();
             ++it) {
            const std::string leaf = it->path().filename().string();
            if (it->is_directory() && (leaf == "pipelines" || leaf == "schema" || leaf.front() == '.')) {
                it.disable_recursion_pending();
                continue;
            }
            if (!it->is_regular_file() || leaf.front() == '.' || kind_of(it->path()) == Kind::none) continue;
            found.emplace_back(strip_extension(std::filesystem::relative(it->path(), root)), it->path());
        }
        std::sort(found.begin(), found.end());
        for (const auto& [name, file] : found) add_subject(cases, file, name, kind_of(file), base);
    }
    std::map<std::string, const SnapshotCase*> seen;
    for (const auto& c : cases) {
        auto [it, fresh] = seen.emplace(c.name, &c);
        if (!fresh)
            throw Error({c.origin}, "two snapshot cases are named '" + c.name + "': " + it->second->origin + " and " + c.origin +
                                        " (their golden would be the same file)");
    }
    return cases;
}

}  // namespace eclat::cli
