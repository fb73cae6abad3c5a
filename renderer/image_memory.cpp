// SPDX-License-Identifier: Apache-2.0
#include "renderer/image_memory.h"

#include "imaging/error.h"

namespace specula {

std::uint64_t render_image_bytes(int width, int height) {
    constexpr std::uint64_t kCopies = 2, kFloatsPerPixel = 3;
    return kCopies * kFloatsPerPixel * sizeof(float) * std::uint64_t(width) * std::uint64_t(height);
}

void check_image_fits(const std::string& source, int width, int height, std::uint64_t allocatable) {
    const std::uint64_t need = render_image_bytes(width, height);
    if (need <= allocatable) return;
    throw InputError(source + ": /image: a " + std::to_string(width) + "x" +
                     std::to_string(height) + " render needs " + byte_size(need) +
                     " for its pixels (the float image and one converted copy); " +
                     allocatable_phrase(allocatable));
}

}  // namespace specula
