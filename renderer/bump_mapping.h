// SPDX-License-Identifier: Apache-2.0
// The ray tracer's bump mapping: a material's height pattern read around the hit and the
// shading normal perturbed by it, with either method of materials/mapping/bump.h.
#pragma once

#include <glm/mat3x3.hpp>

#include "materials/model/compiled_material.h"
#include "renderer/internal.h"

namespace specula {

/// The perturbed shading normal at si (si.N: the unit normal turned to the viewer), unit.
/// `object_from_render`: the hit object's render-to-object directions. A flat height (no
/// change between the samples) leaves si.N as it is, to the last bit.
SPECULA_RENDERER_INTERNAL glm::vec3 bumped_normal(const CompiledBump& b,
                                                  const SurfaceInteraction& si,
                                                  const glm::dmat3& object_from_render);

}  // namespace specula
