// SPDX-License-Identifier: Apache-2.0
// The `crackle` pattern's POV-Ray side: the built-in crackle with its own keywords. The form
// weighs distances, so it is written as given, not converted to POV-Ray's axes.
#include "translator/pov_derive.h"
#include "translator/procedural_sdl.h"
#include "translator/sdl.h"

namespace specula {
namespace {

void crackle(const ParamSet& p, const PovContext&, TemplateArgs& a) {
    const std::string own = " metric " + sdl_number(p.number("metric")) + " form " +
                            sdl_vector(p.vec("form")) + " offset " +
                            sdl_number(p.number("offset")) + (p.flag("solid") ? " solid" : "");
    for (const char* k : {"metric", "form", "offset", "solid"})
        a.erase(k);
    pov_builtin_pattern_block("crackle", own, p, p.flag("solid"), a);
}

}  // namespace

SPECULA_POV_DERIVE(Pattern, "crackle", crackle);

}  // namespace specula
