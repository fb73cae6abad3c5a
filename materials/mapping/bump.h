// SPDX-License-Identifier: Apache-2.0
// Bump mapping: a pattern that perturbs the shading normal (docs/architecture.md). Two methods, each a
// small pure function here so that it is tested on its own:
// - Blinn's: the surface displaced by a height b(u, v) along its normal, P' = P + b n, whose
//   normal is N' = P_u x P_v + b_v (P_u x n) + b_u (n x P_v) (exact to first order in b: the
//   derivatives of n are dropped), with b_u, b_v by central differences;
// - POV-Ray's, which the export matches: `bump_map` (three texels and a fixed frame, docs/povray-semantics.md
//   10.2) for raster maps, the dedicated perturbations of bumps, dents, wrinkles, ripples and
//   waves (the patterns' PovNormalForm, docs/povray-semantics.md 10.3), and the slope method of
//   its other normal patterns (four tetrahedral samples, `accuracy`, `slope_map`,
//   docs/povray-semantics.md 10.4) for procedural ones.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "materials/mapping/pattern.h"

namespace specula {

enum class BumpMethod {
    Blinn,   // Blinn's perturbation, by finite differences of b(u, v): the native default
    PovRay,  // POV-Ray's bump_map / slope method, what the export matches
};

inline const char* to_string(BumpMethod m) {
    return m == BumpMethod::Blinn ? "blinn" : "povray";
}

/// An entry of POV-Ray's slope_map: at pattern value `value`, the height and its slope.
struct SlopeEntry {
    double value = 0, height = 0, slope = 0;
};

struct BumpDesc;

/// An entry of POV-Ray's normal_map: at pattern value `value` (a list pattern's: its index), a
/// normal of its own.
struct NormalEntry {
    double value = 0;
    std::shared_ptr<const BumpDesc> normal;
};

/// A material's normal perturbation: the height pattern (its point placed and mapped as any
/// binding's; an image's height is the greyscale 0.297 R + 0.589 G + 0.114 B of its raw texels,
/// other patterns' their value, unmapped), its amplitude and the method.
struct BumpDesc {
    PatternBinding height;  // map empty: the value (or greyscale) is the height
    double size = 0.5;      // POV-Ray's bump_size A: b = A * height
    BumpMethod method = BumpMethod::Blinn;
    /// Blinn: the finite-difference step in (u, v) (uv mapping) or along dP/du, dP/dv scaled to
    /// that step (solid). POV-Ray's slope method: its `accuracy`, in pattern space.
    double step = 0.02;
    /// POV-Ray's slope_map, for the slope method: the pattern value mapped to a height before
    /// the slope is taken (povray_slope_map_height). Empty: the value is the height.
    std::vector<SlopeEntry> slope_map;
    /// POV-Ray's normal_map (method PovRay): the height pattern's value picks one or two
    /// entries, whose perturbed normals blend in the pattern's frame (docs/povray-semantics.md
    /// 11.9); size, step and slope_map are then unused. Empty: the height perturbs.
    std::vector<NormalEntry> normal_map;
};
using BumpPtr = std::shared_ptr<const BumpDesc>;

/// POV-Ray's greyscale (docs/povray-semantics.md 2.3), the height of a colour texel.
inline double bump_greyscale(const glm::dvec3& c) {
    return 0.297 * c.x + 0.589 * c.y + 0.114 * c.z;
}

/// Whether two height samples are the same height: equal up to the rounding of the filter that
/// produced them (bilinear and bicubic weights sum to 1 only to a few ulps, so a constant map
/// gives values a few ulps apart). A flat map must leave the normal exactly as it is.
inline bool same_height(double a, double b) {
    return std::abs(a - b) <=
           16 * std::numeric_limits<double>::epsilon() * std::max(std::abs(a), std::abs(b));
}

/// Blinn's perturbed normal, unnormalised: the normal of P + b n with unit n, oriented to
/// the side of n, from the tangents P_u, P_v and the height's derivatives b_u, b_v. A zero
/// (b_u, b_v) returns P_u x P_v itself, oriented.
inline glm::dvec3 blinn_bump_normal(const glm::dvec3& pu, const glm::dvec3& pv, const glm::dvec3& n,
                                    double bu, double bv) {
    const glm::dvec3 N = glm::cross(pu, pv);
    const glm::dvec3 Np = N + bv * glm::cross(pu, n) + bu * glm::cross(n, pv);
    // P_u x P_v may point away from n (a back face turned to the viewer): the displaced
    // surface's normal is then on the other side too, so both turn together.
    return glm::dot(N, n) < 0.0 ? -Np : Np;
}

/// A central difference (f(+h) - f(-h)) / 2h.
template <class F>
double central_difference(F f, double h) {
    return (f(h) - f(-h)) / (2.0 * h);
}

/// POV-Ray's bump_map (docs/povray-semantics.md 10.2), in POV-Ray's axes: the unit pattern-space normal `n`
/// perturbed by the greyscales g1 at the point, g2 one texel left and one row down, g3 one
/// texel right and one row down, with amplitude A. The triangle (0, A g1, 0), (-1, A g2, 1),
/// (1, A g3, 1) gives a normal b in a frame whose Y' is n and X' is n x (0, 1, 0) (+x where
/// that vanishes); the result b_x X' + b_y Y' - b_z Z' is unnormalised.
inline glm::dvec3 povray_bump_map_normal(const glm::dvec3& n, double g1, double g2, double g3,
                                         double A) {
    // POV-Ray's EPSILON, its test for a normal along the y axis.
    constexpr double kAlongY = 1e-10;
    const glm::dvec3 p1(0, A * g1, 0), p2(-1, A * g2, 1), p3(1, A * g3, 1);
    const glm::dvec3 b = glm::normalize(glm::cross(p3 - p2, p1 - p2));
    glm::dvec3 y = n;
    glm::dvec3 x = glm::cross(n, glm::dvec3(0, 1, 0));
    double len = glm::length(x);
    if (len < kAlongY) {
        y = std::abs(n.y - 1.0) < kAlongY ? glm::dvec3(0, 1, 0) : glm::dvec3(0, -1, 0);
        x = glm::dvec3(1, 0, 0);
        len = 1.0;
    }
    x /= len;
    const glm::dvec3 z = glm::normalize(glm::cross(x, y));
    return b.x * x + b.y * y - b.z * z;
}

/// The four directions of POV-Ray's slope method (docs/povray-semantics.md 10.4), in its axes: a regular
/// tetrahedron's vertices, one on +y, the others 1/3 below the centre.
inline const glm::dvec3* slope_directions() {
    static const double r2 = std::sqrt(2.0), r6 = std::sqrt(6.0);
    static const glm::dvec3 v[4] = {{2 * r2 / 3, -1.0 / 3, 0},
                                    {-r2 / 3, -1.0 / 3, r6 / 3},
                                    {-r2 / 3, -1.0 / 3, -r6 / 3},
                                    {0, 1, 0}};
    return v;
}

/// POV-Ray's slope_map (its Do_Slope_Map): the entries around v as POV-Ray's Search_Blend_Map
/// finds them (the last entry at or above its value, else the first at or below its own, else
/// the first entry above v and the one before it, an exact match alone); one entry gives its
/// height, two a cubic Hermite from the first's (height, slope) to the second's over the unit
/// interval of t = (v - v0) / (v1 - v0). The map is not empty.
inline double povray_slope_map_height(const std::vector<SlopeEntry>& map, double v) {
    std::size_t c = 0, p = 0;
    if (v >= map.back().value) {
        c = p = map.size() - 1;
    } else {
        while (v > map[c].value)
            p = c++;
    }
    if (v == map[c].value) p = c;
    if (p == c) return map[c].height;
    const SlopeEntry &a = map[p], &b = map[c];
    const double t = (v - a.value) / (b.value - a.value);
    const double t2 = t * t, t3 = t2 * t;
    // The Hermite basis gathered by powers of t, in POV-Ray's order of evaluation.
    double h = t3 * (a.slope + b.slope + 2.0 * (a.height - b.height));
    h += -t2 * (2.0 * a.slope + b.slope + 3.0 * (a.height - b.height));
    h += t * a.slope + a.height;
    return h;
}

/// POV-Ray's slope method in its axes: `n` plus the sum of the four samples' values v_k (taken
/// at q + accuracy * dir_k) times A * (-5) * (0.02 / accuracy) along dir_k; unnormalised.
inline glm::dvec3 povray_slope_normal(const glm::dvec3& n, const double values[4], double A,
                                      double accuracy) {
    // POV-Ray's fudge factor: -5 at its default accuracy 0.02, scaled inversely with it.
    const double amount = A * -5.0 * (0.02 / accuracy);
    glm::dvec3 out = n;
    const glm::dvec3* dir = slope_directions();
    for (int k = 0; k < 4; ++k)
        out += values[k] * amount * dir[k];
    return out;
}

/// The mirror direction about a perturbed normal N, as POV-Ray's ComputeReflection (docs/povray-semantics.md
/// 5): where it would go below the true surface (against `raw`, the unperturbed normal turned
/// to the viewer), it is reflected about `raw` instead when it also lies below N, else reflected
/// back over the surface about `raw`. Normalised.
inline glm::dvec3 bumped_reflection(const glm::dvec3& d, const glm::dvec3& N,
                                    const glm::dvec3& raw) {
    glm::dvec3 r = d - 2.0 * glm::dot(d, N) * N;
    const double below = glm::dot(r, raw);
    if (below < 0.0) {
        if (glm::dot(r, N) < 0.0)
            r = d - 2.0 * glm::dot(d, raw) * raw;
        else
            r -= 2.0 * below * raw;
    }
    return glm::normalize(r);
}

}  // namespace specula
