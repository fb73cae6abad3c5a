// SPDX-License-Identifier: Apache-2.0
// The `wood` pattern's POV-Ray side: Specula's own noise as a function pattern
// (translator/procedural_sdl.h).
#include "translator/pov_derive.h"
#include "translator/procedural_sdl.h"

namespace specula {

SPECULA_POV_DERIVE(Pattern, "wood", pov_wood_args);

}  // namespace specula
