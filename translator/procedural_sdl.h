// SPDX-License-Identifier: Apache-2.0
// Specula's noise, turbulence and waves (materials/mapping/noise.h, materials/mapping/wave.h) as POV-Ray
// function text: the helper functions are declared once per scene, and each procedural
// pattern becomes `function { ... }` evaluating the same expression in the same order, so that
// POV-Ray's function VM (double precision) reproduces the native values.
//
// POV-Ray's conventions that shape this (its source, backend/pattern/pattern.cpp and
// backend/vm/fncode.cpp, 3.7-stable; verified by tests/translator/procedural_export_test.cpp):
//   - a function pattern's value v > 1 becomes fmod(v, 1) before the frequency step, which
//     then wraps negative values: the emitted value is therefore clamped to [0, 1], which no
//     colour map can tell from the unclamped one (map values lie in [0, 1], and a map holds its
//     end entries beyond its ends);
//   - a division by a constant compiles into a product with its reciprocal, as written in
//     materials/mapping/noise.cpp;
//   - `mod` is C's fmod, `select(a, b, c)` is b for a < 0 and c otherwise.
// In a function pattern x, y, z are the pattern-space point in POV-Ray's axes, where the
// native patterns evaluate too (materials/mapping/noise.h: pov_axes).
#pragma once

#include <array>
#include <string>

#include "materials/mapping/noise.h"
#include "materials/mapping/pov_pattern.h"
#include "materials/mapping/wave.h"
#include "translator/pov_impl.h"

namespace specula {

/// The `#declare` functions of the noise and the waves (specula_noise, specula_cycloidal...).
const std::string& pov_procedural_functions();

/// Requires pov_procedural_functions() in the scene being exported.
void require_procedural_functions(const PovContext& ctx);

/// specula_noise(x, y, z) of three SDL expressions.
std::string pov_noise(const std::string& x, const std::string& y, const std::string& z);

/// Turbulence::scalar at (x, y, z), unrolled over the octaves.
std::string pov_turbulence(const Turbulence& t);

/// Turbulence::vector at (x, y, z), one expression per component.
std::array<std::string, 3> pov_vector_turbulence(const Turbulence& t);

/// Wave's frequency step and shape applied to the expression `v`.
std::string pov_wave(const std::string& v, const Wave& w);

/// " turbulence <x, y, z> octaves n omega o lambda l" of a pattern's Turbulence::params(), or
/// "" without turbulence unless `always` (agate sums the turbulence without an amount): POV-Ray's
/// own turbulence, on the built-in pattern it follows.
std::string pov_turbulence_modifiers(const ParamSet& p, bool always = false);

/// The derivation of a POV-Ray built-in pattern that takes its parameters as they are but for
/// the turbulence and wave (PovImpl::Derive): {{turbulence}} is pov_turbulence_modifiers, the
/// turbulence parameters are spent, and {{wave}} is the wave's keyword (pov_wave_modifier).
void pov_builtin_pattern_args(const ParamSet& p, const PovContext& ctx, TemplateArgs& a);

/// `function { ... }` of a pattern value, clamped to [0, 1] (see above).
std::string pov_function_pattern(const std::string& value);

/// A POV-Ray built-in pattern as the template's {{pattern}}: `name`, its own `modifiers`
/// (" metric 2 ..."), POV-Ray's turbulence, the noise generator when the pattern reads noise,
/// frequency, phase and wave. Spends those parameters; the pattern's own are the caller's.
void pov_builtin_pattern_block(const std::string& name, const std::string& modifiers,
                               const ParamSet& p, bool reads_noise, TemplateArgs& a);

/// The POV-Ray derivations of the procedural patterns (PovImpl::Derive): each sets the
/// template's {{pattern}} and spends the parameters.
void pov_noise_args(const ParamSet& p, const PovContext& ctx, TemplateArgs& a);
void pov_marble_args(const ParamSet& p, const PovContext& ctx, TemplateArgs& a);
void pov_wood_args(const ParamSet& p, const PovContext& ctx, TemplateArgs& a);
void pov_granite_args(const ParamSet& p, const PovContext& ctx, TemplateArgs& a);
}  // namespace specula
