// SPDX-License-Identifier: Apache-2.0
// POV-Ray's metallic tint, shared by its highlights and its reflection (docs/povray-semantics.md
// 2.2 and 5).
#pragma once

#include <algorithm>
#include <cmath>

#include "materials/model/shading.h"

namespace specula {

/// The factor 1 + metallic (1 - F) (C - 1) by which POV-Ray's metallic moves a highlight or a
/// reflection towards the surface colour C. F is an empirical Fresnel curve of the angle whose
/// cosine is `cosine` (N.L for a highlight, N.V for a reflection): F = 0.014567225 /
/// (x - 1.12)^2 - 0.011612903, clamped to [0, 1], with x = acos(cosine) / (pi / 2). F is about 0
/// at normal incidence (the full surface colour) and reaches 1 at grazing incidence (none of it).
template <class T>
Vec3T<T> metallic_tint(T cosine, T metallic, const Vec3T<T>& C) {
    const T x = std::abs(std::acos(std::clamp(cosine, T(-1), T(1)))) / T(1.5707963267948966);
    const T d = x - T(1.12);
    const T F = std::clamp(T(0.014567225) / (d * d) - T(0.011612903), T(0), T(1));
    return Vec3T<T>(T(1)) + (metallic * (T(1) - F)) * (C - Vec3T<T>(T(1)));
}

}  // namespace specula
