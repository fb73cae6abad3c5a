// SPDX-License-Identifier: Apache-2.0
// POV-Ray's built-in colour maps, measured from the installed POV-Ray: a pigment such as
// `pigment { wood }` or `pigment { checker }` names no colours and shows the ones POV-Ray's
// source holds as data for its pattern, which Specula does not carry. The import reads it back from colours POV-Ray
// prints and caches it outside the source tree (docs/povray-semantics.md 11.8).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "importer/pov_to_specula.h"
#include "validation/povray_runner.h"

namespace specula {

/// The patterns with a colour map of their own in POV-Ray that the measurement reads: the
/// blend patterns (bozo, marble, wood, agate, radial), then the list patterns (checker,
/// hexagon, brick), whose own colours are a list.
const std::vector<std::string>& pov_default_map_patterns();

/// The colour map of each pattern of pov_default_map_patterns(), in that order, from one
/// parse in `workdir`. POV-Ray evaluates each blend pattern's map at 2002 values in [0, 1]
/// (with `frequency 1e-30 phase v ramp_wave`, whatever the pattern's value); the entries are
/// the values where the colour leaves a straight line, and the map is accepted only if
/// Specula's own map lookup reproduces every printed colour to 1e-6. A list pattern's entry i
/// (value i) is the colour POV-Ray prints at points inside cell i of Specula's plugin of that
/// name, accepted only if every such point shows the same colour. Throws ToolError otherwise.
std::vector<std::vector<pov::MapEntry>> measure_pov_default_maps(const PovrayRunner& pov,
                                                                 const std::string& workdir);

/// An import's source of default maps from this POV-Ray: measured on the first request only
/// (a file without such a pigment never runs POV-Ray), cached in specula_cache_dir() under a
/// name with POV-Ray's version. Thread-safe. A pattern it does not measure gives no entries.
pov::DefaultMaps povray_default_maps(PovrayOptions opts = {});

/// The cache file's name for POV-Ray version `version` (its `--version` line).
std::string pov_default_maps_cache_name(const std::string& version);

}  // namespace specula
