// SPDX-License-Identifier: Apache-2.0
// The colour space an image texture is read in when its scene says "auto": one rule, shared by
// the native image pattern and the POV-Ray writer, so both decode the file the same way.
#pragma once

#include <cctype>
#include <filesystem>
#include <string>

namespace specula {

/// The file's extension in lower case (".png"), which decides how an image is read.
inline std::string lower_extension(const std::string& file) {
    std::string ext = std::filesystem::path(file).extension().string();
    for (char& c : ext)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

/// `declared` unless it is "auto"; then linear Rec.709 for EXR and Radiance HDR (scene-linear
/// by their format) and sRGB for everything else (PNG, JPEG, TIFF: display-encoded images),
/// as POV-Ray decodes them by default (docs/povray-semantics.md 9.3). Names are those of the shipped config.
inline std::string image_colorspace(const std::string& file, const std::string& declared) {
    if (declared != "auto") return declared;
    const std::string ext = lower_extension(file);
    return ext == ".exr" || ext == ".hdr" ? "lin_rec709" : "srgb_tx";
}

}  // namespace specula
