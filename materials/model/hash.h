// SPDX-License-Identifier: Apache-2.0
// A small, well-mixed integer hash for reproducible sample patterns (no tables, no state).
#pragma once

#include <cstdint>

namespace specula {

/// Chris Wellons' "lowbias32" integer hash.
inline std::uint32_t hash32(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

}  // namespace specula
