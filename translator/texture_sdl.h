// SPDX-License-Identifier: Apache-2.0
// A material as POV-Ray texture SDL: the pigment from its colour (a constant, or a pattern
// with its colour list or colour_map), the finish from its terms, and, for each term input
// bound to a pattern, a patterned texture whose entries are the material with that input set
// to each map value (POV-Ray blends fully lit textures, which is exact for inputs the lit
// colour is linear in, and for list patterns whatever the input).
#pragma once

#include <string>

#include "materials/model/registry.h"
#include "materials/model/scene.h"
#include "translator/pov_impl.h"

namespace specula {

/// The `texture { ... }` block of `m`. InputError (naming the material) for what POV-Ray
/// cannot express: a term without a POV-Ray implementation, two terms setting one keyword, a
/// continuous pattern on an input the lit colour is not linear in, a uv-mapped term input.
std::string texture_sdl(const MaterialDesc& m, const Registry& reg, const PovContext& ctx);

/// Whether the term inputs of `m` that follow patterns are only transparent's filter and
/// transmit, each through the colour's pattern and map values (parallel(), pattern.h): POV-Ray
/// then has them as one rgbft colour map in the pigment, a plain texture, which it can layer.
bool transparency_in_pigment(const MaterialDesc& m);

/// The SDL of a pattern's own keywords ("checker", "gradient <1, 0, 0> ...").
std::string pattern_sdl(const PatternBinding& b, const Registry& reg, const PovContext& ctx);

}  // namespace specula
