// SPDX-License-Identifier: Apache-2.0
// Two renders compared to the bit (a skip or a reordering that claims the same image).
#pragma once

#include <cstring>

#include "imaging/image.h"

namespace specula::testing {

/// Same size and the same bytes: stricter than float ==, which takes -0 for +0.
inline bool same_bits(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.rgb.size() == b.rgb.size() &&
           std::memcmp(a.rgb.data(), b.rgb.data(), a.rgb.size() * sizeof(float)) == 0;
}

}  // namespace specula::testing
