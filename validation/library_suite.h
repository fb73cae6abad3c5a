// SPDX-License-Identifier: Apache-2.0
// A POV-Ray material library as validation cases: one case per material item (texture,
// material, pigment, finish, interior), its Specula form imported (importer/pov_to_specula.h)
// on a probe scene, and a hand-written .pov that #includes the **original** file and names the
// item on the same scene, so that POV-Ray's render of content nobody here wrote is the
// reference (`specula validate --library`; docs/validation.md).
#pragma once

#include <string>
#include <vector>

#include "validation/povray_runner.h"

namespace specula {

struct LibraryOptions {
    std::vector<std::string> files;         // the library files (their own items are the cases)
    std::vector<std::string> headers;       // read first, as POV-Ray's +HI (colors.inc)
    std::vector<std::string> library_path;  // #include search folders before POV-Ray's own
    std::vector<std::string> only;          // these items alone; empty = all
    PovrayOptions povray;  // the POV-Ray that built-in colour maps are measured from
};

struct LibrarySuite {
    int cases = 0;
    /// The items import cannot express yet: "file: item: file:line:column: what".
    std::vector<std::string> skipped;
};

/// Writes the cases under `suite_dir` (created; each case folder "<file stem>-<item>"), with
/// the suite's thresholds, or statistical ones for items with crand (POV-Ray's is unseeded).
/// InputError for a file the reader refuses.
LibrarySuite write_library_suite(const LibraryOptions& opts, const std::string& suite_dir);

}  // namespace specula
