// SPDX-License-Identifier: Apache-2.0
// case.json's hand-written POV-Ray scene (validation/suite.h): a file of the case's own
// folder, always with its own thresholds.
#include <string>

#include <gtest/gtest.h>

#include "imaging/error.h"
#include "support/input_error.h"
#include "validation/suite.h"

namespace specula {
namespace {

using specula::testing::input_error;

const std::string kThresholds =
    R"("native_vs_povray": {"max_mean_abs": 0.001, "max_frac_over_1_255": 0.001, "reason": "r"},
       "native_vs_reference": {"max_mean_abs": 1e-5, "max_frac_over_1_255": 0, "reason": "r"})";
const std::string kHandwritten =
    R"(, "native_vs_handwritten": {"max_mean_abs": 0.002, "max_frac_over_1_255": 0.003,
                                   "reason": "by hand"})";

CaseSpec parse(const std::string& extra, const std::string& thresholds_extra) {
    return parse_case(R"({"reference": {"file": "reference.exr", "colorspace": "lin_rec709"},
                          "thresholds": {)" +
                          kThresholds + thresholds_extra + "}" + extra + "}",
                      "case.json", "/suite/feature");
}

TEST(CaseSpec, AHandwrittenSceneLivesInTheCaseFolderWithItsThresholds) {
    const CaseSpec c = parse(R"(, "handwritten_pov": "feature.pov")", kHandwritten);
    EXPECT_EQ(c.handwritten_pov, "/suite/feature/feature.pov");
    EXPECT_EQ(c.vs_handwritten.max_mean_abs, 0.002);
    EXPECT_EQ(c.vs_handwritten.max_frac_over_1_255, 0.003);
    EXPECT_EQ(c.vs_handwritten.reason, "by hand");
    EXPECT_TRUE(parse("", "").handwritten_pov.empty());
}

TEST(CaseSpec, AHandwrittenSceneOutsideTheFolderOrWithoutThresholdsIsRefused) {
    for (const char* name : {"../other/x.pov", "/etc/x.pov", ".x.pov", "x.inc", ""})
        EXPECT_EQ(input_error([&] {
                      parse(std::string(R"(, "handwritten_pov": ")") + name + "\"", kHandwritten);
                  }),
                  "case.json: /handwritten_pov: expected the name of a .pov file in the case's "
                  "folder")
            << name;
    EXPECT_EQ(input_error([] { parse(R"(, "handwritten_pov": "feature.pov")", ""); }),
              "case.json: /thresholds/native_vs_handwritten: missing: a handwritten_pov needs its "
              "thresholds");
    EXPECT_EQ(input_error([] { parse("", kHandwritten); }),
              "case.json: /thresholds/native_vs_handwritten: given without a handwritten_pov to "
              "compare with");
}

}  // namespace
}  // namespace specula
