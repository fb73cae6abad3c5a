// SPDX-License-Identifier: Apache-2.0
// The effect fog's model for the property tests (tests/precision/models.h): its attenuation and added light.
#include "precision/models/shared.h"

namespace specula::props {
namespace {

const bool declared =
    declare_fog_model("fog", FogModel{.error_ulps = [](const FogCase&) { return 4.0; },
                                      .error_text = "4 eps x max(1, fog colour)"});

}  // namespace
}  // namespace specula::props
