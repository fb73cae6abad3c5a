// SPDX-License-Identifier: Apache-2.0
// CIELAB and the CIEDE2000 colour difference, for the perceptual "colour sanity" metric of
// the validation reports (a gamma or primaries mistake shows up as a large mean dE00).
#pragma once

#include <glm/vec3.hpp>

namespace specula {

/// CIE XYZ -> CIE 1976 L*a*b* relative to `white` (the XYZ of the display's white, so that
/// white gives (100, 0, 0)). The RGB -> XYZ step is a colour transform and goes through
/// OpenColorIO (ColorManager, to the role cie_xyz_d65_interchange); this is only the metric's
/// own, fixed CIE formula.
glm::dvec3 xyz_to_lab(glm::dvec3 xyz, glm::dvec3 white);

/// CIEDE2000 difference of two L*a*b* colours with kL = kC = kH = 1, following the equations
/// of Sharma, Wu, Dalal, "The CIEDE2000 color-difference formula: implementation notes,
/// supplementary test data, and mathematical observations", Color Res. Appl. 30(1), 2005.
/// Symmetric, and 0 for identical colours.
double ciede2000(glm::dvec3 lab1, glm::dvec3 lab2);

}  // namespace specula
