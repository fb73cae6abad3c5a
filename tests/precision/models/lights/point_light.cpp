// SPDX-License-Identifier: Apache-2.0
// The light point's model for the property tests (tests/precision/models.h): its colour times the attenuation's maximum.
#include "precision/models/shared.h"

namespace specula::props {
namespace {

const bool declared = declare_light_model("point", point_light_model());

}  // namespace
}  // namespace specula::props
