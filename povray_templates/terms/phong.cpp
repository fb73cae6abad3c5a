// SPDX-License-Identifier: Apache-2.0
// The `phong` term's POV-Ray side: phong_size, which equals ns (conventions.h).
#include "translator/pov_derive.h"
#include "translator/sdl.h"

namespace specula {
namespace {

void phong(const ParamSet& p, const PovContext&, TemplateArgs& a) {
    a.erase("ns");
    a["albedo"] = p.flag("albedo") ? "albedo " : "";
    const double m = p.number("metallic");
    // A finish-level keyword on its own line: both highlights may write it, if alike.
    a["metallic"] = m == 0 ? "" : "\n    metallic " + sdl_number(m);
    a["phong_size"] = sdl_number(phong_size_from_ns(p.number("ns")));
}

}  // namespace

SPECULA_POV_DERIVE(Term, "phong", phong);

}  // namespace specula
