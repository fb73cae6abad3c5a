// SPDX-License-Identifier: Apache-2.0
// Image files: linear OpenEXR out, any OIIO format in, 8-bit PNG previews, and the half-float
// rounding that makes native renders comparable with POV-Ray's +FE output.
#pragma once

#include <cstdint>
#include <string>

#include "imaging/image.h"

namespace specula {

/// Pixel type stored in an EXR file.
enum class ExrPixel { Half, Float };

/// OpenEXR's compressions, under the names of OpenImageIO's "compression" attribute. Lossless:
/// None, Rle, Zips, Zip, Piz; Pxr24 for half only (it rounds float to 24 bits); B44, B44a,
/// Dwaa, Dwab are lossy.
enum class ExrCompression { None, Rle, Zips, Zip, Piz, Pxr24, B44, B44a, Dwaa, Dwab };

/// A compression and, for zip and zips, deflate's level (1 fastest to 9 smallest; 0:
/// OpenEXR's default), written "zip:1" as OpenImageIO writes it.
struct ExrCodec {
    ExrCompression method = ExrCompression::Zip;
    int level = 0;
};

/// "none", "rle", "zips", "zip", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab", and "zip:N" or
/// "zips:N" with N in [1, 9] -> the codec; InputError naming `what` and the list otherwise.
ExrCodec parse_exr_compression(const std::string& name, const std::string& what);

/// The name parse_exr_compression reads.
std::string exr_compression_name(const ExrCodec& c);

/// Whether every pixel of `pixel` type reads back exactly as written.
bool exr_lossless(ExrCompression c, ExrPixel pixel);

/// Writes linear RGB OpenEXR (ZIP compression unless told). The file is written to a temporary
/// name in the same directory and renamed, so a failure never leaves a half-written file. A
/// non-empty `colorspace` is stored as the string attribute "specula:colorspace"
/// (informational only). The directory must exist. Unwritable path -> InputError("<path>:
/// cannot write image: <why>").
void write_exr(const std::string& path, const Image& img, ExrPixel pixel = ExrPixel::Float,
               const std::string& colorspace = "", const ExrCodec& codec = {});

/// Reads any OIIO-readable file (first subimage, data window) as float RGB with values as
/// stored: no colour conversion (8-bit files give code/255). Grey is expanded to RGB; alpha
/// and extra channels are dropped.
/// Missing or unreadable -> InputError("<path>: cannot read image: <why>").
Image read_image(const std::string& path);

/// What an image file's content says it is, whatever its name: OpenImageIO's format name
/// ("png", "jpeg", "openexr", "tiff", "hdr", ...) and whether its pixels are floating point.
struct ImageFileFormat {
    std::string name;
    bool floating_point = false;
};

/// The format of the file at `path` from its content. InputError("<path>: cannot read image:
/// <why>") when it does not exist or no reader takes it.
ImageFileFormat image_file_format(const std::string& path);

/// The 8-bit encoding of write_png8 and of the 8-bit metric: clamp to [0,1], round(v*255);
/// NaN gives 0.
std::uint8_t quantize_8bit(float v);

/// Writes an 8-bit RGB PNG from already display-encoded values using quantize_8bit; same
/// atomic-write rule and errors as write_exr.
void write_png8(const std::string& path, const Image& display_encoded);

/// Rounds each value to IEEE half with round-to-nearest-even (Imath half(float)) and back to
/// float. POV-Ray's +FE EXR is half, so native images are compared after this.
Image round_to_half(const Image& img);

}  // namespace specula
