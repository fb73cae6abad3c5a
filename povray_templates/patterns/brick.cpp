// SPDX-License-Identifier: Apache-2.0
// The `brick` pattern's POV-Ray side: the brick's size as written (its components are lengths,
// which the mirrored z leaves as they are) and POV-Ray's turbulence.
#include "translator/pov_derive.h"
#include "translator/procedural_sdl.h"
#include "translator/sdl.h"

namespace specula {
namespace {

void brick(const ParamSet& p, const PovContext& ctx, TemplateArgs& a) {
    pov_builtin_pattern_args(p, ctx, a);
    a["brick_size"] = sdl_vector(p.vec("brick_size"));
}

}  // namespace

SPECULA_POV_DERIVE(Pattern, "brick", brick);

}  // namespace specula
