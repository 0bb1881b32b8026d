#include "tracer/util/did_you_mean.h"

#include <gtest/gtest.h>

namespace aperture {
namespace {

TEST(DidYouMean, EditDistanceCountsInsertionsDeletionsAndSubstitutions) {
    EXPECT_EQ(EditDistance("", ""), 0u);
    EXPECT_EQ(EditDistance("--sp", "--spp"), 1u);
    EXPECT_EQ(EditDistance("kitten", "sitting"), 3u);
    EXPECT_EQ(EditDistance("--seed", "--seed"), 0u);
    EXPECT_EQ(EditDistance("abc", ""), 3u);
}

TEST(DidYouMean, DidYouMeanOnlyForNearWords) {
    const std::vector<std::string> flags = {"--spp", "--seed", "--sampler"};
    EXPECT_EQ(DidYouMean("--sp", flags), " (did you mean --spp?)");
    EXPECT_EQ(DidYouMean("--samplr", flags), " (did you mean --sampler?)");
    EXPECT_EQ(DidYouMean("--x", flags), "");
    EXPECT_EQ(DidYouMean("--frobnicate", flags), "");
}

TEST(DidYouMean, SceneKeys) {
    const std::vector<std::string> keys = {"RGB", "SPECEX", "EMITTANCE", "ABSCOEFF"};
    EXPECT_EQ(NearestWord("EMITANCE", keys), "EMITTANCE");
    EXPECT_EQ(NearestWord("ABSCOEF", keys), "ABSCOEFF");
    EXPECT_EQ(NearestWord("FOO", keys), "");
}

}  // namespace
}  // namespace aperture
