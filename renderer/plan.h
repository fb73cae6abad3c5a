// SPDX-License-Identifier: Apache-2.0
// RenderPlan: the stages this scene needs, derived from what each plugin use declares for its
// own parameters (PluginInfo::instance_needs). The renderer consults only the plan, so a
// Lambert-only scene never pays for highlights, shadow rays or surface parameters it does not
// use. `specialize = false` gives the all-stages plan (the off switch).
#pragma once

#include <string>
#include <vector>

#include "materials/model/needs.h"
#include "materials/model/registry.h"
#include "materials/model/scene.h"

namespace specula {

struct RenderPlan {
    Need needs = Need::None;          // union over the scene's plugin uses and bindings
    bool ambient = true;              // evaluate ambient terms
    bool direct = true;               // loop over lights
    bool shadows = true;              // trace shadow rays (some light casts shadows)
    bool reflection = true;           // trace mirror rays (some term reflects)
    bool refraction = true;           // trace transmitted rays (some term is transparent)
    bool dispersion = true;           // split refracted rays into bands (some solid disperses)
    bool transparent_shadows = true;  // shadow rays pass through transparent blockers
    bool atmosphere = true;           // apply fog
    bool patterns = true;             // evaluate inputs bound to patterns at each hit
    bool object_point = true;         // the object-space hit point (solid patterns)
    bool uv = true;                   // surface parameters (uv-mapped patterns)
    bool tangents = true;             // dP/du, dP/dv
    bool derivatives = true;          // ray differentials and each hit's footprint
    bool shading_normals = true;      // turn Phong meshes' interpolated normals per hit
    bool vertex_shading = true;       // Gouraud meshes: interpolated vertex intensities
    bool layered = true;              // shade lower layers (some material is layered)
    bool facets = true;               // look up surface-detail polygons at each hit
    bool double_shading = false;      // the local model in double (ShadingPrecision::Double)
    bool specialized = true;
    std::vector<std::string> log;  // one line per decision, for `specula render --plan`
};

RenderPlan make_plan(const Scene& scene, const Registry& reg, bool specialize = true);

}  // namespace specula
