// SPDX-License-Identifier: Apache-2.0
// The term lambert's model for the property tests (tests/precision/models.h): its diffuse light
// kd' C Il |N.L|^brilliance, at most kd' C Il (kd' the larger of the front and back
// coefficients, with albedo's scale), darkened by at most crand C Il.
#include "precision/models/shared.h"

namespace specula::props {
namespace {

double lit(double c, double brilliance) {
    return c > 0 ? std::pow(std::min(c, 1.0), brilliance) : 0.0;
}

bool behind(const TermCase& c) {
    return !(double(glm::dot(c.f.N, c.lf.L)) > 1e-10);
}

// The cosine the term powers: N.L in front, -N.L behind.
double cosine(const TermCase& c) {
    return behind(c) ? -nl(c) : nl(c);
}

// The larger coefficient, with albedo's (b + 1) / 2: a bound on either side of the surface,
// so that a turn across N.L = 0 is measured against the light the term may give there.
double coefficient(const TermCase& c) {
    const double k = std::max(c.number("kd"), c.number("kd_back"));
    return c.params.flag("albedo") ? k * (c.number("brilliance") + 1) / 2 : k;
}

bool plain(const TermCase& c) {
    return c.number("brilliance") == 1 && !c.params.flag("albedo") && c.number("crand") == 0;
}

TermModel model() {
    return {.direct =
                [](const TermCase& c) {
                    return coefficient(c) * double(c.d.opacity) * c.d.base * c.ld.Il;
                },
            .below =
                [](const TermCase& c) {
                    if (!(coefficient(c) > 0)) return glm::dvec3(0);
                    return c.number("crand") * c.d.base * c.ld.Il;
                },
            // With brilliance b, the power's change when the cosine moves by its 8 eps of
            // rounding (b eps near 1 for b >= 1; (8 eps)^b near 0 for b < 1); albedo's scale
            // and crand's product add a few roundings.
            .error_ulps =
                [](const TermCase& c) {
                    if (plain(c)) return 8.0;
                    const double b = c.number("brilliance");
                    return 24 + sensitivity([&](double x) { return lit(x, b); }, cosine(c),
                                            kCosineUlps * kEps) /
                                    kEps;
                },
            .error_text =
                "8 eps x kd C Il; with brilliance b != 1, albedo or crand, 24 eps + the change "
                "of |N.L|^b when N.L moves by 8 eps, x the larger of kd' C Il and crand C Il",
            // N.L moves by at most 2 delta when N and L each turn by delta. Crossing N.L = 0
            // switches between kd and kd_back and starts or stops crand's darkening.
            .continuity =
                [](const TermCase& c, double delta) {
                    const double b = c.number("brilliance");
                    if (std::abs(nl(c)) < 4 * delta &&
                        (c.number("crand") > 0 || c.number("kd_back") > 0))
                        return -1.0;
                    if (b == 1 && !c.params.flag("albedo")) return 2 * delta;
                    return sensitivity([&](double x) { return lit(x, b); }, cosine(c), 2 * delta);
                }};
}

const bool declared = declare_term_model("lambert", model());

}  // namespace
}  // namespace specula::props
