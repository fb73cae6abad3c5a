// SPDX-License-Identifier: Apache-2.0
// pixels.js: a case's linear images as data for the report viewer's pointer read-out. A
// script file, because a page opened from file:// may load scripts from its folder but may
// not read back the pixels of its own images.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "imaging/image.h"

namespace specula {

/// Standard base64 (RFC 4648, with padding).
std::string base64(const unsigned char* data, std::size_t size);

/// The text of a pixels.js for the case `key`: one call
///   speculaPixels(<key as a JSON string>, width, height, {"<name>": <image>, ...});
/// names are the viewer's (native, povray, reference); all images must have the size of the
/// first (else InputError). Each image is its float32 RGB values, row 0 at the top, as
/// little-endian 32-bit words, stored losslessly and small, since they are most of a report:
///   {"same": "<earlier name>"}  when its bits equal an earlier image's;
///   {"codec": "shuffle4-deflate", "xor": "<earlier name>" (optional), "data": "<base64>"}
///     each word XORed with the same word of the named image (images that nearly match it
///     then leave mostly zero bits), split into four byte planes (byte 0 of every word, then
///     byte 1, ...), compressed as a zlib stream (RFC 1950, the browser's
///     DecompressionStream("deflate")).
/// The viewer also reads the older form, a bare base64 string of the words.
std::string pixel_script(const std::string& key,
                         const std::vector<std::pair<std::string, const Image*>>& images);

/// Undoes one image of pixel_script: `value_json` is the JSON text of `images[name]`, `count`
/// its number of floats (3 x width x height), `earlier` the images decoded before it by name.
/// What the viewer does, in C++, to check that the encoding is lossless. InputError on a
/// malformed value.
std::vector<float> decode_pixel_image(
    const std::string& value_json, std::size_t count,
    const std::vector<std::pair<std::string, std::vector<float>>>& earlier);

}  // namespace specula
