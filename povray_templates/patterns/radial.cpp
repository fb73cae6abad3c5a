// SPDX-License-Identifier: Apache-2.0
// The `radial` pattern's POV-Ray side: POV-Ray's turbulence (translator/procedural_sdl.h).
#include "translator/pov_derive.h"
#include "translator/procedural_sdl.h"

namespace specula {

SPECULA_POV_DERIVE(Pattern, "radial", pov_builtin_pattern_args);

}  // namespace specula
