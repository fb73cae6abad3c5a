// SPDX-License-Identifier: Apache-2.0
// The term lambert's model for the property tests (tests/precision/models.h): its diffuse light kd C Il.
#include "precision/models/shared.h"

namespace specula::props {
namespace {

const bool declared = declare_term_model(
    "lambert", TermModel{.direct =
                             [](const TermCase& c) {
                                 return c.number("kd") * double(c.d.opacity) * c.d.base * c.ld.Il;
                             },
                         .error_ulps = [](const TermCase&) { return 8.0; },
                         .error_text = "8 eps x kd C Il",
                         // N.L moves by at most 2 delta when N and L each turn by delta.
                         .continuity = [](const TermCase&, double delta) { return 2 * delta; }});

}  // namespace
}  // namespace specula::props
