// SPDX-License-Identifier: Apache-2.0
// An object's facets (materials/mapping/facets.h) in POV-Ray: each facet set a union of thin prisms,
// one per polygon (its plane coordinates swept from -depth to +depth along the polygon's
// normal, placed by the polygon's frame with z mirrored), and the object's texture an
// `object` pattern over each union in turn, inside it the facet set's material, outside it
// the next set's pattern and finally the object's own material. POV-Ray's object pattern
// tests the point in the texture's space, which carries the object's transformation, so it
// sees Specula's object-space point; its prism inside test is the same even-odd rule.
#pragma once

#include <string>
#include <vector>

#include "materials/model/scene.h"

namespace specula {

/// The object's texture block(s) with its facets; `ids` are the materials' SDL identifiers
/// and `declarations` receives the unions' #declares (appended). Without facets, the plain
/// "texture { <its material> }".
std::string facet_texture(const ObjectDesc& o, std::size_t index,
                          const std::vector<std::string>& ids, std::string& declarations);

}  // namespace specula
