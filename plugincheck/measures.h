// SPDX-License-Identifier: Apache-2.0
// The measures of a result the checks compare: finiteness, the smallest and largest channel
// and the largest magnitude of a colour or vector. Shared by the plugin checks and Specula's
// property tests (tests/precision).
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/vec3.hpp>

namespace specula::props {

inline bool finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
inline double max3(const glm::dvec3& v) {
    return std::max(v.x, std::max(v.y, v.z));
}
inline double min3(const glm::dvec3& v) {
    return std::min(v.x, std::min(v.y, v.z));
}
inline double max_abs(const glm::dvec3& v) {
    return max3(glm::abs(v));
}

}  // namespace specula::props
