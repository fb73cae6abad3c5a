// SPDX-License-Identifier: Apache-2.0
// The `box` shape's POV-Ray side: its corners in POV-Ray's axes.
#include "translator/pov_derive.h"
#include "translator/sdl.h"

namespace specula {
namespace {

// Mirroring z swaps which corner is lower in z; POV-Ray would sort them, we write them
// sorted so the SDL reads as a min and a max.
void box(const ParamSet& p, const PovContext&, TemplateArgs& a) {
    const glm::dvec3 lo = p.vec("min"), hi = p.vec("max");
    a["min"] = sdl_vector({lo.x, lo.y, -hi.z});
    a["max"] = sdl_vector({hi.x, hi.y, -lo.z});
}

}  // namespace

SPECULA_POV_DERIVE(Shape, "box", box);

}  // namespace specula
