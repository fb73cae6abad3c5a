// SPDX-License-Identifier: Apache-2.0
// POV-Ray's material blocks as read (importer/pov_value.h) in Specula's scene format: a
// texture becomes a material whose terms are the finish's (ambient, lambert, phong,
// blinn_phong, mirror, emission, transparent for the pigment's filter and transmit), whose
// colour is the pigment (a colour, or a pattern binding with its map), and whose interior keys
// are the interior's; a layered texture becomes one material per layer and one that stacks
// them. POV-Ray's defaults are written out wherever Specula's differ, and POV-Ray's
// left-handed placements go through the export's convention functions backwards
// (translator/conventions.h). docs/povray-import.md lists what maps to what.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "importer/pov_value.h"
#include "materials/model/registry.h"

namespace specula::pov {

/// The Specula materials for one POV-Ray item named `name`: the item's own material under
/// `name`, and its layers (for a layered texture) under "<name>-layer<i>". A finish is
/// applied to POV-Ray's default pigment and a pigment under POV-Ray's default finish, as POV-Ray
/// would render either alone. Throws SyntaxError at the construct Specula cannot express.
std::map<std::string, nlohmann::json> to_specula(const std::string& name, const Value& item,
                                                 const Registry& reg = Registry::global());

/// Whether a value is a material item (texture, material, pigment, finish or interior).
bool is_material_item(const Value& v);

}  // namespace specula::pov
