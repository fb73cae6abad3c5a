// SPDX-License-Identifier: Apache-2.0
// The light area's model for the property tests (tests/precision/models.h): a point light's, since it illuminates from its centre and its samples only shadow.
#include "precision/models/shared.h"

namespace specula::props {
namespace {

const bool declared = declare_light_model("area", point_light_model());

}  // namespace
}  // namespace specula::props
