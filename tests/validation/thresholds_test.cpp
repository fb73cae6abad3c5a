// SPDX-License-Identifier: Apache-2.0
// A comparison's thresholds in case.json (validation/thresholds.h): the pixel-wise pair, the
// statistical pair or both, each refused form with its message.
#include <string>

#include <gtest/gtest.h>

#include "support/input_error.h"
#include "validation/suite.h"
#include "validation/thresholds.h"

namespace specula {
namespace {

using specula::testing::input_error;

Thresholds read(const std::string& object) {
    return read_thresholds(nlohmann::json::parse(object), "case.json",
                           "/thresholds/native_vs_povray");
}

std::string refused(const std::string& object) {
    return input_error([&] { read(object); });
}

TEST(CaseThresholds, ThePixelWisePairAloneIsAsBefore) {
    const Thresholds t =
        read(R"({"max_mean_abs": 0.002, "max_frac_over_1_255": 0, "reason": "r"})");
    EXPECT_TRUE(t.pixelwise);
    EXPECT_FALSE(t.statistical);
    EXPECT_EQ(t.max_mean_abs, 0.002);
    EXPECT_EQ(t.max_frac_over_1_255, 0);
    EXPECT_EQ(t.reason, "r");
}

TEST(CaseThresholds, TheStatisticalPairAloneOrBothPairs) {
    const Thresholds s =
        read(R"({"max_mean_difference": 0.005, "max_std_ratio_error": 0.05, "reason": "crand"})");
    EXPECT_FALSE(s.pixelwise);
    EXPECT_TRUE(s.statistical);
    EXPECT_EQ(s.max_mean_difference, 0.005);
    EXPECT_EQ(s.max_std_ratio_error, 0.05);
    EXPECT_EQ(s.reason, "crand");
    const Thresholds both = read(R"({"max_mean_abs": 0.1, "max_frac_over_1_255": 1,
        "max_mean_difference": 0, "max_std_ratio_error": 2, "reason": "r"})");
    EXPECT_TRUE(both.pixelwise);
    EXPECT_TRUE(both.statistical);
    EXPECT_EQ(both.max_mean_abs, 0.1);
    EXPECT_EQ(both.max_frac_over_1_255, 1);
    EXPECT_EQ(both.max_mean_difference, 0);
    EXPECT_EQ(both.max_std_ratio_error, 2);
}

TEST(CaseThresholds, HalfAPairIsRefusedNamingTheMissingKey) {
    const std::string at = "case.json: /thresholds/native_vs_povray/";
    EXPECT_EQ(refused(R"({"max_mean_difference": 0.005, "reason": "r"})"),
              at + "max_std_ratio_error: missing: max_mean_difference and max_std_ratio_error "
                   "are given together");
    EXPECT_EQ(refused(R"({"max_std_ratio_error": 0.05, "max_mean_abs": 1, "max_frac_over_1_255": 1,
                          "reason": "r"})"),
              at + "max_mean_difference: missing: max_mean_difference and max_std_ratio_error "
                   "are given together");
    EXPECT_EQ(refused(R"({"max_mean_abs": 0.001, "reason": "r"})"),
              at + "max_frac_over_1_255: missing: max_mean_abs and max_frac_over_1_255 are given "
                   "together");
    EXPECT_EQ(refused(R"({"max_frac_over_1_255": 0.001, "max_mean_difference": 0.005,
                          "max_std_ratio_error": 0.05, "reason": "r"})"),
              at + "max_mean_abs: missing: max_mean_abs and max_frac_over_1_255 are given "
                   "together");
}

TEST(CaseThresholds, NoPairBadValuesUnknownKeysAndNoReasonAreRefused) {
    const std::string at = "case.json: /thresholds/native_vs_povray";
    EXPECT_EQ(refused(R"({"reason": "r"})"),
              at + ": expected max_mean_abs and max_frac_over_1_255 (pixel-wise), "
                   "max_mean_difference and max_std_ratio_error (statistical), or both pairs");
    for (const char* key : {"max_mean_difference", "max_std_ratio_error"})
        for (const char* value : {"-0.001", "\"0.1\"", "null", "[0.1]", "true"}) {
            nlohmann::json j = {
                {"max_mean_difference", 0.005}, {"max_std_ratio_error", 0.05}, {"reason", "r"}};
            j[key] = nlohmann::json::parse(value);
            EXPECT_EQ(refused(j.dump()), at + "/" + key + ": expected a number >= 0")
                << key << " " << value;
        }
    EXPECT_EQ(refused(R"({"max_mean_difference": 0.005, "max_std_ratio_error": 0.05,
                          "max_std_ratio": 0.05, "reason": "r"})"),
              at + "/max_std_ratio: unknown key (expected max_mean_abs, max_frac_over_1_255, "
                   "max_mean_difference, max_std_ratio_error, reason)");
    EXPECT_EQ(refused(R"({"max_mean_difference": 0.005, "max_std_ratio_error": 0.05})"),
              at + "/reason: every threshold needs a reason");
    EXPECT_EQ(refused("[0.005, 0.05]"), at + ": expected an object");
}

// Through case.json: every comparison may use either pair, and the file names the pointer.
TEST(CaseThresholds, AnyComparisonOfACaseMayBeStatistical) {
    const std::string stats =
        R"({"max_mean_difference": 0.004, "max_std_ratio_error": 0.03, "reason": "crand"})";
    const CaseSpec c = parse_case(
        R"({"reference": {"file": "reference.exr", "colorspace": "lin_rec709"},
            "handwritten_pov": "crand.pov",
            "thresholds": {"native_vs_povray": )" +
            stats + R"(, "native_vs_handwritten": )" + stats +
            R"(, "native_vs_reference": {"max_mean_abs": 0, "max_frac_over_1_255": 0,
                                         "reason": "deterministic natively"}}})",
        "case.json", "/suite/finish_crand");
    EXPECT_TRUE(c.vs_povray.statistical && !c.vs_povray.pixelwise);
    EXPECT_EQ(c.vs_povray.max_mean_difference, 0.004);
    EXPECT_TRUE(c.vs_handwritten.statistical && !c.vs_handwritten.pixelwise);
    EXPECT_EQ(c.vs_handwritten.max_std_ratio_error, 0.03);
    EXPECT_TRUE(c.vs_reference.pixelwise && !c.vs_reference.statistical);
    EXPECT_EQ(input_error([] {
                  parse_case(R"({"reference": {"file": "r.exr", "colorspace": "lin_rec709"},
                      "thresholds": {"native_vs_povray": {"max_mean_difference": 0.004,
                                                          "reason": "r"},
                      "native_vs_reference": {"max_mean_abs": 0, "max_frac_over_1_255": 0,
                                              "reason": "r"}}})",
                             "case.json", "/suite/x");
              }),
              "case.json: /thresholds/native_vs_povray/max_std_ratio_error: missing: "
              "max_mean_difference and max_std_ratio_error are given together");
}

}  // namespace
}  // namespace specula
