// SPDX-License-Identifier: Apache-2.0
// Locale-independent number formatting shared by messages and by the SDL writer.
#pragma once

#include <cstddef>
#include <string>

namespace specula {

/// Shortest text that reads back to exactly `v` ("0.1", "-3", "1e-07"); never uses the locale.
/// NaN and infinities print as "NaN", "inf", "-inf" (only ever seen in error messages).
std::string format_number(double v);

/// A name or key from a user's file as a message may show it: control characters (NUL, ESC,
/// newlines...) and DEL escaped as \u00XX, so a message stays one line that the terminal does
/// not interpret and a NUL cannot cut it short, and anything over `max_bytes` cut (at a UTF-8
/// character boundary) with its length stated: "abc...(1048576 bytes)".
std::string printable(const std::string& text, std::size_t max_bytes = 64);

}  // namespace specula
