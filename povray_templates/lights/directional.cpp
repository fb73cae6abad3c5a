// SPDX-License-Identifier: Apache-2.0
// The `directional` light's POV-Ray side: a parallel light placed outside the scene's bounds.
#include <glm/geometric.hpp>

#include "translator/light_sdl.h"
#include "translator/pov_derive.h"
#include "translator/sdl.h"

namespace specula {
namespace {

void directional(const ParamSet& p, const PovContext& ctx, TemplateArgs& a) {
    pov_shadowless(p, a);
    const glm::dvec3 dir = p.vec("direction");
    const glm::dvec3 center = parallel_light_center(ctx.bounds, dir);
    a.erase("direction");
    a["center"] = sdl_vector(to_pov(center));
    a["point_at"] = sdl_vector(to_pov(center + glm::normalize(dir)));
}

}  // namespace

SPECULA_POV_DERIVE(Light, "directional", directional);

}  // namespace specula
