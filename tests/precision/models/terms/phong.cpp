// SPDX-License-Identifier: Apache-2.0
// The term phong's model for the property tests (tests/precision/models.h): a highlight ks Il whose cosine is V.R.
#include "precision/models/shared.h"

namespace specula::props {
namespace {

double phong_cosine(const TermCase& c) {
    const glm::dvec3 R = 2.0 * nl(c) * c.d.N - c.ld.L;
    return glm::dot(c.d.V, R);
}

TermModel model() {
    TermModel m = highlight_model();
    m.direct = [](const TermCase& c) {
        return highlight_bound(c, c.params.flag("albedo") ? (c.number("ns") + 1) / 2 : 1.0);
    };
    m.error_ulps = [](const TermCase& c) {
        return highlight_error(c, phong_cosine(c), kCosineUlps) + metallic_error(c, nl(c)) +
               albedo_error(c);
    };
    m.continuity = [](const TermCase& c, double delta) {
        const double h = highlight_continuity(c, phong_cosine(c), 8 * delta, delta);
        return h < 0 ? h : h + metallic_change(c, nl(c), 2 * delta);
    };
    return m;
}

const bool declared = declare_term_model("phong", model());

}  // namespace
}  // namespace specula::props
