// edit_distance (optimal string alignment) and the "did you mean" threshold.
#include "core/suggest.hpp"

#include <gtest/gtest.h>

using eclat::closest_match;
using eclat::did_you_mean;
using eclat::edit_distance;

namespace {

TEST(SuggestEditDistance, EmptyAndIdenticalStrings) {
    EXPECT_EQ(edit_distance("", ""), 0u);
    EXPECT_EQ(edit_distance("abc", ""), 3u);
    EXPECT_EQ(edit_distance("", "abcd"), 4u);
    EXPECT_EQ(edit_distance("material", "material"), 0u);
}

TEST(SuggestEditDistance, InsertionsDeletionsAndSubstitutionsCostOneEach) {
    EXPECT_EQ(edit_distance("colour", "color"), 1u);
    EXPECT_EQ(edit_distance("color", "colour"), 1u);
    EXPECT_EQ(edit_distance("fovy", "fovY"), 1u);  // case matters
    EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
    EXPECT_EQ(edit_distance("flaw", "lawn"), 2u);
}

TEST(SuggestEditDistance, SwappingNeighboursCostsOne) {
    EXPECT_EQ(edit_distance("scael", "scale"), 1u);
    EXPECT_EQ(edit_distance("ab", "ba"), 1u);
    EXPECT_EQ(edit_distance("materail", "material"), 1u);
    EXPECT_EQ(edit_distance("rokc", "rock"), 1u);
    // Two separate swaps are two edits.
    EXPECT_EQ(edit_distance("abcd", "badc"), 2u);
    // Optimal string alignment: a swapped pair is not edited again ("ca" -> "ac" -> "abc" is not allowed).
    EXPECT_EQ(edit_distance("ca", "abc"), 3u);
}

TEST(SuggestEditDistance, IsSymmetric) {
    for (auto [a, b] : {std::pair{"uvsphere", "sphere"}, {"tesselated", "tessellated"}, {"abc", "cab"}, {"x", ""}})
        EXPECT_EQ(edit_distance(a, b), edit_distance(b, a)) << a << " / " << b;
}

TEST(SuggestClosestMatch, PicksTheNearestCandidate) {
    const std::vector<std::string> keys = {"mesh", "material", "name", "light", "children", "transform"};
    EXPECT_EQ(closest_match("materail", keys), "material");
    EXPECT_EQ(closest_match("chidlren", keys), "children");
    EXPECT_EQ(closest_match("tranform", keys), "transform");
    EXPECT_EQ(closest_match("light", keys), "light");
    EXPECT_EQ(closest_match("sphere", {"uvsphere", "plane", "cube", "mirrored-plane"}), "uvsphere");
}

TEST(SuggestClosestMatch, NoSuggestionForUnrelatedWords) {
    const std::vector<std::string> keys = {"translation", "rotation", "rotationEuler", "scale"};
    EXPECT_EQ(closest_match("banana", keys), std::nullopt);
    EXPECT_EQ(closest_match("position", keys), std::nullopt);  // shares "tion", but 3 edits > the 2 allowed
    EXPECT_EQ(closest_match("uv", {"ao"}), std::nullopt);
    EXPECT_EQ(closest_match("cat", {"dog"}), std::nullopt);
    EXPECT_EQ(closest_match("anything", {}), std::nullopt);
}

TEST(SuggestClosestMatch, AllowedDistanceGrowsWithTheNameLength) {
    // Roughly one edit per three characters, at least one.
    EXPECT_EQ(closest_match("kx", {"ka"}), "ka");            // short: 1 edit allowed
    EXPECT_EQ(closest_match("abc", {"xbz"}), std::nullopt);  // 2 edits > 1
    EXPECT_EQ(closest_match("abcdef", {"abcdxy"}), "abcdxy");           // 6 chars: 2 allowed
    EXPECT_EQ(closest_match("abcdef", {"abcxyz"}), std::nullopt);       // 3 > 2
    EXPECT_EQ(closest_match("abcdefghi", {"abcdefxyz"}), "abcdefxyz");  // 9 chars: 3 allowed
    EXPECT_EQ(closest_match("abcdefghi", {"abcdewxyz"}), std::nullopt);
}

TEST(SuggestDidYouMean, FormatsASuffixOrNothing) {
    EXPECT_EQ(did_you_mean("fovy", {"fovY", "near", "far"}), " (did you mean 'fovY'?)");
    EXPECT_EQ(did_you_mean("zzzz", {"fovY", "near", "far"}), "");
}

}  // namespace
