// SPDX-License-Identifier: Apache-2.0
// Images in POV-Ray's language: `image_map` in a pigment, `bump_map` in a normal, and the
// `sky_sphere` that shows an image_map round the scene, read as Specula's `image` pattern
// (docs/povray-import.md). The file is found as POV-Ray finds it (beside the file that names
// it, then on the search path) but not read: the renderer reads and checks it.
#include <filesystem>

#include "importer/pov_parser.h"

namespace specula::pov {

namespace fs = std::filesystem;

std::string Parser::image_file(const std::string& name, const Position& from) const {
    for (const fs::path& p : search(name, from)) {
        std::error_code ec;
        if (fs::is_regular_file(p, ec)) return fs::absolute(p, ec).lexically_normal().string();
    }
    throw SyntaxError(from, "cannot find the image file \"" + name +
                                "\" (searched beside the file that names it and on the "
                                "search path)");
}

Pattern Parser::image_map(const Token& k, Normal* bump) {
    expect_open(k.text.c_str());
    Pattern p;
    p.name = "image";
    p.at = k.at;
    const Token type = next();
    if (!(type.word("png") || type.word("jpeg") || type.word("tiff") || type.word("exr") ||
          type.word("hdr") || type.word("gif") || type.word("tga") || type.word("ppm") ||
          type.word("pgm") || type.word("iff") || type.word("sys")))
        expected(type, "the image's file type (png, jpeg, tiff, exr...)");
    if (type.word("gif") || type.word("tga") || type.word("ppm") || type.word("pgm") ||
        type.word("iff") || type.word("sys"))
        unsupported(type, "an image of type '" + type.text + "'");
    const Token name = peek();
    p.strings["file"] = image_file(string(), name.at);
    for (;;) {
        const Token t = next();
        if (t.symbol("}")) break;
        if (t.word("gamma")) {
            // POV-Ray decodes the file by this: the sRGB curve, or the values as stored.
            if (peek().word("srgb")) {
                next();
                p.strings["colorspace"] = "sRGB";
            } else {
                const Token at = peek();
                const double g = number();
                if (g != 1.0)
                    throw SyntaxError(at.at,
                                      "an image gamma other than srgb or 1.0 is not "
                                      "supported by import");
                p.strings["colorspace"] = bump ? "raw" : "lin_rec709";
            }
        } else if (t.word("map_type")) {
            const Token at = peek();
            const int m = int(number());
            if (m < 0 || m > 2)
                throw SyntaxError(at.at, "map_type " + std::to_string(m) +
                                             " is not supported by import (0 planar, 1 "
                                             "spherical, 2 cylindrical)");
            if (m > 0) p.strings["map_type"] = m == 1 ? "spherical" : "cylindrical";
        } else if (t.word("interpolate")) {
            const Token at = peek();
            const int i = int(number());
            if (i == 2)
                p.strings["filter"] = "bilinear";
            else if (i == 3)
                p.strings["filter"] = "bicubic";
            else if (i != 0)
                throw SyntaxError(at.at, "interpolate " + std::to_string(i) +
                                             " is not supported by import (2 bilinear, 3 "
                                             "bicubic)");
        } else if (t.word("once")) {
            p.strings["once"] = "true";
        } else if (bump && t.word("bump_size")) {
            bump->bump_size = number();
        } else if (bump && (t.word("use_color") || t.word("use_colour"))) {
            // The height is the texel's grey, which Specula reads.
        } else if (t.word("filter") || t.word("transmit") || t.word("use_index") ||
                   t.word("use_alpha") || t.word("premultiplied")) {
            unsupported(t, "the image's '" + t.text + "'");
        } else {
            expected(t, "gamma, map_type, interpolate, once or '}' in an image");
        }
    }
    return p;
}

SkySphere Parser::sky_sphere(const Token& k) {
    expect_open("sky_sphere");
    SkySphere s;
    s.at = k.at;
    bool has = false;
    for (;;) {
        const Token t = next();
        if (t.symbol("}")) break;
        if (t.word("pigment")) {
            if (has) unsupported(t, "a sky_sphere of several pigments");
            s.pigment = pigment(t);
            has = true;
            if (!s.pigment.pattern || s.pigment.pattern->name != "image")
                unsupported(t, "a sky_sphere whose pigment is not an image_map");
        } else if (!transform_step(s.transform, t)) {
            expected(t, "pigment, a transformation or '}' in a sky_sphere");
        }
    }
    if (!has) throw SyntaxError(k.at, "a sky_sphere needs a pigment");
    return s;
}

}  // namespace specula::pov
