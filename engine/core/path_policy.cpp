#include "core/path_policy.hpp"

#include <cctype>
#include <system_error>

#include "core/error.hpp"
#include "core/paths.hpp"

namespace eclat {

namespace fs = std::filesystem;

namespace {

// Absolute and lexically normal, without a trailing separator ("/a/b/" → "/a/b").
fs::path normal_absolute(const fs::path& p) {
    std::error_code ec;
    fs::path a = fs::absolute(p, ec);
    if (ec) a = p;
    a = a.lexically_normal();
    if (!a.has_filename() && a != a.root_path()) a = a.parent_path();
    return a;
}

fs::path canonical_or_lexical(const fs::path& p) {
    std::error_code ec;
    fs::path c = fs::weakly_canonical(p, ec);
    if (ec) return fs::path();
    if (!c.has_filename() && c != c.root_path()) c = c.parent_path();
    return c;
}

// Whether `path` is `root` or lies below it, comparing whole components ("/a/bc" is not in "/a/b").
bool inside(const fs::path& path, const fs::path& root) {
    if (path.empty() || root.empty()) return false;
    auto p = path.begin();
    for (auto r = root.begin(); r != root.end(); ++r, ++p) {
        if (r->empty()) continue;  // a trailing separator
        if (p == path.end() || *p != *r) return false;
    }
    return true;
}

bool inside_any(const fs::path& path, const std::vector<fs::path>& roots) {
    for (const auto& r : roots)
        if (inside(path, r)) return true;
    return false;
}

std::vector<fs::path>& run_roots() {
    static std::vector<fs::path> roots;
    return roots;
}

}  // namespace

PathPolicy::PathPolicy() {
    // Éclat's own shaders and pass graphs; its scenes and assets are allowed as their project.
    add_root(data_directory() / "shaders");
    add_root(data_directory() / "scenes" / "pipelines");
    for (const auto& dir : allowed_paths()) add_root(dir);
}

PathPolicy PathPolicy::for_file(const fs::path& file) {
    PathPolicy policy;
    if (!policy.allows(file)) policy.add_root(project_root(file));
    return policy;
}

void PathPolicy::add_root(const fs::path& dir) {
    fs::path lexical = normal_absolute(dir);
    for (const auto& r : roots_)
        if (r == lexical) return;
    roots_.push_back(lexical);
    fs::path canonical = canonical_or_lexical(lexical);
    canonical_roots_.push_back(canonical.empty() ? lexical : canonical);
}

bool PathPolicy::allows(const fs::path& path) const {
    const fs::path lexical = normal_absolute(path);
    if (!inside_any(lexical, roots_)) return false;
    return inside_any(canonical_or_lexical(lexical), canonical_roots_);
}

std::string PathPolicy::roots_text() const {
    std::string list;
    for (const auto& r : roots_) list += (list.empty() ? "" : ", ") + r.string();
    return "(" + list + "); --allow-path DIR adds a root";
}

ResolvedPath PathPolicy::resolve(const fs::path& base, const std::string& named) const {
    ResolvedPath out;
    const std::string quoted = "'" + named + "'";
    if (named.empty()) {
        out.refusal = "empty path";
        return out;
    }
    if (const std::string scheme = uri_scheme(named); !scheme.empty()) {
        out.refusal = scheme == "data" ? quoted.substr(0, 40) + "...: a data: URI cannot name a file here"
                                       : quoted + ": the URI scheme '" + scheme +
                                             ":' is not allowed (only relative paths, and data: URIs in glTF)";
        return out;
    }
    const fs::path p(named);
    if (p.is_absolute()) {
        out.path = p.lexically_normal();
        out.refusal = quoted + " is an absolute path: name files relative to the file naming them, inside the allowed roots " +
                      roots_text();
        return out;
    }
    out.path = (base / p).lexically_normal();
    const fs::path lexical = normal_absolute(out.path);
    if (!inside_any(lexical, roots_)) {
        out.refusal = quoted + " resolves to " + lexical.string() + ", outside the allowed roots " + roots_text();
        return out;
    }
    const fs::path canonical = canonical_or_lexical(lexical);
    if (canonical.empty()) {
        out.refusal = quoted + " (" + lexical.string() + "): its symbolic links cannot be resolved";
    } else if (!inside_any(canonical, canonical_roots_)) {
        out.refusal = quoted + " resolves through a symbolic link to " + canonical.string() + ", outside the allowed roots " +
                      roots_text();
    }
    return out;
}

fs::path project_root(const fs::path& file) {
    const fs::path folder = normal_absolute(file).parent_path();
    std::error_code ec;
    // The filesystem root is never a project: it would allow every file.
    for (fs::path dir = folder; dir.has_relative_path(); dir = dir.parent_path()) {
        if (fs::exists(dir / ".git", ec) || fs::is_directory(dir / "scenes", ec)) return dir;
    }
    return folder;
}

void set_allowed_paths(const std::vector<std::string>& dirs) {
    std::vector<fs::path> roots;
    for (const auto& d : dirs) {
        std::error_code ec;
        if (!fs::is_directory(d, ec)) throw Error({d}, "--allow-path: not a folder");
        roots.push_back(normal_absolute(d));
    }
    run_roots() = std::move(roots);
}

const std::vector<fs::path>& allowed_paths() { return run_roots(); }

std::string uri_scheme(const std::string& named) {
    // RFC 3986: ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) ":", before any '/'.
    if (named.empty() || !std::isalpha(static_cast<unsigned char>(named[0]))) return "";
    for (std::size_t i = 1; i < named.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(named[i]);
        if (c == ':') {
            std::string scheme = named.substr(0, i);
            for (auto& ch : scheme) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
            return scheme;
        }
        if (!std::isalnum(c) && c != '+' && c != '-' && c != '.') return "";
    }
    return "";
}

}  // namespace eclat
