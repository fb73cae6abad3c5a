// SPDX-License-Identifier: Apache-2.0
// The `ambient` term's POV-Ray side: a grey ka as POV-Ray's one number, any other as a colour.
#include "translator/pov_derive.h"
#include "translator/sdl.h"

namespace specula {
namespace {

void ambient(const ParamSet& p, const PovContext&, TemplateArgs& a) {
    a["ka"] = sdl_finish_colour(p.vec("ka"));
}

}  // namespace

SPECULA_POV_DERIVE(Term, "ambient", ambient);

}  // namespace specula
