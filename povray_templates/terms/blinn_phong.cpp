// SPDX-License-Identifier: Apache-2.0
// The `blinn_phong` term's POV-Ray side: specular's roughness, from ns (conventions.h).
#include "translator/pov_derive.h"
#include "translator/sdl.h"

namespace specula {
namespace {

void blinn_phong(const ParamSet& p, const PovContext&, TemplateArgs& a) {
    a.erase("ns");
    a["albedo"] = p.flag("albedo") ? "albedo " : "";
    const double m = p.number("metallic");
    // A finish-level keyword on its own line: both highlights may write it, if alike.
    a["metallic"] = m == 0 ? "" : "\n    metallic " + sdl_number(m);
    a["roughness"] = sdl_number(roughness_from_blinn_ns(p.number("ns")));
}

}  // namespace

SPECULA_POV_DERIVE(Term, "blinn_phong", blinn_phong);

}  // namespace specula
