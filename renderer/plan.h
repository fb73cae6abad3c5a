// SPDX-License-Identifier: Apache-2.0
// RenderPlan: the stages this scene needs, derived from what its plugins declare. The renderer
// consults only the plan, so a Lambert-only scene never pays for highlights or shadow rays it
// does not use. `specialize = false` gives the all-stages plan (the off switch).
#pragma once

#include <string>
#include <vector>

#include "materials/needs.h"
#include "materials/registry.h"
#include "materials/scene.h"

namespace specula {

struct RenderPlan {
    Need needs = Need::None;          // union over the scene's terms and lights
    bool ambient = true;              // evaluate ambient terms
    bool direct = true;               // loop over lights
    bool shadows = true;              // trace shadow rays (some light casts shadows)
    bool reflection = true;           // trace mirror rays (some term reflects)
    bool refraction = true;           // trace transmitted rays (some term is transparent)
    bool transparent_shadows = true;  // shadow rays pass through transparent blockers
    bool atmosphere = true;           // apply fog
    bool specialized = true;
    std::vector<std::string> log;  // one line per decision, for `specula render --plan`
};

RenderPlan make_plan(const Scene& scene, const Registry& reg, bool specialize = true);

}  // namespace specula
