// SPDX-License-Identifier: Apache-2.0
// The `emission` term's POV-Ray side: a grey ke as POV-Ray's one number, any other as a colour.
#include "translator/pov_derive.h"
#include "translator/sdl.h"

namespace specula {
namespace {

void emission(const ParamSet& p, const PovContext&, TemplateArgs& a) {
    a["ke"] = sdl_finish_colour(p.vec("ke"));
}

}  // namespace

SPECULA_POV_DERIVE(Term, "emission", emission);

}  // namespace specula
