// SPDX-License-Identifier: Apache-2.0
// The term lambert's model for the property tests (tests/precision/models.h): its diffuse light
// kd C Il (N.L)^brilliance, at most kd C Il.
#include "precision/models/shared.h"

namespace specula::props {
namespace {

double lit(double nl, double brilliance) {
    return nl > 0 ? std::pow(std::min(nl, 1.0), brilliance) : 0.0;
}

TermModel model() {
    return {.direct =
                [](const TermCase& c) {
                    return c.number("kd") * double(c.d.opacity) * c.d.base * c.ld.Il;
                },
            // With brilliance b, the power's change when N.L moves by its 8 eps of rounding
            // (b eps near N.L = 1 for b >= 1; (8 eps)^b near 0 for b < 1).
            .error_ulps =
                [](const TermCase& c) {
                    const double b = c.number("brilliance");
                    if (b == 1) return 8.0;
                    return 16 + sensitivity([&](double x) { return lit(x, b); }, nl(c),
                                            kCosineUlps * kEps) /
                                    kEps;
                },
            .error_text =
                "8 eps x kd C Il; with brilliance b != 1, 16 eps + the change of "
                "(N.L)^b when N.L moves by 8 eps, x kd C Il",
            // N.L moves by at most 2 delta when N and L each turn by delta.
            .continuity =
                [](const TermCase& c, double delta) {
                    const double b = c.number("brilliance");
                    if (b == 1) return 2 * delta;
                    return sensitivity([&](double x) { return lit(x, b); }, nl(c), 2 * delta);
                }};
}

const bool declared = declare_term_model("lambert", model());

}  // namespace
}  // namespace specula::props
