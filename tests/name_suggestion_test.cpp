// name_suggestion_test.cpp — "did you mean": edit distances and the closest known name.
#include <gtest/gtest.h>

#include "cli/name_suggestion.h"

namespace eclair {
namespace {

TEST(NameSuggestion, CountsInsertionsDeletionsSubstitutionsAndSwaps) {
    EXPECT_EQ(editDistance("render", "render"), 0u);
    EXPECT_EQ(editDistance("rendr", "render"), 1u);    // deletion
    EXPECT_EQ(editDistance("renderr", "render"), 1u);  // insertion
    EXPECT_EQ(editDistance("rander", "render"), 1u);   // substitution
    EXPECT_EQ(editDistance("redner", "render"), 1u);   // neighbours swapped
    EXPECT_EQ(editDistance("", "abc"), 3u);
    EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
}

TEST(NameSuggestion, SuggestsTheNearestOrTheOnlyExtension) {
    const std::vector<std::string> commands{"render", "compare", "devices"};
    EXPECT_EQ(closestName("rendr", commands), "render");
    EXPECT_EQ(closestName("compair", commands), "compare");
    EXPECT_EQ(closestName("dev", commands), "devices");  // the only name it begins
    EXPECT_EQ(closestName("paint", commands), "");       // nothing close
    const std::vector<std::string> options{"--threads", "--threshold", "--tile", "--spp"};
    EXPECT_EQ(closestName("--thresh", options), "--threshold");
    EXPECT_EQ(closestName("--t", options), "") << "three names begin with it, none is near";
    EXPECT_EQ(closestName("--sp", options), "--spp");
    EXPECT_EQ(didYouMean("--tiel", options), "; did you mean '--tile'?");
    EXPECT_EQ(didYouMean("--zzzzzz", options), "");
}

}  // namespace
}  // namespace eclair
