#include "editor/core/scene_document.hpp"

#include <cstdlib>
#include <utility>

#include <unistd.h>

#include "core/file_io.hpp"
#include "core/hash.hpp"
#include "core/json.hpp"
#include "editor/core/json_spans.hpp"
#include "editor/core/json_style.hpp"
#include "editor/core/patch_ops.hpp"
#include "editor/core/patch_text.hpp"

namespace eclat::editor {

namespace {

// Deeper files are refused at load: the span indexer and the writer recurse per level.
constexpr std::size_t kMaxDepth = 256;

DocJson parse_value(const std::string& text, const std::string& file) {
    if (nesting_depth(text) > kMaxDepth) throw Error({file}, "JSON nested deeper than " + std::to_string(kMaxDepth) + " levels");
    try {
        return DocJson::parse(text);
    } catch (const DocJson::exception&) {
        JsonDocument::parse(text, file);  // throws the project's error, with line:col
        throw Error({file}, "JSON syntax error");
    }
}

// One text edit of an applied operation and the bytes it replaced (for undo).
struct DoneSplice {
    Splice splice;
    std::string removed;
};

DocJson hint_of(const std::vector<DoneSplice>& done) {
    // Undo runs the splices backwards, each putting back what it replaced.
    DocJson hint = DocJson::array();
    for (auto it = done.rbegin(); it != done.rend(); ++it)
        hint.push_back({{"at", it->splice.at}, {"expect", it->splice.text}, {"text", it->removed}});
    return hint;
}

// A splice an inverse patch carries, with the bytes it expects to find where it applies (a
// stale hint, from a text that has changed since, is ignored).
struct HintSplice {
    Splice splice;
    std::string expect;
};

std::optional<std::vector<HintSplice>> hint_splices(const DocJson& op) {
    auto it = op.find(kTextHint);
    if (it == op.end() || !it->is_array()) return std::nullopt;
    std::vector<HintSplice> out;
    for (const auto& s : *it) {
        if (!s.is_object() || !s.contains("at") || !s.contains("expect") || !s.contains("text") ||
            !s["at"].is_number_unsigned() || !s["expect"].is_string() || !s["text"].is_string())
            return std::nullopt;
        std::string expect = s["expect"].get<std::string>();
        out.push_back({Splice{s["at"].get<std::size_t>(), expect.size(), s["text"].get<std::string>()}, std::move(expect)});
    }
    return out;
}

DocJson strip_member(DocJson op) {
    if (op.is_object()) op.erase(kTextHint);
    return op;
}

DiskStamp stamp_of(const std::filesystem::path& file, const std::string* known_bytes = nullptr) {
    DiskStamp stamp;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) return stamp;
    stamp.exists = true;
    stamp.size = std::filesystem::file_size(file, ec);
    stamp.mtime = std::filesystem::last_write_time(file, ec);
    stamp.hash = fnv1a64(known_bytes ? *known_bytes : read_text_file(file));
    return stamp;
}

}  // namespace

PatchError::PatchError(std::size_t index, std::string member, std::string pointer, const std::string& problem)
    : Error(SourceLocation{"", 0, 0, "/" + std::to_string(index) + (member.empty() ? "" : "/" + member)}, problem),
      index_(index),
      member_(std::move(member)),
      pointer_(std::move(pointer)),
      problem_(problem) {}

DocJson without_text_hints(const DocJson& patch) {
    DocJson out = patch;
    if (out.is_array())
        for (auto& op : out)
            if (op.is_object()) op.erase(kTextHint);
    return out;
}

SceneDocument SceneDocument::load(const std::filesystem::path& file) {
    SceneDocument doc = from_text(read_text_file(file), file);
    doc.stamp_ = stamp_of(file, &doc.text_);
    return doc;
}

SceneDocument SceneDocument::from_text(std::string text, std::filesystem::path file) {
    SceneDocument doc;
    doc.value_ = parse_value(text, file.string());
    doc.text_ = std::move(text);
    doc.path_ = std::move(file);
    doc.style_ = detect_style(doc.text_);
    // When the file on disk holds this very text, the document is its version (a reload that
    // read the file itself); otherwise a save over it is an overwrite of someone else's file.
    try {
        DiskStamp disk = stamp_of(doc.path_);
        if (disk.exists && disk.size == doc.text_.size() && disk.hash == fnv1a64(doc.text_)) doc.stamp_ = disk;
    } catch (const Error&) {}
    return doc;
}

const std::filesystem::path& SceneDocument::path() const { return path_; }
const DocJson& SceneDocument::value() const { return value_; }
const std::string& SceneDocument::text() const { return text_; }

DocJson SceneDocument::apply(const DocJson& patch) {
    if (!patch.is_array())
        throw Error({path_.string()}, "a JSON Patch is an array of operations, found " + std::string(patch.type_name()));
    // Check and apply every operation to the value first: any error leaves the document as it was.
    std::vector<CheckedOperation> checked;
    std::vector<DocJson> states{value_};  // states[i]: before operation i; the last: after all
    for (std::size_t i = 0; i < patch.size(); ++i) {
        checked.push_back(check_operation(states.back(), patch[i], i));
        DocJson op = strip_member(patch[i]);
        // The document's own pointer: with "-" resolved as checked.
        op["path"] = join_pointer(checked.back().path_tokens, checked.back().path_tokens.size());
        // A move onto itself changes nothing (nlohmann's would re-add an object member last).
        if (checked.back().op == "move" && checked.back().path == checked.back().from) {
            states.push_back(states.back());
            continue;
        }
        try {
            states.push_back(states.back().patch(DocJson::array({op})));
        } catch (const DocJson::exception& e) {
            throw PatchError(i, "path", checked.back().path, std::string("cannot apply: ") + e.what());
        }
    }
    DocJson value = states.back();

    // An inverse patch carries the spans its forward patch replaced: put them back verbatim.
    bool all_hinted = !patch.empty();
    std::vector<std::vector<HintSplice>> hinted;
    for (const auto& op : patch) {
        auto splices = hint_splices(op);
        if (!splices) all_hinted = false;
        else hinted.push_back(std::move(*splices));
    }
    std::string text = text_;
    std::vector<std::vector<DoneSplice>> done(patch.size());
    bool hints_hold = all_hinted;
    if (all_hinted) {
        for (std::size_t i = 0; i < hinted.size() && hints_hold; ++i)
            for (const HintSplice& h : hinted[i]) {
                if (h.splice.at > text.size() || text.compare(h.splice.at, h.splice.length, h.expect) != 0) {
                    hints_hold = false;
                    break;
                }
                done[i].push_back({h.splice, apply_splice(text, h.splice)});
            }
        DocJson parsed;
        if (hints_hold) {
            try {
                parsed = DocJson::parse(text);
            } catch (const DocJson::exception&) {
                hints_hold = false;
            }
        }
        // The restored text keeps the file's member order; the patched value may have moved a
        // re-added member to the end. Either is the same JSON.
        if (hints_hold && equal_ignoring_order(parsed, value)) {
            value = std::move(parsed);
        } else {
            hints_hold = false;
            text = text_;
            done.assign(patch.size(), {});
        }
    }
    if (!hints_hold) {
        const JsonStyle& style = style_;
        for (std::size_t i = 0; i < patch.size(); ++i) {
            const CheckedOperation& c = checked[i];
            const DocJson& before = states[i];
            const DocJson& after = states[i + 1];
            std::string candidate = text;
            std::vector<DoneSplice> splices;
            bool ok = true;
            auto run = [&](std::optional<Splice> s) {
                if (!ok) return;
                if (!s) {
                    ok = false;
                    return;
                }
                splices.push_back({*s, apply_splice(candidate, *s)});
            };
            try {
                if (c.op == "replace") run(splice_replace(candidate, style, c.path_tokens, *c.value));
                else if (c.op == "add") run(splice_add(candidate, style, c.path_tokens, *c.value));
                else if (c.op == "remove") run(splice_remove(candidate, c.path_tokens));
                else if (c.op == "copy")
                    run(splice_add(candidate, style, c.path_tokens, before.at(DocJson::json_pointer(c.from))));
                else if (c.op == "move" && c.path != c.from) {
                    run(splice_remove(candidate, c.from_tokens));
                    run(splice_add(candidate, style, c.path_tokens, before.at(DocJson::json_pointer(c.from))));
                }
            } catch (const DocJson::exception& e) {
                // dump() refuses a string that is not UTF-8 (a value built in code, not parsed).
                throw PatchError(i, "value", c.path, std::string("cannot write the value: ") + e.what());
            }
            if (ok) {
                try {
                    ok = DocJson::parse(candidate) == after;
                } catch (const DocJson::exception&) {
                    ok = false;
                }
            }
            if (!ok) {
                // A layout the splices do not handle: lay the whole file out afresh in its style.
                ++fallbacks_;
                candidate = text;
                Splice whole{0, text.size(), format_document(after, style)};
                splices = {{whole, apply_splice(candidate, whole)}};
            }
            text = std::move(candidate);
            done[i] = std::move(splices);
        }
        value = std::move(states.back());
    }

    // The inverse: each operation's inverse, last operation first; the first inverse operation
    // of each carries the spans that put its text back.
    DocJson inverse = DocJson::array();
    for (std::size_t i = patch.size(); i-- > 0;) {
        std::vector<DocJson> ops = inverse_operations(states[i], checked[i]);
        for (std::size_t k = 0; k < ops.size(); ++k) {
            ops[k][kTextHint] = k == 0 ? hint_of(done[i]) : DocJson::array();
            inverse.push_back(std::move(ops[k]));
        }
    }
    text_ = std::move(text);
    value_ = std::move(value);
    return inverse;
}

bool SceneDocument::changed_on_disk() const {
    DiskStamp now;
    try {
        now = stamp_of(path_);
    } catch (const Error&) {
        return true;  // unreadable now: not what we loaded
    }
    return now.exists != stamp_.exists || now.size != stamp_.size || now.hash != stamp_.hash;
}

void SceneDocument::reload_from_disk() {
    SceneDocument fresh = load(path_);
    text_ = std::move(fresh.text_);
    value_ = std::move(fresh.value_);
    stamp_ = fresh.stamp_;
    style_ = fresh.style_;
}

void SceneDocument::keep_mine() { stamp_ = stamp_of(path_); }

}  // namespace eclat::editor

namespace eclat::editor {

namespace {

// ECLAT_EDITOR_SAVE_HOLD=<marker>: the test hook that holds a save between writing the
// temporary and renaming it, so a test can kill the process there.
void hold_if_asked(const std::filesystem::path& tmp) {
    const char* marker = std::getenv("ECLAT_EDITOR_SAVE_HOLD");
    if (!marker || !*marker) return;
    write_text_file_atomically(marker, tmp.string() + "\n");
    for (;;) ::pause();
}

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
    std::error_code ec;
    if (std::filesystem::equivalent(a, b, ec)) return true;
    return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}

}  // namespace

void SceneDocument::save(const std::filesystem::path& to, bool overwrite_external) {
    const bool own = to.empty() || same_file(to, path_);
    std::filesystem::path target = to.empty() ? path_ : to;
    if (own && !overwrite_external && changed_on_disk()) {
        DiskStamp now = stamp_of(path_);
        std::string what = !now.exists ? "was deleted"
                                       : "changed on disk (" + std::to_string(now.size) + " bytes now, " +
                                             std::to_string(stamp_.size) + " when loaded or last saved)";
        throw Error({path_.string()}, what + " since the editor read it; reload it, or save again choosing to keep this version");
    }
    // Through a symbolic link to the file it names, so the link stays a link.
    std::error_code ec;
    if (std::filesystem::is_symlink(target, ec)) target = std::filesystem::canonical(target, ec);
    remove_stale_temporaries(target);
    write_text_file_durably(target, text_, DurableWrite{hold_if_asked});
    if (own) stamp_ = stamp_of(path_, &text_);
}

}  // namespace eclat::editor
