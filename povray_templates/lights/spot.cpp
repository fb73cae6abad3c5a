// SPDX-License-Identifier: Apache-2.0
// The `spot` light's POV-Ray side: shadowless, and its attenuation as POV-Ray's fade.
#include "translator/light_sdl.h"
#include "translator/pov_derive.h"

namespace specula {

SPECULA_POV_DERIVE(Light, "spot", pov_positional_light);

}  // namespace specula
