// SPDX-License-Identifier: Apache-2.0
// The files Specula reads from paths its input names (scenes, textures, environment maps,
// meshes and their materials, cases, references, reports) are checked before they are opened:
// a device (/dev/zero), a FIFO or a socket would never end or block the open itself, and a
// symbolic link is followed to what it names and judged by that.
#pragma once

#include <cstdint>
#include <string>

namespace specula {

/// Size limits of the inputs, checked on the file's size before it is read.
inline constexpr std::uintmax_t kMaxJsonFileBytes = std::uintmax_t{64} << 20;  // case, report
inline constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{4} << 30;   // OBJ, MTL
inline constexpr std::uintmax_t kMaxImageFileBytes = std::uintmax_t{8} << 30;  // any image

/// InputError "<path>: <what>: is a FIFO; expected a regular file" unless `path` (its links
/// followed) is a regular file of at most `max_bytes` bytes. A path that names nothing passes,
/// so that each reader reports a missing file in its own words.
void check_input_file(const std::string& path, const std::string& what, std::uintmax_t max_bytes);

}  // namespace specula
