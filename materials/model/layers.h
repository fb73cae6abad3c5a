// SPDX-License-Identifier: Apache-2.0
// Layered materials: POV-Ray's layered textures, several materials laid on one surface, each
// seen through the filter and transmit of the layers above it. A layered material names its
// layers; the object's interior (ior, fade, caustics, dispersion) stays the layered material's
// own.
#pragma once

#include <vector>

namespace specula {

struct Scene;

/// The most layers one surface may stack (after nested layered materials are flattened):
/// POV-Ray's own library stacks at most four.
inline constexpr int kMaxLayers = 8;

/// The materials shading a surface of material `material`, top first, nested layered
/// materials flattened in place; {material} itself for a plain one. The scene must have passed
/// check_layers.
std::vector<int> layer_stack(const Scene& s, int material);

/// Refuses, with the JSON path and what was expected: a layer that names no material or
/// itself (directly or through others), more than kMaxLayers layers, a layered material that
/// also has a colour, terms or a normal of its own, and a layer with an interior of its own.
void check_layers(const Scene& s);

}  // namespace specula
