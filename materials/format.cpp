// SPDX-License-Identifier: Apache-2.0
#include "materials/format.h"

#include <charconv>
#include <cmath>

namespace specula {

std::string format_number(double v) {
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    if (v == 0) return "0";  // also folds -0 so emitted text stays stable
    char buf[64];
    auto res = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, res.ptr);
}

}  // namespace specula
