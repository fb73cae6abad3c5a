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
///   speculaPixels(<key as a JSON string>, width, height, {"<name>": "<base64>", ...});
/// each image as little-endian float32 RGB, row 0 at the top. All images must have the size of
/// the first (else InputError); names are the viewer's: native, povray, reference.
std::string pixel_script(const std::string& key,
                         const std::vector<std::pair<std::string, const Image*>>& images);

}  // namespace specula
