// SPDX-License-Identifier: Apache-2.0
// The term mirror's model for the property tests (tests/precision/models.h): its reflected share kr, by Fresnel's W when asked.
#include "precision/models/shared.h"

namespace specula::props {
namespace {

const bool declared = declare_term_model(
    "mirror",
    TermModel{.reflect = [](const TermCase& c) { return c.params.vec("kr"); },
              // W is evaluated in double in both precisions; only N.V is float, so the error is
              // W's change under that cosine's rounding (large at the critical angle, a square
              // root, and at grazing incidence as eta -> 1).
              .error_ulps =
                  [](const TermCase& c) {
                      if (!c.params.flag("fresnel")) return 1.0;
                      const double cosine = glm::dot(c.d.N, c.d.V);
                      return 4 + fresnel_change(c, cosine, 4 * kEps) / kEps;
                  },
              .error_text = "eps x kr without Fresnel; with it 4 eps + W's change when N.V moves "
                            "by 4 eps, x kr",
              .continuity =
                  [](const TermCase& c, double delta) {
                      if (!c.params.flag("fresnel")) return 0.0;
                      const double cosine = glm::dot(c.d.N, c.d.V);
                      return fresnel_change(c, cosine, 2 * delta);
                  }});

}  // namespace
}  // namespace specula::props
