// SPDX-License-Identifier: Apache-2.0
// The `plane` shape's POV-Ray side: its normal and distance, normalised as POV-Ray keeps them.
#include <glm/geometric.hpp>

#include "translator/pov_derive.h"
#include "translator/sdl.h"

namespace specula {
namespace {

// Specula's plane is normal . P = offset for the normal as written; POV-Ray normalises the
// normal and keeps the distance, so both are divided by its length.
void plane(const ParamSet& p, const PovContext&, TemplateArgs& a) {
    const double len = glm::length(p.vec("normal"));
    a["normal"] = sdl_vector(to_pov(p.vec("normal") / len));
    a["offset"] = sdl_number(p.number("offset") / len);
}

}  // namespace

SPECULA_POV_DERIVE(Shape, "plane", plane);

}  // namespace specula
