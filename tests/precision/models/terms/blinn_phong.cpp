// SPDX-License-Identifier: Apache-2.0
// The term blinn_phong's model for the property tests (tests/precision/models.h): a highlight ks Il whose cosine is N.H, as ill-conditioned as the halfway vector is short.
#include "precision/models/shared.h"

namespace specula::props {
namespace {

// Blinn's cosine and how ill-conditioned its halfway vector is (1 / |L + V|).
double blinn_cosine(const TermCase& c, double& inv_len) {
    const glm::dvec3 h = c.ld.L + c.d.V;
    const double len = glm::length(h);
    inv_len = len > 0 ? 1 / len : 1e30;
    return len > 0 ? glm::dot(c.d.N, h) / len : 0.0;
}

TermModel model() {
    TermModel m = highlight_model();
    m.direct = [](const TermCase& c) {
        const double ns = c.number("ns");
        const double albedo = (ns + 2) / (4 * (2 - std::exp2(-ns / 2)));
        return highlight_bound(c, c.params.flag("albedo") ? albedo : 1.0);
    };
    m.error_ulps = [](const TermCase& c) {
        double inv = 0;
        const double cosine = blinn_cosine(c, inv);
        return highlight_error(c, cosine, kCosineUlps * (1 + inv)) + metallic_error(c, nl(c)) +
               albedo_error(c);
    };
    m.continuity = [](const TermCase& c, double delta) {
        double inv = 0;
        const double cosine = blinn_cosine(c, inv);
        if (inv > 100) return -1.0;  // L = -V: no halfway vector, N.H jumps
        const double h = highlight_continuity(c, cosine, delta + 8 * delta * inv, delta);
        return h < 0 ? h : h + metallic_change(c, nl(c), 2 * delta);
    };
    return m;
}

const bool declared = declare_term_model("blinn_phong", model());

}  // namespace
}  // namespace specula::props
