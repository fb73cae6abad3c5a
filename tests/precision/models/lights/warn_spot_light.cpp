// SPDX-License-Identifier: Apache-2.0
// The light warn_spot's model for the property tests (tests/precision/models.h): a point light's with Warn's cosine power and cut-off.
#include "precision/models/shared.h"

#include "materials/model/spot_falloff.h"

namespace specula::props {
namespace {

double warn_k(const LightCase& c, double x) {
    return warn_spot_factor(x, cos_deg(c.number("cutoff")), c.number("exponent"));
}

const bool declared = declare_light_model("warn_spot", spot_model<warn_k>());

}  // namespace
}  // namespace specula::props
