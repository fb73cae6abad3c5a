// SPDX-License-Identifier: Apache-2.0
#include "precision/models/shared.h"

#include "materials/model/fresnel.h"

namespace specula::props {
namespace {

// The highlight's c^ns, clamped as the term clamps c.
double highlight_of(double c, double ns) {
    c = std::min(c, 1.0);
    return c > 0 ? std::pow(c, ns) : 0.0;
}

double fresnel_of(const TermCase& c, double cosine) {
    const double eta = c.d.eta;
    return c.params.flag("schlick") ? fresnel_schlick(cosine, eta)
                                    : fresnel_dielectric(cosine, eta);
}

}  // namespace

double highlight_error(const TermCase& c, double cosine, double cosine_ulps) {
    const double ns = c.number("ns");
    return 16 +
           sensitivity([&](double x) { return highlight_of(x, ns); }, cosine, cosine_ulps * kEps) /
               kEps;
}

// The renderer's gate N.L > 1e-10 is a step of the model (POV-Ray's), as is c^0 at c = 0.
double highlight_continuity(const TermCase& c, double cosine, double dc, double delta) {
    if (std::abs(nl(c) - 1e-10) <= 3 * delta) return -1;
    const double ns = c.number("ns");
    return sensitivity([&](double x) { return highlight_of(x, ns); }, cosine, dc);
}

// How far W moves from W(x) when the cosine moves by up to dx. W is not monotone, so
// sensitivity's samples can miss its extreme: it is quasi-convex in the cosine, with one
// minimum (Brewster's dip to about 1/2 for eta << 1, as narrow as eta^3 / 2 rad just inside
// the critical angle; the dip at c ~ 1/g for a large eta) and flat at 1 under total internal
// reflection. Its extremes over an interval are then the ends and the minimum, which a ternary
// search finds where W is strictly quasi-convex (from the critical cosine on).
double fresnel_change(const TermCase& c, double x, double dx) {
    const auto W = [&](double t) { return fresnel_of(c, t); };
    const double at = W(x);
    const double eta = c.d.eta;
    const double critical = eta < 1 ? std::sqrt((1 - eta) * (1 + eta)) : 0.0;
    double lo = std::clamp(x - dx, 0.0, 1.0), hi = std::clamp(x + dx, 0.0, 1.0);
    double most = std::max(std::abs(W(lo) - at), std::abs(W(hi) - at));
    lo = std::max(lo, critical);
    for (int i = 0; i < 100 && lo < hi; ++i) {  // (2/3)^100 of the interval
        const double a = lo + (hi - lo) / 3, b = hi - (hi - lo) / 3;
        const double wa = W(a), wb = W(b);
        most = std::max({most, std::abs(wa - at), std::abs(wb - at)});
        if (wa < wb)
            hi = b;
        else
            lo = a;
    }
    return most;
}

glm::dvec3 highlight_bound(const TermCase& c, double albedo) {
    if (!c.ld.highlights) return glm::dvec3(0);
    const glm::dvec3 tint =
        c.number("metallic") > 0 ? glm::max(glm::dvec3(1), c.d.base) : glm::dvec3(1);
    return c.number("ks") * albedo * c.ld.Il * tint;
}

TermModel highlight_model() {
    return {.direct = [](const TermCase& c) { return highlight_bound(c, 1.0); },
            .error_text =
                "16 eps + the change of c^ns when c moves by 8 eps (ns eps near c = 1 "
                "for ns >= 1, (8 eps)^ns near c = 0 for ns < 1), x ks Il; with "
                "metallic, + 16 eps + metallic |C - 1| x F's change when N.L moves by "
                "8 eps, x max(1, C); with albedo, + 8 eps, x ks' Il"};
}

double metallic_fresnel(double nl) {
    const double x = std::acos(std::clamp(nl, -1.0, 1.0)) / (std::acos(-1.0) / 2);
    return std::clamp(0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903, 0.0, 1.0);
}

namespace {

// metallic |C - 1| / max(1, C), the largest over the channels: how much of the scale the
// tint's Fresnel factor moves.
double metallic_weight(const TermCase& c) {
    double w = 0;
    for (int i = 0; i < 3; ++i)
        w = std::max(w, std::abs(c.d.base[i] - 1) / std::max(1.0, c.d.base[i]));
    return c.number("metallic") * w;
}

}  // namespace

double metallic_error(const TermCase& c, double cosine) {
    if (c.number("metallic") == 0) return 0;
    return 16 +
           metallic_weight(c) * sensitivity(metallic_fresnel, cosine, kCosineUlps * kEps) / kEps;
}

double metallic_change(const TermCase& c, double cosine, double d) {
    if (c.number("metallic") == 0) return 0;
    return metallic_weight(c) * sensitivity(metallic_fresnel, cosine, d);
}

glm::dvec3 attenuated_colour(const LightCase& c) {
    const bool fade = c.number("fade_distance") > 1e-10 && c.number("fade_power") > 0;
    const double a0 = c.number("atten_a0"), a1 = c.number("atten_a1"), a2 = c.number("atten_a2");
    const bool poly = a0 != 1 || a1 != 0 || a2 != 0;
    const double k = (fade ? 2.0 : 1.0) * (poly ? std::min(1e6, a0 > 0 ? 1 / a0 : 1e6) : 1.0);
    return c.params.vec("color") * k;
}

// The attenuation's relative change when the distance changes by a relative delta: the fade
// term moves by fade_power delta, the polynomial by at most 2 delta.
double attenuation_slope(const LightCase& c) {
    return c.number("fade_power") + 2;
}

LightModel point_light_model() {
    return {
        .max_il = attenuated_colour,
        .error_ulps = [](const LightCase& c) { return 16 + 4 * c.number("fade_power"); },
        .error_text = "(16 + 4 fade_power) eps x colour x max attenuation",
        .continuity = [](const LightCase& c,
                         double delta) { return std::min(2.0, 2 * attenuation_slope(c) * delta); }};
}

double spot_cosine(const LightCase& c) {
    const glm::dvec3 axis = glm::normalize(c.params.vec("point_at") - c.params.vec("position"));
    return glm::dot(glm::normalize(c.Pd - c.params.vec("position")), axis);
}

double cos_deg(double d) {
    return std::cos(d * std::acos(-1.0) / 180);
}

}  // namespace specula::props
