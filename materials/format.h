// SPDX-License-Identifier: Apache-2.0
// Locale-independent number formatting shared by messages and by the SDL writer.
#pragma once

#include <string>

namespace specula {

/// Shortest text that reads back to exactly `v` ("0.1", "-3", "1e-07"); never uses the locale.
/// NaN and infinities print as "NaN", "inf", "-inf" (only ever seen in error messages).
std::string format_number(double v);

}  // namespace specula
