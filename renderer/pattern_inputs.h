// SPDX-License-Identifier: Apache-2.0
// A material's inputs at a hit: its record as compiled, with every input bound to a pattern
// replaced by the pattern's value there (through its placement, mapping and map).
#pragma once

#include <glm/mat3x3.hpp>

#include "materials/model/compiled_material.h"
#include "renderer/internal.h"

namespace specula {

/// A copy of m's record in `buf` (kMaxRecord floats) with every bound input replaced by its
/// pattern's value at si; returns buf. `transmit` receives what Direct patterns let through (an
/// image `once` outside its image), 0 elsewhere. `object_from_render`: the hit object's
/// render-to-object directions, which carry the footprint to solid patterns. Out of line:
/// materials without patterns read their record in place, and the hot path stays small.
SPECULA_RENDERER_INTERNAL const float* bound_inputs(const CompiledMaterial& m,
                                                    const SurfaceInteraction& si,
                                                    const glm::dmat3& object_from_render,
                                                    float* buf, float& transmit);

/// What a Direct pattern lets through replaces that share of the surface: POV-Ray's pigment
/// transmit, here only ever 1 (outside a `once` image), where nothing of the surface is left.
inline void apply_pattern_transmit(SurfacePoint& sp, float t) {
    if (t <= 0.0f) return;
    sp.opacity *= 1.0f - t;
    sp.transmission = sp.transmission * (1.0f - t) + glm::vec3(t);
}

}  // namespace specula
