// SPDX-License-Identifier: Apache-2.0
// The `lambert` term's POV-Ray side: albedo, the backside coefficient, brilliance and crand,
// each written only where it is not POV-Ray's default, so that a plain Lambert term exports as
// plain `diffuse`.
#include "translator/pov_derive.h"
#include "translator/sdl.h"

namespace specula {
namespace {

void lambert(const ParamSet& p, const PovContext&, TemplateArgs& a) {
    const double b = p.number("brilliance"), back = p.number("kd_back"), c = p.number("crand");
    a["albedo"] = p.flag("albedo") ? "albedo " : "";
    a["kd_back"] = back == 0 ? "" : ", " + sdl_number(back);
    a["brilliance"] = b == 1 ? "" : " brilliance " + sdl_number(b);
    a["crand"] = c == 0 ? "" : " crand " + sdl_number(c);
}

}  // namespace

SPECULA_POV_DERIVE(Term, "lambert", lambert);

}  // namespace specula
