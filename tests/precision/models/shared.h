// SPDX-License-Identifier: Apache-2.0
// The conditioning arithmetic several plugins' models share (tests/precision/models.h): how far
// a function moves when its input is rounded, the highlight's c^ns, Fresnel's W, a light's
// attenuation and the spot factors. Error bounds are in units of FLT_EPSILON (1.19e-7) times
// the case's scale; each is the measured maximum over the default run, rounded up, in the form
// the formula's conditioning explains (an exponent multiplies the relative error of its base).
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "precision/models.h"

namespace specula::props {

inline constexpr double kEps = 1.1920928955078125e-7;  // FLT_EPSILON

inline glm::dvec3 dv(const glm::vec3& v) {
    return {double(v.x), double(v.y), double(v.z)};
}

inline double nl(const TermCase& c) {
    return glm::dot(c.d.N, c.ld.L);
}

// How far f moves when its input x moves by up to dx: the conditioning that turns a float
// rounding of x into an error of f (and a small turn of the geometry into a change of f).
// Exact for a monotone f (the ends are sampled): c^ns and the spot factors are.
template <class F>
double sensitivity(F f, double x, double dx) {
    const double at = f(x);
    double most = 0;
    for (double k : {-1.0, -0.5, -0.25, 0.25, 0.5, 1.0})
        most = std::max(most, std::abs(f(x + k * dx) - at));
    return most;
}

/// The cosine's float error: a few roundings of unit-vector dot products.
inline constexpr double kCosineUlps = 8;

/// The float error of a highlight c^ns whose cosine is good to `cosine_ulps`.
double highlight_error(const TermCase& c, double cosine, double cosine_ulps);
/// The highlight's change when its cosine moves by dc; -1 next to the renderer's N.L gate.
double highlight_continuity(const TermCase& c, double cosine, double dc, double delta);
/// A highlight term's bound (ks Il, times max(1, C) with metallic), without its
/// cosine-specific error and continuity; highlight_bound with ks times `albedo`, the scale of
/// POV-Ray's albedo keyword.
TermModel highlight_model();
glm::dvec3 highlight_bound(const TermCase& c, double albedo);
/// The float error of the albedo scale, in eps of the result.
inline double albedo_error(const TermCase& c) {
    return c.params.flag("albedo") ? 8.0 : 0.0;
}
/// POV-Ray's empirical Fresnel curve of the metallic tint, in double, at N.L = nl.
double metallic_fresnel(double nl);
/// The metallic tint's float error and its change when its cosine (N.L for a highlight, N.V for
/// a reflection) moves by `d`, in units of the tinted result's scale: metallic |C - 1| /
/// max(1, C) times F's change, plus its roundings. 0 without metallic.
double metallic_error(const TermCase& c, double cosine);
double metallic_change(const TermCase& c, double cosine, double d);

/// How far Fresnel's W moves from W(x) when the cosine moves by up to dx.
double fresnel_change(const TermCase& c, double x, double dx);

/// A positional light's colour times its attenuation's maximum.
glm::dvec3 attenuated_colour(const LightCase& c);
/// The attenuation's relative change per relative change of the distance.
double attenuation_slope(const LightCase& c);
/// A point light's model: colour x attenuation, good to (16 + 4 fade_power) eps.
LightModel point_light_model();

/// The cosine between the spot axis and the direction from the light to the point.
double spot_cosine(const LightCase& c);
double cos_deg(double degrees);

/// The float error of the spot cosine: L and the axis each rounded.
inline constexpr double kSpotCosineUlps = 16;

// Both spotlights: a point light's bound, plus twice the change of the spot factor `K` (POV-Ray's
// or Warn's) when its cosine moves by float's error.
template <double (*K)(const LightCase&, double)>
LightModel spot_model() {
    return {.max_il = attenuated_colour,
            .error_ulps =
                [](const LightCase& c) {
                    return 64 + 4 * c.number("fade_power") +
                           2 *
                               sensitivity([&](double x) { return K(c, x); }, spot_cosine(c),
                                           kSpotCosineUlps * kEps) /
                               kEps;
                },
            .error_text =
                "(64 + 4 fade_power) eps + 2x the spot factor's change when its cosine "
                "moves by 16 eps, x colour x max attenuation",
            .continuity =
                [](const LightCase& c, double delta) {
                    return std::min(2.0, 2 * attenuation_slope(c) * delta +
                                             2 * sensitivity([&](double x) { return K(c, x); },
                                                             spot_cosine(c), 1.5 * delta));
                }};
}

}  // namespace specula::props
