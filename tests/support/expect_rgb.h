// SPDX-License-Identifier: Apache-2.0
// A shaded colour against a value worked by hand: relative per channel, in units of
// FLT_EPSILON (the float roundings between the inputs and the result, counted at each use).
#pragma once

#include <cfloat>
#include <cmath>

#include <gtest/gtest.h>
#include <glm/vec3.hpp>

namespace specula::testing {

inline void expect_rgb(const glm::vec3& got, const glm::dvec3& want, double ulps) {
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(got[i], want[i], ulps * FLT_EPSILON * std::abs(want[i]))
            << "channel " << i << " got " << got[i] << " want " << want[i];
}

}  // namespace specula::testing
