// SPDX-License-Identifier: Apache-2.0
// A rendered image written as a user means it: an EXR as it is, a PNG through the colour
// config Specula ships (or $OCIO), with no path to name. `specula render -o` writes the same.
#pragma once

#include <string>

#include "imaging/color.h"
#include "imaging/image.h"

namespace specula {

/// The OCIO config Specula ships: share/specula/config.ocio beside an installed
/// libspecula_imaging, else the source tree's imaging/config.ocio it was built from.
std::string shipped_ocio_config();

/// The colour manager of $OCIO if set, else of shipped_ocio_config(); loaded once per process.
const ColorManager& default_colors();

/// `linear` (scene-linear Rec.709, as render() gives it) as an 8-bit sRGB PNG through
/// default_colors()' display transform. Errors as write_png8.
void write_png(const std::string& path, const Image& linear);

/// By the name's extension: ".exr" a float linear EXR tagged lin_rec709, ".png" write_png;
/// InputError("<path>: expected an output name ending in .exr or .png") for any other.
void write_image(const std::string& path, const Image& linear);

}  // namespace specula
