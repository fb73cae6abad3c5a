// SPDX-License-Identifier: Apache-2.0
#include "translator/sdl.h"

#include "materials/error.h"
#include "materials/format.h"

namespace specula {

std::string sdl_number(double v) { return format_number(v); }

std::string sdl_vector(const glm::dvec3& v) {
    return "<" + sdl_number(v.x) + ", " + sdl_number(v.y) + ", " + sdl_number(v.z) + ">";
}

std::string sdl_string(const std::string& s, const std::string& what) {
    std::string out = "\"";
    for (unsigned char c : s) {
        if (c < 0x20 || c > 0x7e)
            throw InputError(what + ": cannot be written to POV-Ray: only printable ASCII is "
                                    "allowed in SDL strings");
        if (c == '"' || c == '\\') out += '\\';
        out += char(c);
    }
    return out + "\"";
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
    for (unsigned char c : s) out += (c < 0x20 || c == 0x7f) ? '?' : char(c);
    return out;
}

}  // namespace specula
