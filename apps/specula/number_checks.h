// SPDX-License-Identifier: Apache-2.0
// Checks of numeric options. CLI11's PositiveNumber and NonNegativeNumber compare with `<=` and
// `<`, which NaN passes (and "nan" or "inf" parse as doubles), so a timeout of nan would switch
// the timeout off: these refuse every value that is not a finite number in range.
#pragma once

#include <cmath>
#include <string>

#include <CLI/CLI.hpp>

#include "materials/params/format.h"

namespace specula {

inline CLI::Validator finite_number(bool allow_zero) {
    return CLI::Validator(
        [allow_zero](std::string& text) -> std::string {
            double v = 0;
            if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v) ||
                (allow_zero ? v < 0 : v <= 0))
                return std::string(allow_zero ? "expected a finite number >= 0"
                                              : "expected a finite number > 0") +
                       ", got '" + printable(text) + "'";
            return {};
        },
        allow_zero ? "NONNEGATIVE" : "POSITIVE");
}

/// A finite number > 0 (seconds).
inline const CLI::Validator kFinitePositive = finite_number(false);
/// A finite number >= 0 (a tolerance).
inline const CLI::Validator kFiniteNonNegative = finite_number(true);

}  // namespace specula
