// SPDX-License-Identifier: Apache-2.0
// The two precisions the shading formulas run in (docs/architecture.md "Precision"): float on the hot
// path, double for the reference. Each formula is written once, as a template over the
// scalar type T, and instantiated for both; the float instantiation is the code the renderer
// always ran, operation for operation, so its results stay bit-identical.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace specula {

template <class T>
using Vec3T = glm::vec<3, T, glm::defaultp>;

/// A plugin's constant kept in both precisions: rounded once from the (double) parameter to
/// float for the hot path, and kept exact for the reference, so neither path converts per call.
/// `Of` is a scalar or a glm vector of double; at<T>() gives the copy of precision T.
template <class T>
using Scalar = T;

template <template <class> class Of>
struct Both {
    Of<float> f{};
    Of<double> d{};

    Both() = default;
    explicit Both(const Of<double>& v) : f(v), d(v) {}
    template <class T>
    const Of<T>& at() const {
        static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>);
        if constexpr (std::is_same_v<T, float>)
            return f;
        else
            return d;
    }
};

using BothScalar = Both<Scalar>;

/// |d|, also where the squares overflow (a float vector longer than 1.8e19): then d is
/// scaled by its largest component first. The ordinary case is glm::length itself, so the
/// hot path's result is unchanged and pays one comparison.
template <class T>
T robust_length(const Vec3T<T>& d) {
    const T l = glm::length(d);
    if (l <= std::numeric_limits<T>::max()) [[likely]]
        return l;
    const T m = std::max(std::abs(d.x), std::max(std::abs(d.y), std::abs(d.z)));
    return m * glm::length(d / m);
}
using BothVec3 = Both<Vec3T>;

}  // namespace specula
