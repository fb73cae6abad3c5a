// SPDX-License-Identifier: Apache-2.0
// The `transparent` term's POV-Ray side: conserve_energy, a finish keyword, written only when
// asked (filter and transmit go to the pigment, transparent.pigment.pov).
#include "translator/pov_derive.h"

namespace specula {
namespace {

void transparent(const ParamSet& p, const PovContext&, TemplateArgs& a) {
    a["conserve_energy"] = p.flag("conserve_energy") ? "    conserve_energy" : "";
}

}  // namespace

SPECULA_POV_DERIVE(Term, "transparent", transparent);

}  // namespace specula
