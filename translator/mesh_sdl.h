// SPDX-License-Identifier: Apache-2.0
// A `mesh` shape as POV-Ray's mesh2: its vertices (z mirrored), and as its shading asks, the
// vertex normals (phong: normal_vectors, which POV-Ray interpolates barycentrically and
// renormalises, docs/povray-semantics.md 12) or the Gouraud vertex intensities as per-vertex
// textures that add no light of their own (POV-Ray blends the three textures' colours
// barycentrically).
#pragma once

#include "translator/pov_impl.h"

namespace specula {

/// Fills {{body}} of povray_templates/shapes/mesh.pov and erases the plain parameters.
void pov_mesh_args(const ParamSet& p, const PovContext& ctx, TemplateArgs& a);

}  // namespace specula
