// SPDX-License-Identifier: Apache-2.0
// The term emission's model for the property tests (tests/precision/models.h): its emitted light
// ke C, scaled by the opacity.
#include "precision/models/shared.h"

namespace specula::props {
namespace {

const bool declared = declare_term_model(
    "emission", TermModel{.ambient =
                              [](const TermCase& c) {
                                  return c.params.vec("ke") * double(c.d.opacity) * c.d.base;
                              },
                          .error_ulps = [](const TermCase&) { return 4.0; },
                          .error_text = "4 eps x ke C",
                          .continuity = [](const TermCase&, double) { return 0.0; }});

}  // namespace
}  // namespace specula::props
