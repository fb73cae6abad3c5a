// SPDX-License-Identifier: Apache-2.0
#include "translator/sdl.h"

#include <algorithm>
#include <cmath>

#include "imaging/error.h"
#include "materials/params/format.h"

namespace specula {

std::string sdl_number(double v) {
    // POV-Ray has no literal for these ("inf" would parse as an undeclared identifier).
    if (!std::isfinite(v))
        throw InputError("a value computed for POV-Ray is " + format_number(v) +
                         ", which SDL cannot express");
    return format_number(v);
}

std::string sdl_finish_colour(const glm::dvec3& c) {
    return c.x == c.y && c.y == c.z ? sdl_number(c.x) : "rgb " + sdl_vector(c);
}

std::string sdl_vector(const glm::dvec3& v) {
    return "<" + sdl_number(v.x) + ", " + sdl_number(v.y) + ", " + sdl_number(v.z) + ">";
}

std::string sdl_string(const std::string& s, const std::string& what) {
    std::string out = "\"";
    for (unsigned char c : s) {
        if (c < 0x20 || c > 0x7e)
            throw InputError(what +
                             ": cannot be written to POV-Ray: only printable ASCII is "
                             "allowed in SDL strings");
        if (c == '"' || c == '\\') out += '\\';
        out += char(c);
    }
    return out + "\"";
}

std::string sdl_file_name(const std::string& file, const std::string& what) {
    if (file.find_first_of("\\\"") != std::string::npos)
        throw InputError(what + ": " + sdl_comment_text(file) +
                         ": POV-Ray reads file names without escapes, so it cannot name a file "
                         "whose path holds a backslash or a quote; rename it");
    if (file.size() > kMaxPovFileName)
        throw InputError(what + ": " + sdl_comment_text(file.substr(0, 64)) + "... (" +
                         std::to_string(file.size()) +
                         " bytes): POV-Ray parses file names of "
                         "at most " +
                         std::to_string(kMaxPovFileName) +
                         " bytes; move the file to a shorter path");
    return sdl_string(file, what);
}

std::string sdl_identifier(const std::string& prefix, const std::string& name) {
    std::string id = prefix;
    for (char c : name) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
        id += ok ? c : '_';
    }
    return id;
}

std::string sdl_comment_text(const std::string& s) {
    std::string out;
    for (unsigned char c : s)
        out += (c < 0x20 || c == 0x7f) ? '?' : char(c);
    return out;
}

std::vector<std::string> sdl_keywords(const std::string& text) {
    // Words that only ever stand for values or qualify the keyword before them, never for a
    // setting of their own ("diffuse albedo 0.6" and "phong albedo 0.3" set two things).
    static const char* const kValueWords[] = {"rgb",   "rgbf",   "rgbt", "rgbft", "srgb",
                                              "color", "colour", "on",   "off",   "true",
                                              "false", "yes",    "no",   "albedo"};
    std::vector<std::string> out;
    auto ident_start = [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    };
    auto ident_char = [&](char c) { return ident_start(c) || (c >= '0' && c <= '9'); };
    int depth = 0;  // keywords inside a block ("reflection { ... fresnel on }") are its own
    for (std::size_t i = 0; i < text.size();) {
        const char c = text[i];
        if (text.compare(i, 2, "//") == 0) {  // a comment runs to the end of the line
            i = text.find('\n', i);
            if (i == std::string::npos) break;
            continue;
        }
        if (c == '{' || c == '<') ++depth;
        if ((c == '}' || c == '>') && depth > 0) --depth;
        const bool after_digit =
            i > 0 && ((text[i - 1] >= '0' && text[i - 1] <= '9') || text[i - 1] == '.');
        if (ident_start(c) && !after_digit) {  // "1e-07" is a number, not "e"
            std::size_t j = i;
            while (j < text.size() && ident_char(text[j]))
                ++j;
            const std::string w = text.substr(i, j - i);
            const bool value_word = std::find(std::begin(kValueWords), std::end(kValueWords), w) !=
                                    std::end(kValueWords);
            if (depth == 0 && !value_word && std::find(out.begin(), out.end(), w) == out.end())
                out.push_back(w);
            i = j;
        } else {
            ++i;
        }
    }
    return out;
}

}  // namespace specula
