#pragma once
// The scene file being edited: its exact text and its parsed value. Edits are RFC 6902 JSON
// Patches; the value changes through nlohmann's patch(), the text by replacing only the bytes of
// the values each operation touches, so a save after one change is a one-line diff.
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "editor/core/doc_json.hpp"
#include "editor/core/json_style.hpp"

namespace eclat::editor {

// A patch operation that cannot be applied: which one (its index in the patch), the member at
// fault ("path", "from", "value", "op"), the pointer that member names, and what is wrong
// ("/materials/nope does not exist"). The document is left as it was. what() reads
// "/2/path: /materials/nope does not exist".
class PatchError : public Error {
public:
    PatchError(std::size_t index, std::string member, std::string pointer, const std::string& problem);
    std::size_t index() const noexcept { return index_; }
    const std::string& member() const noexcept { return member_; }
    const std::string& pointer() const noexcept { return pointer_; }
    const std::string& problem() const noexcept { return problem_; }

private:
    std::size_t index_;
    std::string member_;
    std::string pointer_;
    std::string problem_;
};

// The member of an inverse patch's operations that carries the text spans they put back, so undo
// restores the text byte for byte; JSON Patch ignores members it does not define.
inline constexpr const char* kTextHint = "eclat:text";
// `patch` without those members (what the world or a person should see).
DocJson without_text_hints(const DocJson& patch);

// What was loaded or last saved: a file on disk whose size or hash no longer matches was changed
// by someone else (a new mtime with the same bytes is no change; mtime is kept for display).
struct DiskStamp {
    bool exists = false;
    std::uintmax_t size = 0;
    std::filesystem::file_time_type mtime{};
    std::uint64_t hash = 0;  // FNV-1a of the bytes
};

class SceneDocument {
public:
    static SceneDocument load(const std::filesystem::path& file);  // throws eclat::Error (file:line:col)
    static SceneDocument from_text(std::string text, std::filesystem::path file);  // tests, reloads
    const std::filesystem::path& path() const;
    const DocJson& value() const;
    const std::string& text() const;  // what save() writes: untouched parts byte-identical to the file
    // Applies one RFC 6902 patch (an array of operations); throws PatchError (index of the failing
    // operation, its pointer, what is wrong) and leaves the document unchanged on failure.
    // Returns the inverse patch (applying it restores value() and text() byte for byte).
    DocJson apply(const DocJson& patch);
    // True when the file on disk is no longer what was loaded or last saved (mtime+size+hash).
    bool changed_on_disk() const;
    // Atomic save (temp file in the same folder, fsync, rename, fsync folder); `to` empty = path().
    // Refuses (throws Error) when the file changed on disk since load/save unless `overwrite_external`.
    void save(const std::filesystem::path& to = {}, bool overwrite_external = false);
    void reload_from_disk();  // "reload": the disk version replaces ours (history cleared by the caller)
    // "keep mine": the version now on disk is known and given up, so the next save replaces it
    // without asking (a later external change is detected again).
    void keep_mine();

    // How many operations fell back to a full re-serialisation because a splice did not
    // reproduce the value (an odd layout); tests read it.
    std::size_t fallback_count() const { return fallbacks_; }

private:
    std::filesystem::path path_;
    std::string text_;
    DocJson value_;
    DiskStamp stamp_;  // of path_, when loaded or last saved there
    JsonStyle style_;  // the file's layout as loaded: new values are written in it
    std::size_t fallbacks_ = 0;
};

}  // namespace eclat::editor
