// Random JSON Patch sequences on every shipped scene file: after each operation the text parses
// to the value nlohmann's patch() gives, the text outside a replaced value is untouched, undoing
// everything returns the file byte for byte, and redoing everything returns the edited text.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "editor/core/edit_history.hpp"
#include "editor/core/json_spans.hpp"
#include "editor/core/patch_ops.hpp"
#include "editor/core/scene_document.hpp"
#include "test_support.hpp"

namespace eclat::editor {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> shipped_scene_files() {
    std::vector<fs::path> files;
    for (const auto& entry : fs::recursive_directory_iterator(fs::path(ECLAT_SOURCE_DIR) / "scenes"))
        if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

struct Location {
    std::vector<std::string> tokens;
    const DocJson* value;
};

void collect(const DocJson& v, std::vector<std::string>& tokens, std::vector<Location>& out) {
    out.push_back({tokens, &v});
    if (v.is_object()) {
        for (auto it = v.begin(); it != v.end(); ++it) {
            tokens.push_back(it.key());
            collect(it.value(), tokens, out);
            tokens.pop_back();
        }
    } else if (v.is_array()) {
        for (std::size_t i = 0; i < v.size(); ++i) {
            tokens.push_back(std::to_string(i));
            collect(v[i], tokens, out);
            tokens.pop_back();
        }
    }
}

std::string pointer(const std::vector<std::string>& tokens) { return join_pointer(tokens, tokens.size()); }

class Generator {
public:
    explicit Generator(std::uint32_t seed) : rng_(seed) {}

    std::size_t below(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }

    DocJson value(int depth = 0) {
        switch (below(depth > 1 ? 6 : 9)) {
            case 0: return static_cast<int>(below(2000)) - 1000;
            case 1: return std::uniform_real_distribution<double>(-10, 10)(rng_);
            case 2: return "s" + std::to_string(below(1000)) + (below(4) == 0 ? " é/~\"q" : "");
            case 3: return below(2) == 0;
            case 4: return nullptr;
            case 5: return DocJson::array({below(10), 0.5, -1});
            case 6: {
                DocJson a = DocJson::array();
                for (std::size_t k = below(5); k-- > 0;) a.push_back(value(depth + 1));
                return a;
            }
            default: {
                DocJson o = DocJson::object();
                for (std::size_t k = below(5); k-- > 0;) o["k" + std::to_string(below(50))] = value(depth + 1);
                return o;
            }
        }
    }

    // A location where an add (or a move's or copy's target) can put a value: a new or existing
    // member of an object, an index up to the size of an array, or "-".
    std::string add_target(const std::vector<Location>& places) {
        std::vector<const Location*> containers;
        for (const auto& p : places)
            if (p.value->is_object() || p.value->is_array()) containers.push_back(&p);
        if (containers.empty()) return "";
        const Location& c = *containers[below(containers.size())];
        std::vector<std::string> tokens = c.tokens;
        if (c.value->is_object()) {
            if (!c.value->empty() && below(3) == 0)
                tokens.push_back(std::next(c.value->begin(), static_cast<long>(below(c.value->size()))).key());
            else tokens.push_back(below(5) == 0 ? "new/key~" + std::to_string(below(100)) : "new" + std::to_string(below(100)));
        } else {
            tokens.push_back(below(4) == 0 ? "-" : std::to_string(below(c.value->size() + 1)));
        }
        return pointer(tokens);
    }

    DocJson operation(const DocJson& doc) {
        std::vector<Location> places;
        std::vector<std::string> tokens;
        collect(doc, tokens, places);
        std::vector<const Location*> inner;  // every location but the root
        for (const auto& p : places)
            if (!p.tokens.empty()) inner.push_back(&p);
        const char* kinds[] = {"replace", "add", "remove", "move", "copy", "test"};
        for (;;) {
            std::string kind = kinds[below(6)];
            if (inner.empty() && kind != "add") continue;
            DocJson op = {{"op", kind}};
            if (kind == "replace" || kind == "remove" || kind == "test") {
                const Location& at = *inner[below(inner.size())];
                op["path"] = pointer(at.tokens);
                if (kind == "replace") op["value"] = value();
                if (kind == "test") op["value"] = *at.value;
                return op;
            }
            std::string target = add_target(places);
            if (target.empty()) continue;
            op["path"] = target;
            if (kind == "add") {
                op["value"] = value();
                return op;
            }
            const Location& from = *inner[below(inner.size())];
            op["from"] = pointer(from.tokens);
            // A value cannot move into itself.
            const std::string f = op["from"];
            if (kind == "move" && target.size() > f.size() && target.compare(0, f.size(), f) == 0 && target[f.size()] == '/')
                continue;
            if (kind == "move" && target == f) continue;
            return op;
        }
    }

private:
    std::mt19937 rng_;
};

struct Subject {
    std::string name;
    std::string text;
};

std::string read(const fs::path& file) { return test::read_file(file); }

std::vector<Subject> shipped_subjects() {
    std::vector<Subject> out;
    for (const auto& file : shipped_scene_files()) {
        std::string name = fs::relative(file, fs::path(ECLAT_SOURCE_DIR) / "scenes").replace_extension().string();
        for (auto& c : name)
            if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
        out.push_back({name, read(file)});
    }
    return out;
}

// The showcase in layouts no shipped file uses: as nlohmann writes it (4 spaces, everything
// expanded), with tabs, on one line, and with CRLF line ends.
std::vector<Subject> other_layouts() {
    const std::string showcase = read(fs::path(ECLAT_SOURCE_DIR) / "scenes/showcase.json");
    const DocJson value = DocJson::parse(showcase);
    std::string crlf;
    for (char c : showcase) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    return {{"dump4", value.dump(4) + "\n"}, {"tabs", value.dump(1, '\t')}, {"one_line", value.dump()}, {"crlf", crlf}};
}

class RandomEdits : public ::testing::TestWithParam<Subject> {};

TEST_P(RandomEdits, EveryStepParsesUndoAllIsByteIdenticalRedoAllReturnsTheEdit) {
    const SceneDocument original = SceneDocument::from_text(GetParam().text, GetParam().name + ".json");
    std::uint32_t seed = 1;
    for (char c : GetParam().name) seed = seed * 31 + static_cast<unsigned char>(c);
    Generator gen(seed);
    std::size_t replaces_checked = 0;
    for (int sequence = 0; sequence < 200; ++sequence) {
        SceneDocument doc = original;
        EditHistory history(doc);
        const std::size_t count = 1 + gen.below(20);
        std::vector<std::string> texts{doc.text()};  // texts[k]: after k operations
        for (std::size_t k = 0; k < count; ++k) {
            const DocJson before_value = doc.value();
            const std::string before_text = doc.text();
            // Moves whose target only exists before the move's removal are refused: draw again.
            DocJson op;
            CheckedOperation checked;
            for (;;) {
                op = gen.operation(before_value);
                try {
                    checked = check_operation(before_value, op, 0);
                    break;
                } catch (const PatchError& e) {
                    ASSERT_EQ(op["op"], "move") << e.what() << " " << op.dump();
                }
            }
            DocJson resolved = op;
            resolved["path"] = join_pointer(checked.path_tokens, checked.path_tokens.size());
            const DocJson expected = before_value.patch(DocJson::array({resolved}));
            history.apply(DocJson::array({op}));
            SCOPED_TRACE("sequence " + std::to_string(sequence) + " step " + std::to_string(k) + ": " + op.dump());
            ASSERT_EQ(DocJson::parse(doc.text()), doc.value()) << doc.text();
            ASSERT_EQ(doc.value(), expected) << doc.text();
            if (op["op"] == "replace" && !checked.path_tokens.empty()) {
                // Only the replaced value's bytes changed: the text before and after it is intact.
                auto span = value_span(before_text, checked.path_tokens);
                ASSERT_TRUE(span.has_value());
                const std::size_t tail = before_text.size() - span->end;
                ASSERT_EQ(doc.text().compare(0, span->begin, before_text, 0, span->begin), 0);
                ASSERT_GE(doc.text().size(), tail);
                ASSERT_EQ(doc.text().compare(doc.text().size() - tail, tail, before_text, span->end, tail), 0);
                ++replaces_checked;
            }
            texts.push_back(doc.text());
        }
        const std::string edited = doc.text();
        const DocJson edited_value = doc.value();
        for (std::size_t k = count; k-- > 0;) {
            history.undo();
            ASSERT_EQ(doc.text(), texts[k]) << "sequence " << sequence << ", undoing step " << k;
        }
        ASSERT_EQ(doc.text(), original.text()) << "sequence " << sequence;
        ASSERT_TRUE(equal_ignoring_order(doc.value(), original.value()));
        ASSERT_EQ(DocJson::parse(doc.text()), doc.value());
        while (history.can_redo()) history.redo();
        ASSERT_EQ(doc.text(), edited) << "sequence " << sequence;
        ASSERT_TRUE(equal_ignoring_order(doc.value(), edited_value));
        // These layouts are all plain: every operation was a splice, none re-serialised.
        ASSERT_EQ(doc.fallback_count(), 0u) << "sequence " << sequence;
    }
    EXPECT_GT(replaces_checked, 0u);
}

std::string test_name(const ::testing::TestParamInfo<Subject>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(ShippedScenes, RandomEdits, ::testing::ValuesIn(shipped_subjects()), test_name);
INSTANTIATE_TEST_SUITE_P(OtherLayouts, RandomEdits, ::testing::ValuesIn(other_layouts()), test_name);

}  // namespace
}  // namespace eclat::editor
