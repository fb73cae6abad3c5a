// SPDX-License-Identifier: Apache-2.0
// The `lambert` term's POV-Ray side: brilliance, written only where it is not POV-Ray's
// default 1, so that a plain Lambert term exports as plain `diffuse`.
#include "translator/pov_derive.h"
#include "translator/sdl.h"

namespace specula {
namespace {

void lambert(const ParamSet& p, const PovContext&, TemplateArgs& a) {
    const double b = p.number("brilliance");
    a["brilliance"] = b == 1 ? "" : " brilliance " + sdl_number(b);
}

}  // namespace

SPECULA_POV_DERIVE(Term, "lambert", lambert);

}  // namespace specula
