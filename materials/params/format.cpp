// SPDX-License-Identifier: Apache-2.0
#include "materials/params/format.h"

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

std::string printable(const std::string& text, std::size_t max_bytes) {
    std::size_t keep = text.size();
    if (keep > max_bytes) {
        keep = max_bytes;
        while (keep > 0 && (static_cast<unsigned char>(text[keep]) & 0xC0) == 0x80)
            --keep;  // never split a UTF-8 sequence
    }
    std::string out;
    for (std::size_t i = 0; i < keep; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c < 0x20 || c == 0x7F) {
            static const char* hex = "0123456789abcdef";
            out += "\\u00";
            out += hex[c >> 4];
            out += hex[c & 15];
        } else {
            out += char(c);
        }
    }
    if (keep < text.size()) out += "...(" + std::to_string(text.size()) + " bytes)";
    return out;
}

}  // namespace specula
