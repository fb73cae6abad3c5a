// SPDX-License-Identifier: Apache-2.0
// The light directional's model for the property tests (tests/precision/models.h): its colour, unattenuated.
#include "precision/models/shared.h"

namespace specula::props {
namespace {

const bool declared = declare_light_model(
    "directional", LightModel{.max_il = [](const LightCase& c) { return c.params.vec("color"); },
                              .error_ulps = [](const LightCase&) { return 1.0; },
                              .error_text = "eps x colour",
                              .continuity = [](const LightCase&, double) { return 0.0; }});

}  // namespace
}  // namespace specula::props
