// SPDX-License-Identifier: Apache-2.0
// validate_params: defaults, every range kind, non-finite and mistyped values, unknown names,
// and the exact wording of the messages that the JSON loader and the builder both print.
#include "materials/params/params.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "imaging/error.h"

namespace specula {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One spec of each range kind, plus the non-number types.
ParamSchema schema() {
    ParamSpec n_integer;
    n_integer.name = "count";
    n_integer.type = ParamType::Integer;
    n_integer.default_value = 2.0;
    n_integer.min = 1;
    n_integer.max = 8;
    return {number("ns", 40, 0, kInf, "at least zero"),
            positive("rough", 0.05, "strictly positive"),
            number("mix", 0.5, 0, 1, "closed interval"),
            color("tint", {1, 0.5, 0}, "a colour"),
            vector("axis", {0, 1, 0}, "a direction", true),
            vector("offset", {0, 0, 0}, "may be zero"),
            flag("on", true, "a flag"),
            n_integer};
}

// The message of the InputError that validate_params throws, or "" when it accepts.
std::string error_of(const ParamSchema& s, const std::map<std::string, ParamValue>& given,
                     const std::string& prefix) {
    try {
        validate_params(s, given, prefix);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
std::string error_of(const std::map<std::string, ParamValue>& given) {
    return error_of(schema(), given, "scene.json: /materials/red/phong/");
}

const std::string kPrefix = "scene.json: /materials/red/phong/";

TEST(ValidateParams, FillsEveryDefault) {
    const ParamSet p = validate_params(schema(), {}, "test: ");
    EXPECT_EQ(p.number("ns"), 40);
    EXPECT_EQ(p.number("rough"), 0.05);
    EXPECT_EQ(p.number("mix"), 0.5);
    EXPECT_EQ(p.vec("tint"), glm::dvec3(1, 0.5, 0));
    EXPECT_EQ(p.vec("axis"), glm::dvec3(0, 1, 0));
    EXPECT_EQ(p.vec("offset"), glm::dvec3(0, 0, 0));
    EXPECT_TRUE(p.flag("on"));
    EXPECT_EQ(p.number("count"), 2);
    EXPECT_EQ(p.values().size(), 8u);
}

TEST(ValidateParams, GivenValuesOverrideDefaults) {
    const ParamSet p = validate_params(schema(), {{"ns", 3.0}, {"on", false}}, "test: ");
    EXPECT_EQ(p.number("ns"), 3);
    EXPECT_FALSE(p.flag("on"));
    EXPECT_EQ(p.number("mix"), 0.5);  // untouched parameters keep their defaults
}

TEST(ValidateParams, ReadingAnUndeclaredNameIsAProgrammingError) {
    const ParamSet p = validate_params(schema(), {}, "test: ");
    EXPECT_THROW(p.number("nope"), std::logic_error);
}

TEST(ValidateParams, InclusiveMinimum) {
    EXPECT_EQ(error_of({{"ns", 0.0}}), "");  // the bound itself is allowed
    EXPECT_EQ(error_of({{"ns", -3.0}}), kPrefix + "ns: expected a number >= 0, got -3");
    EXPECT_EQ(error_of({{"ns", -1e-300}}), kPrefix + "ns: expected a number >= 0, got -1e-300");
}

TEST(ValidateParams, ExclusiveMinimum) {
    EXPECT_EQ(error_of({{"rough", 1e-15}}), "");
    // Below 1e-15 a non-zero number vanishes in float (params.h), so it is refused too.
    EXPECT_EQ(error_of({{"rough", 1e-300}}),
              kPrefix +
                  "rough: expected a number > 0, 0 or of magnitude >= 1e-15 (smaller vanishes in "
                  "float, and dividing by it overflows), got 1e-300");
    EXPECT_EQ(error_of({{"rough", 0.0}}), kPrefix + "rough: expected a number > 0, got 0");
    EXPECT_EQ(error_of({{"rough", -0.5}}), kPrefix + "rough: expected a number > 0, got -0.5");
}

TEST(ValidateParams, ClosedInterval) {
    EXPECT_EQ(error_of({{"mix", 0.0}}), "");
    EXPECT_EQ(error_of({{"mix", 1.0}}), "");
    EXPECT_EQ(error_of({{"mix", 1.5}}), kPrefix + "mix: expected a number in [0, 1], got 1.5");
    EXPECT_EQ(error_of({{"mix", -0.25}}), kPrefix + "mix: expected a number in [0, 1], got -0.25");
}

TEST(ValidateParams, IntegerMustBeWholeAndInRange) {
    EXPECT_EQ(error_of({{"count", 8.0}}), "");
    EXPECT_EQ(error_of({{"count", 2.5}}),
              kPrefix + "count: expected an integer in [1, 8], got 2.5");
    EXPECT_EQ(error_of({{"count", 9.0}}), kPrefix + "count: expected an integer in [1, 8], got 9");
}

TEST(ValidateParams, NaNAndInfinitiesAreRejectedEvenWithoutBounds) {
    // NaN fails every comparison, so a careless "d < min" test would let it through.
    EXPECT_EQ(error_of({{"ns", kNaN}}), kPrefix + "ns: expected a number >= 0, got NaN");
    EXPECT_EQ(error_of({{"ns", kInf}}), kPrefix + "ns: expected a number >= 0, got inf");
    EXPECT_EQ(error_of({{"rough", kNaN}}), kPrefix + "rough: expected a number > 0, got NaN");
    EXPECT_EQ(error_of({{"mix", -kInf}}), kPrefix + "mix: expected a number in [0, 1], got -inf");

    const ParamSchema unbounded{number("x", 0, -kInf, kInf, "any finite number")};
    EXPECT_EQ(error_of(unbounded, {{"x", kInf}}, "t: "), "t: x: expected a finite number, got inf");
    EXPECT_EQ(error_of(unbounded, {{"x", kNaN}}, "t: "), "t: x: expected a finite number, got NaN");
    EXPECT_EQ(error_of(unbounded, {{"x", -1e15}}, "t: "), "");
    EXPECT_EQ(error_of(unbounded, {{"x", -1e308}}, "t: "),
              "t: x: expected a finite number, within +-1e15, the range float rendering "
              "resolves, got -1e+308");
}

TEST(ValidateParams, NonFiniteComponentsOfColoursAndVectors) {
    EXPECT_EQ(error_of({{"tint", glm::dvec3(1, kNaN, 0)}}),
              kPrefix +
                  "tint: expected an RGB colour [r, g, b] of finite numbers >= 0, got "
                  "[1, NaN, 0]");
    EXPECT_EQ(error_of({{"offset", glm::dvec3(0, 0, kInf)}}),
              kPrefix + "offset: expected a vector [x, y, z] of finite numbers, got [0, 0, inf]");
}

TEST(ValidateParams, NegativeColourComponent) {
    EXPECT_EQ(error_of({{"tint", glm::dvec3(0.5, -0.1, 0)}}),
              kPrefix +
                  "tint: expected an RGB colour [r, g, b] of finite numbers >= 0, got "
                  "[0.5, -0.1, 0]");
}

TEST(ValidateParams, NonZeroVector) {
    EXPECT_EQ(error_of({{"offset", glm::dvec3(0, 0, 0)}}), "");
    EXPECT_EQ(error_of({{"axis", glm::dvec3(0, 0, 0)}}),
              kPrefix +
                  "axis: expected a non-zero vector [x, y, z] of finite numbers, got "
                  "[0, 0, 0]");
    // Negative components are fine for vectors (unlike colours).
    EXPECT_EQ(error_of({{"axis", glm::dvec3(0, -1, 0)}}), "");
}

TEST(ValidateParams, WrongTypeIsRejected) {
    EXPECT_EQ(error_of({{"ns", true}}), kPrefix + "ns: expected a number >= 0, got true");
    EXPECT_EQ(error_of({{"ns", glm::dvec3(1, 2, 3)}}),
              kPrefix + "ns: expected a number >= 0, got [1, 2, 3]");
    EXPECT_EQ(error_of({{"on", 1.0}}), kPrefix + "on: expected true or false, got 1");
    EXPECT_EQ(error_of({{"tint", true}}),
              kPrefix + "tint: expected an RGB colour [r, g, b] of finite numbers >= 0, got true");
}

// One number for a colour is its grey, as in POV-Ray; out of range, the message shows the
// number as given.
TEST(ValidateParams, ANumberForAColourIsItsGrey) {
    EXPECT_EQ(validate_params(schema(), {{"tint", 0.5}}, "test: ").vec("tint"), glm::dvec3(0.5));
    EXPECT_EQ(error_of({{"tint", -0.5}}),
              kPrefix +
                  "tint: expected an RGB colour [r, g, b] of finite numbers >= 0 or one number "
                  "for a grey, got -0.5");
}

TEST(ValidateParams, UnknownParameterListsTheKnownOnes) {
    EXPECT_EQ(error_of({{"nss", 3.0}}),
              kPrefix +
                  "nss: unknown parameter (known: ns, rough, mix, tint, axis, offset, on, "
                  "count)");
    EXPECT_EQ(error_of(ParamSchema{}, {{"x", 1.0}}, "t: "),
              "t: x: unknown parameter (known: none)");
}

TEST(ValidateParams, UnknownNameIsReportedBeforeBadValues) {
    // A typo is the likelier mistake, and its message is the more useful one.
    EXPECT_EQ(error_of({{"ns", -3.0}, {"zzz", 1.0}}).rfind(kPrefix + "zzz: unknown parameter", 0),
              0u);
}

TEST(ValidateParams, InvalidDefaultIsCaughtToo) {
    // A plugin that declares a default outside its own range must not slip through.
    const ParamSchema bad{number("k", -1, 0, 1, "bad default")};
    EXPECT_EQ(error_of(bad, {}, "t: "), "t: k: expected a number in [0, 1], got -1");
}

TEST(ParamSpecExpectation, MaximumOnlyAndExclusiveWithMaximum) {
    EXPECT_EQ(number("a", 0, -kInf, 5, "").expectation(), "a number <= 5");
    ParamSpec s = number("b", 0.5, 0, 1, "");
    s.min_exclusive = true;
    EXPECT_EQ(s.expectation(), "a number in (0, 1]");
    EXPECT_EQ(flag("f", true, "").expectation(), "true or false");
}

TEST(Describe, FormatsEachKind) {
    EXPECT_EQ(describe(ParamValue(-3.0)), "-3");
    EXPECT_EQ(describe(ParamValue(0.1)), "0.1");
    EXPECT_EQ(describe(ParamValue(false)), "false");
    EXPECT_EQ(describe(ParamValue(glm::dvec3(1, 0, 0.5))), "[1, 0, 0.5]");
    EXPECT_EQ(describe(ParamValue(kNaN)), "NaN");
}

}  // namespace
}  // namespace specula
