#pragma once
// Where a file named inside another file (a glTF buffer or image, a scene's texture or glTF
// instance, a pass graph's include or shader) may be read from, so untrusted assets cannot make
// Éclat read — and draw, sample or report on — a file outside the project they came with.
//
// The roots of a load: Éclat's own shaders and pass graphs, each --allow-path folder, and, when
// the file the user named lies in none of those, its project (the nearest ancestor folder
// holding `.git` or `scenes/`) or else that file's own folder. A named path is allowed when it
// is relative, has no URI scheme (data: URIs are decoded by the caller, never opened), and lies
// inside a root both as written (after `..` is folded) and after symbolic links are resolved.
// Nothing is opened to decide: the check runs before the file is read.
#include <filesystem>
#include <string>
#include <vector>

namespace eclat {

struct ResolvedPath {
    std::filesystem::path path;  // base / named, lexically normal: what to open
    std::string refusal;         // empty when allowed; else why not (names `named` and `path`)
};

class PathPolicy {
public:
    // Only the process-wide roots (Éclat's data, --allow-path).
    PathPolicy();
    // The roots for loading `file`, the file a user named (see the top of this header).
    static PathPolicy for_file(const std::filesystem::path& file);

    // Adds `dir` (resolved against the working directory) as a root.
    void add_root(const std::filesystem::path& dir);
    const std::vector<std::filesystem::path>& roots() const { return roots_; }

    // `named`, as written in a file whose folder is `base`. Never throws for what `named` says:
    // callers turn a refusal into an Error at their file and JSON pointer.
    ResolvedPath resolve(const std::filesystem::path& base, const std::string& named) const;
    // Whether `path` lies inside a root, as written and after resolving symbolic links (for
    // paths built by a third-party reader, as tinygltf builds base + uri).
    bool allows(const std::filesystem::path& path) const;

    // "(A, B); --allow-path DIR adds a root": the tail of every refusal.
    std::string roots_text() const;

private:
    std::vector<std::filesystem::path> roots_;            // absolute, lexically normal
    std::vector<std::filesystem::path> canonical_roots_;  // the same, symbolic links resolved
};

// The project root of `file`: its nearest ancestor folder holding `.git` or `scenes/`, else the
// folder `file` is in (absolute, lexically normal).
std::filesystem::path project_root(const std::filesystem::path& file);

// Roots added for the whole run (`--allow-path DIR`, repeatable). Each must be an existing
// folder (Error otherwise); relative ones resolve against the working directory now.
void set_allowed_paths(const std::vector<std::string>& dirs);
const std::vector<std::filesystem::path>& allowed_paths();

// The URI scheme `named` starts with ("http" for "http://x", "file" for "file:///x"), or "".
std::string uri_scheme(const std::string& named);

}  // namespace eclat
