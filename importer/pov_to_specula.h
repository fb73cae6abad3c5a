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

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "importer/pov_value.h"
#include "materials/model/registry.h"

namespace specula::pov {

/// POV-Ray's built-in colour map of a blend pattern (wood, bozo, marble, ...), for a pigment that
/// names none. POV-Ray's source holds these as data, so the caller measures them from the
/// installed POV-Ray (validation/pov_default_maps.h); no entries: the pattern has none it knows.
using DefaultMaps = std::function<std::vector<MapEntry>(const std::string& pattern)>;

/// The Specula materials for one POV-Ray item named `name`: the item's own material under
/// `name`, and its layers (for a layered texture) under "<name>-layer<i>". A finish is
/// applied to POV-Ray's default pigment and a pigment under POV-Ray's default finish, as POV-Ray
/// would render either alone. A pigment without a colour map takes its pattern's from
/// `default_maps`. Throws SyntaxError at the construct Specula cannot express.
std::map<std::string, nlohmann::json> to_specula(const std::string& name, const Value& item,
                                                 const Registry& reg = Registry::global(),
                                                 const DefaultMaps& default_maps = {});

/// POV-Ray's steps as Specula's `transform` array, each in Specula's frame (the export's
/// convention functions backwards: translator/conventions.h).
nlohmann::json transform_json(const std::vector<Step>& steps);

/// Whether a value is a material item (texture, material, pigment, finish or interior).
bool is_material_item(const Value& v);

}  // namespace specula::pov
