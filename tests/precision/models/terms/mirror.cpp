// SPDX-License-Identifier: Apache-2.0
// The term mirror's model for the property tests (tests/precision/models.h): its reflected share,
// kr blended with kr_min by Fresnel's W or by (1 - N.V)^falloff, tinted by metallic.
#include "precision/models/shared.h"

namespace specula::props {
namespace {

double cosine(const TermCase& c) {
    return glm::dot(c.d.N, c.d.V);
}

glm::dvec3 minimum(const TermCase& c) {
    if (c.params.has("kr_min")) return c.params.vec("kr_min");
    return c.params.flag("fresnel") ? glm::dvec3(0) : c.params.vec("kr");
}

// The blend's weight without fresnel, as the term clamps its cosine.
double blend(double cos, double falloff) {
    return std::pow(1 - std::clamp(cos, 0.0, 1.0), falloff);
}

// How far the blend's weight (W with fresnel) moves when N.V moves by up to d.
double weight_change(const TermCase& c, double d) {
    if (c.params.flag("fresnel")) return fresnel_change(c, cosine(c), d);
    const double f = c.number("falloff");
    return sensitivity([&](double x) { return blend(x, f); }, cosine(c), d);
}

TermModel model() {
    return {.reflect =
                [](const TermCase& c) {
                    const glm::dvec3 most = glm::max(c.params.vec("kr"), minimum(c));
                    return c.number("metallic") > 0 ? most * glm::max(glm::dvec3(1), c.d.base)
                                                    : most;
                },
            // W is evaluated in double in both precisions; only N.V is float, so the error is the
            // weight's change under that cosine's rounding (large at the critical angle, a square
            // root, at grazing incidence as eta -> 1, and for a steep falloff), plus the tint's.
            .error_ulps =
                [](const TermCase& c) {
                    const bool plain = !c.params.has("kr_min") && c.number("falloff") == 1 &&
                                       c.number("metallic") == 0;
                    if (plain && !c.params.flag("fresnel")) return 1.0;
                    return 8 + weight_change(c, 4 * kEps) / kEps + metallic_error(c, cosine(c));
                },
            .error_text =
                "eps x kr for a constant mirror; otherwise 8 eps + the blend weight's (W's "
                "or (1 - N.V)^falloff's) change when N.V moves by 4 eps, + the metallic "
                "tint's, x max(kr, kr_min) (x max(1, C) with metallic)",
            .continuity =
                [](const TermCase& c, double delta) {
                    const bool constant = !c.params.flag("fresnel") && !c.params.has("kr_min") &&
                                          c.number("metallic") == 0;
                    if (constant) return 0.0;
                    return weight_change(c, 2 * delta) + metallic_change(c, cosine(c), 2 * delta);
                }};
}

const bool declared = declare_term_model("mirror", model());

}  // namespace
}  // namespace specula::props
