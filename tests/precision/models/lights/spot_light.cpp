// SPDX-License-Identifier: Apache-2.0
// The light spot's model for the property tests (tests/precision/models.h): a point light's with POV-Ray's smoothstep spot factor.
#include "precision/models/shared.h"

#include "materials/model/spot_falloff.h"

namespace specula::props {
namespace {

double pov_k(const LightCase& c, double x) {
    return pov_spot_factor(x, cos_deg(c.number("radius")), cos_deg(c.number("falloff")),
                           c.number("tightness"));
}

const bool declared = declare_light_model("spot", spot_model<pov_k>());

}  // namespace
}  // namespace specula::props
