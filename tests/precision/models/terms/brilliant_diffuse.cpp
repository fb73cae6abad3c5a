// SPDX-License-Identifier: Apache-2.0
// The external example term brilliant_diffuse's model for the property tests
// (tests/precision/models.h; the plugin is loaded from its library, external_plugins.cpp):
// kd C Il max(N.L, 0)^brilliance, at most kd C Il: lambert's without its back side, albedo or
// crand.
#include "precision/models/shared.h"

namespace specula::props {
namespace {

double lit(double c, double brilliance) {
    return c > 0 ? std::pow(std::min(c, 1.0), brilliance) : 0.0;
}

TermModel model() {
    return {.direct =
                [](const TermCase& c) {
                    return c.number("kd") * double(c.d.opacity) * c.d.base * c.ld.Il;
                },
            // The power's change when the cosine moves by its rounding, as lambert's with
            // brilliance.
            .error_ulps =
                [](const TermCase& c) {
                    const double b = c.number("brilliance");
                    if (b == 1) return 8.0;
                    return 24 + sensitivity([&](double x) { return lit(x, b); }, nl(c),
                                            kCosineUlps * kEps) /
                                    kEps;
                },
            .error_text =
                "8 eps x kd C Il; with brilliance b != 1, 24 eps + the change of N.L^b when N.L "
                "moves by 8 eps, x kd C Il",
            // N.L moves by at most 2 delta when N and L each turn by delta.
            .continuity =
                [](const TermCase& c, double delta) {
                    const double b = c.number("brilliance");
                    if (b == 1) return 2 * delta;
                    return sensitivity([&](double x) { return lit(x, b); }, nl(c), 2 * delta);
                }};
}

const bool declared = declare_term_model("brilliant_diffuse", model());

}  // namespace
}  // namespace specula::props
