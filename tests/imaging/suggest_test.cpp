// SPDX-License-Identifier: Apache-2.0
// The nearest-name search behind every "did you mean": typos are found, unrelated words not.
#include "imaging/suggest.h"

#include <gtest/gtest.h>

namespace specula {
namespace {

TEST(Suggest, EditDistanceCountsASwapOfNeighboursAsOne) {
    EXPECT_EQ(edit_distance("phong", "phong"), 0u);
    EXPECT_EQ(edit_distance("phnog", "phong"), 1u);
    EXPECT_EQ(edit_distance("colr", "color"), 1u);
    EXPECT_EQ(edit_distance("pointt", "point"), 1u);
    EXPECT_EQ(edit_distance("", "abc"), 3u);
    EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

TEST(Suggest, NearestNameFindsTyposAndNothingFar) {
    const std::vector<std::string> terms = {"ambient", "lambert", "phong", "blinn_phong"};
    EXPECT_EQ(nearest_name("phnog", terms), "phong");
    EXPECT_EQ(nearest_name("lamber", terms), "lambert");
    EXPECT_EQ(nearest_name("brilliant_diffuse", terms), "");
    EXPECT_EQ(nearest_name("phong", terms), "") << "a known name is no typo";
    EXPECT_EQ(nearest_name("x", {"y"}), "") << "never the whole word";
    EXPECT_EQ(did_you_mean("colr", {"color", "ior"}), " (did you mean \"color\"?)");
    EXPECT_EQ(did_you_mean("rendr", {"render"}, '\''), " (did you mean 'render'?)");
    EXPECT_EQ(did_you_mean("zzz", {"render"}), "");
}

}  // namespace
}  // namespace specula
