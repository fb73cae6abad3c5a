// SPDX-License-Identifier: Apache-2.0
// The term ambient's model for the property tests (tests/precision/models.h): its ambient light ka Ia C.
#include "precision/models/shared.h"

namespace specula::props {
namespace {

const bool declared = declare_term_model(
    "ambient", TermModel{.ambient =
                             [](const TermCase& c) {
                                 return c.params.vec("ka") * double(c.d.opacity) * dv(c.Ia) *
                                        c.d.base;
                             },
                         .error_ulps = [](const TermCase&) { return 4.0; },
                         .error_text = "4 eps x ka Ia C",
                         .continuity = [](const TermCase&, double) { return 0.0; }});

}  // namespace
}  // namespace specula::props
