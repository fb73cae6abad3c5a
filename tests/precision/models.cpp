// SPDX-License-Identifier: Apache-2.0
// The declared bounds of every built-in term, light and medium (tests/precision/models.h).
// Error bounds are in units of FLT_EPSILON (1.19e-7) times the case's scale; each is the
// measured maximum over the default run, rounded up, in the form the formula's conditioning
// explains (an exponent multiplies the relative error of its base). README "Robustness" and
// docs/precision.md state the same numbers.
#include "precision/models.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "materials/model/fresnel.h"
#include "materials/model/spot_falloff.h"

namespace specula::props {
namespace {

constexpr double kEps = 1.1920928955078125e-7;  // FLT_EPSILON

glm::dvec3 dv(const glm::vec3& v) {
    return {double(v.x), double(v.y), double(v.z)};
}

double nl(const TermCase& c) {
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

// The highlight's c^ns, clamped as the term clamps c.
double highlight_of(double c, double ns) {
    c = std::min(c, 1.0);
    return c > 0 ? std::pow(c, ns) : 0.0;
}

double phong_cosine(const TermCase& c) {
    const glm::dvec3 R = 2.0 * nl(c) * c.d.N - c.ld.L;
    return glm::dot(c.d.V, R);
}

// Blinn's cosine and how ill-conditioned its halfway vector is (1 / |L + V|).
double blinn_cosine(const TermCase& c, double& inv_len) {
    const glm::dvec3 h = c.ld.L + c.d.V;
    const double len = glm::length(h);
    inv_len = len > 0 ? 1 / len : 1e30;
    return len > 0 ? glm::dot(c.d.N, h) / len : 0.0;
}

// The cosine's float error: a few roundings of unit-vector dot products.
constexpr double kCosineUlps = 8;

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

double fresnel_of(const TermCase& c, double cosine) {
    const double eta = c.d.eta;
    return c.params.flag("schlick") ? fresnel_schlick(cosine, eta)
                                    : fresnel_dielectric(cosine, eta);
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

const TermModel kHighlight{
    .direct =
        [](const TermCase& c) {
            return c.ld.highlights ? c.number("ks") * c.ld.Il : glm::dvec3(0);
        },
    .error_text =
        "16 eps + the change of c^ns when c moves by 8 eps (ns eps near c = 1 for "
        "ns >= 1, (8 eps)^ns near c = 0 for ns < 1), x ks Il",
};

}  // namespace

const std::map<std::string, TermModel>& term_models() {
    static const std::map<std::string, TermModel> m = [] {
        std::map<std::string, TermModel> t;
        t["ambient"] = {.ambient =
                            [](const TermCase& c) {
                                return c.number("ka") * double(c.d.opacity) * dv(c.Ia) * c.d.base;
                            },
                        .error_ulps = [](const TermCase&) { return 4.0; },
                        .error_text = "4 eps x ka Ia C",
                        .continuity = [](const TermCase&, double) { return 0.0; }};
        t["lambert"] = {.direct =
                            [](const TermCase& c) {
                                return c.number("kd") * double(c.d.opacity) * c.d.base * c.ld.Il;
                            },
                        .error_ulps = [](const TermCase&) { return 8.0; },
                        .error_text = "8 eps x kd C Il",
                        // N.L moves by at most 2 delta when N and L each turn by delta.
                        .continuity = [](const TermCase&, double delta) { return 2 * delta; }};
        TermModel phong = kHighlight;
        phong.error_ulps = [](const TermCase& c) {
            return highlight_error(c, phong_cosine(c), kCosineUlps);
        };
        phong.continuity = [](const TermCase& c, double delta) {
            return highlight_continuity(c, phong_cosine(c), 8 * delta, delta);
        };
        t["phong"] = phong;
        TermModel blinn = kHighlight;
        blinn.error_ulps = [](const TermCase& c) {
            double inv = 0;
            const double cosine = blinn_cosine(c, inv);
            return highlight_error(c, cosine, kCosineUlps * (1 + inv));
        };
        blinn.continuity = [](const TermCase& c, double delta) {
            double inv = 0;
            const double cosine = blinn_cosine(c, inv);
            if (inv > 100) return -1.0;  // L = -V: no halfway vector, N.H jumps
            return highlight_continuity(c, cosine, delta + 8 * delta * inv, delta);
        };
        t["blinn_phong"] = blinn;
        t["mirror"] = {
            .reflect = [](const TermCase& c) { return c.params.vec("kr"); },
            // W is evaluated in double in both precisions; only N.V is float, so the error is
            // W's change under that cosine's rounding (large at the critical angle, a square
            // root, and at grazing incidence as eta -> 1).
            .error_ulps =
                [](const TermCase& c) {
                    if (!c.params.flag("fresnel")) return 1.0;
                    const double cosine = glm::dot(c.d.N, c.d.V);
                    return 4 + fresnel_change(c, cosine, 4 * kEps) / kEps;
                },
            .error_text =
                "eps x kr without Fresnel; with it 4 eps + W's change when N.V moves "
                "by 4 eps, x kr",
            .continuity =
                [](const TermCase& c, double delta) {
                    if (!c.params.flag("fresnel")) return 0.0;
                    const double cosine = glm::dot(c.d.N, c.d.V);
                    return fresnel_change(c, cosine, 2 * delta);
                }};
        t["transparent"] = {.error_ulps = [](const TermCase&) { return 4.0; },
                            .error_text = "4 eps (opacity and transmission)",
                            .continuity = [](const TermCase&, double) { return 0.0; }};
        return t;
    }();
    return m;
}

namespace {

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

// The cosine between the spot axis and the direction from the light to the point.
double spot_cosine(const LightCase& c) {
    const glm::dvec3 axis = glm::normalize(c.params.vec("point_at") - c.params.vec("position"));
    return glm::dot(glm::normalize(c.Pd - c.params.vec("position")), axis);
}

double cos_deg(double d) {
    return std::cos(d * std::acos(-1.0) / 180);
}

double pov_k(const LightCase& c, double x) {
    return pov_spot_factor(x, cos_deg(c.number("radius")), cos_deg(c.number("falloff")),
                           c.number("tightness"));
}
double warn_k(const LightCase& c, double x) {
    return warn_spot_factor(x, cos_deg(c.number("cutoff")), c.number("exponent"));
}

// The float error of the spot cosine: L and the axis each rounded.
constexpr double kSpotCosineUlps = 16;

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

}  // namespace

const std::map<std::string, LightModel>& light_models() {
    static const std::map<std::string, LightModel> m = [] {
        std::map<std::string, LightModel> t;
        const LightModel point{
            .max_il = attenuated_colour,
            .error_ulps = [](const LightCase& c) { return 16 + 4 * c.number("fade_power"); },
            .error_text = "(16 + 4 fade_power) eps x colour x max attenuation",
            .continuity =
                [](const LightCase& c, double delta) {
                    return std::min(2.0, 2 * attenuation_slope(c) * delta);
                }};
        t["point"] = point;
        t["area"] = point;  // illuminated from the centre; the samples only shadow
        t["directional"] = {.max_il = [](const LightCase& c) { return c.params.vec("color"); },
                            .error_ulps = [](const LightCase&) { return 1.0; },
                            .error_text = "eps x colour",
                            .continuity = [](const LightCase&, double) { return 0.0; }};
        t["spot"] = spot_model<pov_k>();
        t["warn_spot"] = spot_model<warn_k>();
        return t;
    }();
    return m;
}

const std::map<std::string, FogModel>& fog_models() {
    static const std::map<std::string, FogModel> m = {
        {"fog",
         {.error_ulps = [](const FogCase&) { return 4.0; },
          .error_text = "4 eps x max(1, fog colour)"}},
        {"ground_fog",
         {.error_ulps = [](const FogCase&) { return 4.0; },
          .error_text = "4 eps x max(1, fog colour)"}},
    };
    return m;
}

}  // namespace specula::props
