// JsonDocument (syntax errors with file:line:col, locate() for JSON pointers) and JsonObject (the
// checked reader: types, ranges, unknown keys with "did you mean").
#include "core/json.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

using eclat::Error;
using eclat::JsonDocument;
using eclat::JsonObject;

namespace {

::testing::AssertionResult contains(const std::string& text, const std::string& part) {
    if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

// The Error `f` throws (a test failure, and an empty message, if it throws none).
Error error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e;
    }
    ADD_FAILURE() << "no eclat::Error was thrown";
    return Error("");
}

Error syntax_error(const std::string& text) {
    return error_of([&] { JsonDocument::parse(text, "doc.json"); });
}

std::string line_col(const eclat::SourceLocation& where) {
    return std::to_string(where.line) + ":" + std::to_string(where.column);
}

// ---- Syntax errors -------------------------------------------------------------------------

TEST(JsonSyntax, TrailingCommaPointsAtTheClosingBrace) {
    Error e = syntax_error("{\n  \"a\": 1,\n  \"b\": 2,\n}\n");
    EXPECT_EQ(line_col(e.where()), "4:1");
    EXPECT_EQ(e.where().file, "doc.json");
    EXPECT_TRUE(contains(e.what(), "doc.json:4:1: JSON syntax error"));
}

TEST(JsonSyntax, DoubleCommaPointsAtTheSecondComma) {
    Error e = syntax_error("{\n  \"camera\": {\"position\": [0,0,3],\n  \"fovY\": 45,,\n}\n");
    EXPECT_EQ(line_col(e.where()), "3:14");
}

TEST(JsonSyntax, MissingBracketAtEndOfFilePointsJustPastTheLastCharacter) {
    EXPECT_EQ(line_col(syntax_error("{\n  \"a\": [1, 2]").where()), "2:14");
    // With a final newline the end of input is the start of the (empty) next line.
    EXPECT_EQ(line_col(syntax_error("{\n  \"a\": [1, 2]\n").where()), "3:1");
}

TEST(JsonSyntax, EmptyAndBlankFilesAreErrorsAtTheEnd) {
    Error empty = syntax_error("");
    EXPECT_EQ(line_col(empty.where()), "1:1");
    EXPECT_TRUE(contains(empty.what(), "doc.json:1:1: JSON syntax error"));
    EXPECT_EQ(line_col(syntax_error("  \n  ").where()), "2:3");
}

TEST(JsonSyntax, MissingCommaPointsAtTheStartOfTheNextKey) {
    // The most common slip: two members without a comma between them.
    EXPECT_EQ(line_col(syntax_error("{\n  \"a\": 1\n  \"b\": 2\n}").where()), "3:3");
    EXPECT_EQ(line_col(syntax_error("{\n  \"a\": \"x\\\"y\" \"next\"\n}").where()), "2:15");
}

TEST(JsonSyntax, UnexpectedNumberPointsAtItsFirstDigit) {
    EXPECT_EQ(line_col(syntax_error("{\n  \"a\": [1 -23.5]\n}").where()), "2:11");
    EXPECT_EQ(line_col(syntax_error("[true false]").where()), "1:7");
}

TEST(JsonSyntax, MissingColonPointsAtTheValueThatCameInstead) {
    EXPECT_EQ(line_col(syntax_error("{\n  \"a\" \"b\"\n}").where()), "2:7");
}

TEST(JsonSyntax, UnknownLiteralPointsInsideTheLiteral) {
    Error e = syntax_error("{\"ok\": truth}");
    EXPECT_EQ(e.where().line, 1);
    EXPECT_GE(e.where().column, 8);  // within "truth" (cols 8-12), where reading gave up
    EXPECT_LE(e.where().column, 12);
}

TEST(JsonSyntax, MessageDropsNlohmannsOwnPositionPrefix) {
    Error e = syntax_error("[1,]");
    EXPECT_FALSE(contains(e.what(), "json.exception")) << e.what();
    EXPECT_FALSE(contains(e.what(), "parse error at line")) << e.what();
}

TEST(JsonSyntax, LoadOfAMissingFileNamesIt) {
    Error e = error_of([] { JsonDocument::load("/nonexistent/eclat/scene.json"); });
    EXPECT_TRUE(contains(e.what(), "/nonexistent/eclat/scene.json"));
    EXPECT_TRUE(contains(e.what(), "file not found"));
}

// ---- locate() ------------------------------------------------------------------------------

const char* kNested = R"({
  "camera": {"position": [0, 0, 3], "target": [0,
      1,
      2]},
  "list": [ {"x": 1}, [10, [20, 30]], "s" ],
  "deep": {"a": {"b": {"c": true}}}
})";

TEST(JsonLocate, FindsNestedObjectAndArrayValues) {
    JsonDocument doc = JsonDocument::parse(kNested, "n.json");
    EXPECT_EQ(line_col(doc.locate("")), "1:1");
    EXPECT_EQ(line_col(doc.locate("/camera")), "2:13");
    EXPECT_EQ(line_col(doc.locate("/camera/position")), "2:26");
    EXPECT_EQ(line_col(doc.locate("/camera/position/2")), "2:33");
    EXPECT_EQ(line_col(doc.locate("/camera/target/1")), "3:7");
    EXPECT_EQ(line_col(doc.locate("/camera/target/2")), "4:7");
    EXPECT_EQ(line_col(doc.locate("/list/0/x")), "5:19");
    EXPECT_EQ(line_col(doc.locate("/list/1/1/1")), "5:33");
    EXPECT_EQ(line_col(doc.locate("/list/2")), "5:39");
    EXPECT_EQ(line_col(doc.locate("/deep/a/b/c")), "6:29");
}

TEST(JsonLocate, KeepsTheFileAndPointer) {
    JsonDocument doc = JsonDocument::parse(kNested, "n.json");
    eclat::SourceLocation where = doc.locate("/camera/target");
    EXPECT_EQ(where.file, "n.json");
    EXPECT_EQ(where.pointer, "/camera/target");
}

TEST(JsonLocate, AbsentValuesHaveNoLineOrColumn) {
    JsonDocument doc = JsonDocument::parse(kNested, "n.json");
    EXPECT_EQ(line_col(doc.locate("/nope")), "0:0");
    EXPECT_EQ(line_col(doc.locate("/list/3")), "0:0");
    EXPECT_EQ(line_col(doc.locate("/list/x")), "0:0");
    EXPECT_EQ(line_col(doc.locate("/deep/a/b/c/d")), "0:0");
}

TEST(JsonLocate, KeysWithSlashAndTildeUseRfc6901Escapes) {
    JsonDocument doc = JsonDocument::parse(R"({"a/b": 1, "a~b": 2, "~1": 3, "/": {"~": 4}})", "k.json");
    EXPECT_EQ(line_col(doc.locate("/a~1b")), "1:9");
    EXPECT_EQ(line_col(doc.locate("/a~0b")), "1:19");
    EXPECT_EQ(line_col(doc.locate("/~01")), "1:28");  // the key "~1", not "/"
    EXPECT_EQ(line_col(doc.locate("/~1/~0")), "1:42");
    EXPECT_EQ(eclat::pointer_token("a/b~c"), "a~1b~0c");
}

TEST(JsonLocate, StringsWithBracesBracketsAndEscapedQuotesAreSkipped) {
    const std::string text =
        "{\n"
        "  \"decoy\": \"}]{[\\\" \\\\\",\n"          // "}]{[\" \\"
        "  \"arr\": [\"]\", {\"k\": \"{\"}, \"\\\"]\"],\n"  // ["]", {"k": "{"}, "\"]"]
        "  \"key\\\"q\": {\"t\": 7}\n"               // "key\"q": {"t": 7}
        "}";
    JsonDocument doc = JsonDocument::parse(text, "s.json");
    ASSERT_EQ(doc.root()["arr"].size(), 3u);
    EXPECT_EQ(line_col(doc.locate("/arr")), "3:10");
    EXPECT_EQ(line_col(doc.locate("/arr/1/k")), "3:22");
    EXPECT_EQ(line_col(doc.locate("/arr/2")), "3:28");
    EXPECT_EQ(line_col(doc.locate("/key\"q/t")), "4:19");
}

TEST(JsonLocate, FailNamesFileLineColumnAndPointer) {
    JsonDocument doc = JsonDocument::parse(kNested, "n.json");
    Error e = error_of([&] { doc.fail("/list/1/1/1", "too big"); });
    EXPECT_STREQ(e.what(), "n.json:5:33: /list/1/1/1: too big");
}

// ---- JsonObject ----------------------------------------------------------------------------

const char* kValues = R"({
  "name": 5,
  "count": 2.5,
  "big": 1000,
  "ratio": -0.5,
  "flag": "yes",
  "pos": [1, 2, "three"],
  "pair": [1, 2, 3],
  "mode": "tesselated",
  "sub": {"x": 1, "colour": [1, 1, 1]}
})";

TEST(JsonObjectRead, WrongTypeNamesPointerAndExpectedAndFoundTypes) {
    JsonDocument doc = JsonDocument::parse(kValues, "v.json");
    JsonObject o(doc, doc.root(), "");
    Error s = error_of([&] { o.string("name"); });
    EXPECT_STREQ(s.what(), "v.json:2:11: /name: expected a string, found number");
    Error b = error_of([&] { o.boolean("flag", false); });
    EXPECT_STREQ(b.what(), "v.json:6:11: /flag: expected true or false, found string");
    Error n = error_of([&] { o.number("flag", 0.0, 0.0, 1.0); });
    EXPECT_TRUE(contains(n.what(), "/flag: expected a number, found string"));
    Error i = error_of([&] { o.integer("count", 1, 0, 10); });
    EXPECT_STREQ(i.what(), "v.json:3:12: /count: expected an integer, found 2.5");
    Error obj = error_of([&] { o.object("pos"); });
    EXPECT_STREQ(obj.what(), "v.json:7:10: /pos: expected an object, found array");
}

TEST(JsonObjectRead, OutOfRangeNamesPointerValueAndRange) {
    JsonDocument doc = JsonDocument::parse(kValues, "v.json");
    JsonObject o(doc, doc.root(), "");
    Error big = error_of([&] { o.integer("big", 1, 0, 100); });
    EXPECT_STREQ(big.what(), "v.json:4:10: /big: value 1000 is out of range [0, 100]");
    Error neg = error_of([&] { o.number("ratio", 0.0, 0.0, 1.0); });
    EXPECT_TRUE(contains(neg.what(), "v.json:5:12: /ratio: value -0.5 is out of range [0"));
    EXPECT_DOUBLE_EQ(o.number("ratio", 0.0, -1.0, 1.0), -0.5);  // inclusive bounds
    EXPECT_EQ(o.integer("big", 1, 1000, 1000), 1000);
}

TEST(JsonObjectRead, FallbacksApplyOnlyWhenTheKeyIsAbsent) {
    JsonDocument doc = JsonDocument::parse(kValues, "v.json");
    JsonObject o(doc, doc.root(), "");
    EXPECT_EQ(o.integer("absent", 7, 0, 10), 7);
    EXPECT_EQ(o.string("absent2", "dflt"), "dflt");
    EXPECT_EQ(o.vec3("absent3", {1, 2, 3}), glm::vec3(1, 2, 3));
    EXPECT_EQ(o.vec3("pair", {0, 0, 0}), glm::vec3(1, 2, 3));
    Error missing = error_of([&] { o.string("required"); });
    EXPECT_TRUE(contains(missing.what(), "missing required key 'required'"));
}

TEST(JsonObjectRead, VectorWithAWrongElementNamesThatElement) {
    JsonDocument doc = JsonDocument::parse(kValues, "v.json");
    JsonObject o(doc, doc.root(), "");
    Error e = error_of([&] { o.vec3("pos", {}); });
    EXPECT_STREQ(e.what(), "v.json:7:17: /pos/2: expected a number, found string");
}

TEST(JsonObjectRead, VectorOfTheWrongLengthSaysHowLong) {
    JsonDocument doc = JsonDocument::parse(kValues, "v.json");
    JsonObject o(doc, doc.root(), "");
    Error e = error_of([&] { o.vec2("pair", {}); });
    EXPECT_STREQ(e.what(), "v.json:8:11: /pair: expected an array of 2 numbers, found an array of 3");
    Error n = error_of([&] { o.vec4("ratio", {}); });
    EXPECT_TRUE(contains(n.what(), "/ratio: expected an array of 4 numbers, found number"));
}

TEST(JsonObjectRead, NestedObjectPointersIncludeTheParent) {
    JsonDocument doc = JsonDocument::parse(kValues, "v.json");
    JsonObject o(doc, doc.root(), "");
    JsonObject sub = o.object("sub");
    EXPECT_EQ(sub.pointer(), "/sub");
    sub.number("x", 0.0, 0.0, 1.0);
    Error e = error_of([&] { sub.finish(); });
    EXPECT_STREQ(e.what(), "v.json:10:29: /sub/colour: unknown key 'colour'");
}

TEST(JsonObjectRead, ChoiceRefusesUnknownValuesWithDidYouMeanAndTheList) {
    JsonDocument doc = JsonDocument::parse(kValues, "v.json");
    JsonObject o(doc, doc.root(), "");
    Error e = error_of([&] { o.choice("mode", "vertex", {"vertex", "tessellated", "off"}); });
    EXPECT_STREQ(e.what(),
                 "v.json:9:11: /mode: unknown value 'tesselated' (did you mean 'tessellated'?); expected one "
                 "of: vertex, tessellated, off");
    EXPECT_EQ(o.choice("absent", "off", {"vertex", "off"}), "off");
}

TEST(JsonObjectFinish, NamesTheUnknownKeyWithDidYouMean) {
    JsonDocument doc = JsonDocument::parse(R"({"position": [0, 0, 1],
 "fovy": 45})",
                                           "c.json");
    JsonObject o(doc, doc.root(), "");
    o.vec3("position", {});
    o.number("fovY", 45.0, 1.0, 179.0);
    Error e = error_of([&] { o.finish(); });
    EXPECT_STREQ(e.what(), "c.json:2:10: /fovy: unknown key 'fovy' (did you mean 'fovY'?)");
}

TEST(JsonObjectFinish, SuggestsOptionalKeysThatWereOnlyAskedAbout) {
    // Readers test optional keys with has() before reading them; a typo of such a key must
    // still get a suggestion even though the correctly spelt key was never read.
    JsonDocument doc = JsonDocument::parse(R"({"mesh": {}, "materail": "rock"})", "e.json");
    JsonObject o(doc, doc.root(), "");
    o.allow("mesh");
    EXPECT_FALSE(o.has("material"));
    Error e = error_of([&] { o.finish(); });
    EXPECT_TRUE(contains(e.what(), "/materail: unknown key 'materail' (did you mean 'material'?)"));
}

TEST(JsonObjectFinish, AskingAboutAKeyDoesNotMakeItAccepted) {
    JsonDocument doc = JsonDocument::parse(R"({"extra": 1})", "e.json");
    JsonObject o(doc, doc.root(), "");
    EXPECT_TRUE(o.has("extra"));
    Error e = error_of([&] { o.finish(); });
    EXPECT_TRUE(contains(e.what(), "/extra: unknown key 'extra'"));
}

TEST(JsonObjectFinish, AcceptsAllowedAndReadKeysAndGivesNoWildSuggestion) {
    JsonDocument doc = JsonDocument::parse(R"({"a": 1, "b": 2, "zzzzzz": 3})", "e.json");
    JsonObject o(doc, doc.root(), "");
    o.allow("a");
    o.integer("b", 0, 0, 5);
    Error e = error_of([&] { o.finish(); });
    EXPECT_TRUE(contains(e.what(), "unknown key 'zzzzzz'"));
    EXPECT_FALSE(contains(e.what(), "did you mean")) << e.what();
    o.allow("zzzzzz");
    EXPECT_NO_THROW(o.finish());
}

TEST(JsonObjectRead, ConstructingFromANonObjectNamesThePointer) {
    JsonDocument doc = JsonDocument::parse("{\"list\": [1]}", "l.json");
    Error e = error_of([&] { JsonObject(doc, doc.root()["list"], "/list"); });
    EXPECT_STREQ(e.what(), "l.json:1:10: /list: expected an object, found array");
}

}  // namespace

// locate() caches container offsets: asking in any order must give what a fresh document gives.
TEST(JsonLocate, CachedAnswersEqualFreshOnesInAnyOrder) {
    const std::string text =
        "{\n  \"a\": [1, {\"b\": [true, null]}, \"x\"],\n  \"c~d\": {\"e/f\": {\"g\": 2}},\n"
        "  \"h\": [[0, [1, 2]], {}]\n}\n";
    const std::vector<std::string> pointers = {"/h/0/1/1", "/a/1/b/1", "/c~0d/e~1f/g", "/a", "/a/2",     "/h/1",
                                               "/a/1/b",   "/h/0",     "/c~0d",        "",   "/missing", "/a/9"};
    eclat::JsonDocument shared = eclat::JsonDocument::parse(text, "t.json");
    for (int round = 0; round < 2; ++round)
        for (const auto& p : pointers) {
            eclat::SourceLocation cached = shared.locate(p);
            eclat::SourceLocation fresh = eclat::JsonDocument::parse(text, "t.json").locate(p);
            EXPECT_EQ(cached.line, fresh.line) << p;
            EXPECT_EQ(cached.column, fresh.column) << p;
        }
    eclat::SourceLocation g = shared.locate("/c~0d/e~1f/g");
    EXPECT_EQ(g.line, 3);
    EXPECT_EQ(g.column, 24);
}

// A number beyond double's range is well-formed JSON that nlohmann cannot hold: it must be an
// Error with a place, not an exception that ends the process (found by the fuzzer).
TEST(JsonParse, NumberOverflowIsAnErrorWithLineAndColumn) {
    try {
        eclat::JsonDocument::parse("{\n  \"a\": [1, 1e309]\n}", "big.json");
        FAIL() << "expected an error";
    } catch (const eclat::Error& e) {
        std::string what = e.what();
        EXPECT_NE(what.find("big.json:2:12"), std::string::npos) << what;
        EXPECT_NE(what.find("number overflow"), std::string::npos) << what;
    }
}
