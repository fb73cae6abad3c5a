// SPDX-License-Identifier: Apache-2.0
// The material blocks of POV-Ray's language below a texture: finish, interior, colour map, a
// pattern's modifiers and the transformations, each starting from an identifier of its kind
// when one comes first, with POV-Ray's keywords and defaults (docs/povray-semantics.md).
// Pigments and normals are importer/pov_pigment_blocks.cpp; textures and materials
// importer/pov_texture_blocks.cpp.
#include <algorithm>
#include <cmath>
#include <set>

#include "importer/pov_keywords.h"
#include "importer/pov_parser.h"

namespace specula::pov {

const std::set<std::string>& pattern_names() {
    static const std::set<std::string> n = {
        "agate",   "average", "boxed",       "bozo",   "brick",    "bumps",   "cells",
        "checker", "crackle", "cylindrical", "dents",  "gradient", "granite", "hexagon",
        "leopard", "marble",  "onion",       "planar", "radial",   "ripples", "spherical",
        "spiral1", "spiral2", "spotted",     "waves",  "wood",     "wrinkles"};
    return n;
}

int list_entries(const std::string& pattern) {
    return pattern == "hexagon" ? 3 : pattern == "checker" || pattern == "brick" ? 2 : 0;
}

namespace {

// The steps that undo `steps`: each inverted, in the opposite order. A rotation undoes its
// three turns last first; a matrix is inverted as the affine map it is.
std::vector<Step> inverse_steps(const std::vector<Step>& steps, const Position& at) {
    std::vector<Step> out;
    for (auto it = steps.rbegin(); it != steps.rend(); ++it) {
        Step s = *it;
        switch (s.kind) {
            case Step::Kind::Translate:
                for (int i = 0; i < 3; ++i)
                    s.m[std::size_t(i)] = -s.m[std::size_t(i)];
                out.push_back(s);
                break;
            case Step::Kind::Scale:
                for (int i = 0; i < 3; ++i)
                    s.m[std::size_t(i)] = 1.0 / s.m[std::size_t(i)];
                out.push_back(s);
                break;
            case Step::Kind::Rotate:
                for (int axis = 2; axis >= 0; --axis) {
                    Step r;
                    r.kind = Step::Kind::Rotate;
                    r.m[std::size_t(axis)] = -s.m[std::size_t(axis)];
                    out.push_back(r);
                }
                break;
            case Step::Kind::Warp:
                throw SyntaxError(at, "a warp has no inverse");
            case Step::Kind::Matrix: {
                // Rows a, b, c of the linear part act on row vectors; t the translation.
                const auto& m = s.m;
                const double det = m[0] * (m[4] * m[8] - m[5] * m[7]) -
                                   m[1] * (m[3] * m[8] - m[5] * m[6]) +
                                   m[2] * (m[3] * m[7] - m[4] * m[6]);
                if (!(std::abs(det) > 1e-300))
                    throw SyntaxError(at, "a transform with a singular matrix has no inverse");
                std::array<double, 12> r{};
                r[0] = (m[4] * m[8] - m[5] * m[7]) / det;
                r[1] = (m[2] * m[7] - m[1] * m[8]) / det;
                r[2] = (m[1] * m[5] - m[2] * m[4]) / det;
                r[3] = (m[5] * m[6] - m[3] * m[8]) / det;
                r[4] = (m[0] * m[8] - m[2] * m[6]) / det;
                r[5] = (m[2] * m[3] - m[0] * m[5]) / det;
                r[6] = (m[3] * m[7] - m[4] * m[6]) / det;
                r[7] = (m[1] * m[6] - m[0] * m[7]) / det;
                r[8] = (m[0] * m[4] - m[1] * m[3]) / det;
                for (int j = 0; j < 3; ++j)
                    r[std::size_t(9 + j)] =
                        -(m[9] * r[std::size_t(j)] + m[10] * r[std::size_t(3 + j)] +
                          m[11] * r[std::size_t(6 + j)]);
                s.m = r;
                out.push_back(s);
                break;
            }
        }
    }
    return out;
}

}  // namespace

bool Parser::block_keyword(const Token& t) const {
    return t.kind == Token::Kind::Identifier &&
           (t.text == "finish" || t.text == "pigment" || t.text == "normal" ||
            t.text == "texture" || t.text == "interior" || t.text == "material" ||
            t.text == "color_map" || t.text == "colour_map" || t.text == "transform" ||
            object_keyword(t));
}

Value Parser::block_value(const Token& k) {
    if (k.text == "finish") return finish(k);
    if (k.text == "pigment") return pigment(k);
    if (k.text == "normal") return normal(k);
    if (k.text == "interior") return interior(k);
    if (k.text == "material") return material(k);
    if (k.text == "color_map" || k.text == "colour_map") return colour_map(k);
    if (k.text == "transform") {
        Transformation tr;
        transform_step(tr.steps, k);
        return tr;
    }
    if (object_keyword(k)) return object(k);
    // A declared texture may have several layers: `texture { A } texture { B }`.
    Texture t = texture(k);
    while (peek().word("texture")) {
        const Token more = next();
        Texture layer = texture(more);
        t.layers.insert(t.layers.end(), layer.layers.begin(), layer.layers.end());
    }
    return t;
}

bool Parser::starts_float(const Token& t) const {
    static const std::set<std::string> words = {
        "on",  "off",  "true", "false", "yes",     "no",      "pi",     "version", "clock", "abs",
        "int", "sqrt", "pow",  "min",   "max",     "mod",     "sin",    "cos",     "floor", "ceil",
        "exp", "log",  "ln",   "div",   "radians", "degrees", "select", "vlength", "vdot"};
    if (t.kind == Token::Kind::Number || t.symbol("(") || t.symbol("-") || t.symbol("+") ||
        t.symbol("!"))
        return true;
    if (t.kind != Token::Kind::Identifier) return false;
    const Value* v = lookup(t.text);
    return v ? std::holds_alternative<double>(*v) : words.count(t.text) != 0;
}

bool Parser::starts_colour(const Token& t) const {
    if (t.kind == Token::Kind::Identifier) {
        static const std::set<std::string> words = {"color", "colour", "rgb",     "rgbf",
                                                    "rgbt",  "rgbft",  "red",     "green",
                                                    "blue",  "filter", "transmit"};
        if (words.count(t.text)) return true;
        const Value* v = lookup(t.text);
        return v && (std::holds_alternative<Vec>(*v) || std::holds_alternative<double>(*v));
    }
    return t.symbol("<") || starts_float(t);
}

bool Parser::transform_step(std::vector<Step>& steps, const Token& t) {
    Step s;
    if (t.word("translate") || t.word("rotate") || t.word("scale")) {
        s.kind = t.text == "translate" ? Step::Kind::Translate
                 : t.text == "rotate"  ? Step::Kind::Rotate
                                       : Step::Kind::Scale;
        const Vec v = vector(3);
        for (int i = 0; i < 3; ++i)
            s.m[std::size_t(i)] = v.v[std::size_t(i)];
        // POV-Ray replaces a zero scale by 1, with a warning.
        if (s.kind == Step::Kind::Scale)
            for (int i = 0; i < 3; ++i)
                if (s.m[std::size_t(i)] == 0) s.m[std::size_t(i)] = 1;
    } else if (t.word("matrix")) {
        s.kind = Step::Kind::Matrix;
        expect_symbol("<");
        ++m_in_vector;
        for (int i = 0; i < 12; ++i) {
            if (i > 0) expect_symbol(",");
            s.m[std::size_t(i)] = number();
        }
        --m_in_vector;
        expect_symbol(">");
    } else if (t.word("transform")) {
        // transform { [T] steps [inverse] }, or transform T: a declared transform's steps and
        // the block's, or their inverse, as POV-Ray composes them.
        std::vector<Step> inner;
        if (const Transformation* declared = declared_transform(peek())) {
            next();
            inner = declared->steps;
            steps.insert(steps.end(), inner.begin(), inner.end());
            return true;
        }
        expect_open("transform");
        bool inverse = false;
        for (;;) {
            const Token u = next();
            if (u.symbol("}")) break;
            if (u.word("inverse")) {
                inverse = true;
            } else if (const Transformation* d = declared_transform(u)) {
                inner.insert(inner.end(), d->steps.begin(), d->steps.end());
            } else if (!transform_step(inner, u)) {
                expected(u,
                         "translate, rotate, scale, matrix, inverse, a declared transform or "
                         "'}' in a transform");
            }
        }
        if (inverse) inner = inverse_steps(inner, t.at);
        steps.insert(steps.end(), inner.begin(), inner.end());
        return true;
    } else {
        return false;
    }
    steps.push_back(s);
    return true;
}

Finish Parser::finish(const Token& k, const Finish* base) {
    expect_open("finish");
    // A finish block modifies the finish it stands for (a texture's, copied from an identifier
    // with the texture), as POV-Ray's Parse_Finish does; a finish identifier first replaces it.
    Finish f = base ? *base : Finish{};
    f.at = k.at;
    bool first = true;
    for (;;) {
        const Token t = next();
        if (t.symbol("}")) return f;
        if (first && copy_identifier(t, f)) {
            f.at = k.at;
            first = false;
            continue;
        }
        first = false;
        const std::string& w = t.text;
        auto albedo = [&](bool& flag) {
            if (peek().word("albedo")) {
                next();
                flag = true;
            }
        };
        if (t.kind != Token::Kind::Identifier) expected(t, "a finish keyword or '}'");
        if (w == "ambient" || w == "emission") {
            const std::array<double, 5> c = colour();
            auto& dst = w == "ambient" ? f.ambient : f.emission;
            dst = {c[0], c[1], c[2]};
        } else if (w == "diffuse") {
            albedo(f.diffuse_albedo);
            f.diffuse = number();
            if (peek().symbol(",")) {
                next();
                f.diffuse_back = number();
            }
        } else if (w == "brilliance") {
            f.brilliance = number();
        } else if (w == "crand") {
            f.crand = number();
        } else if (w == "phong") {
            albedo(f.phong_albedo);
            f.phong = number();
        } else if (w == "phong_size") {
            f.phong_size = number();
        } else if (w == "specular") {
            albedo(f.specular_albedo);
            f.specular = number();
        } else if (w == "roughness") {
            f.roughness = number();
        } else if (w == "metallic") {
            f.metallic = starts_float(peek()) ? number() : 1.0;
        } else if (w == "reflection") {
            reflection(f);
        } else if (w == "reflection_exponent") {
            f.reflection.exponent = number();
        } else if (w == "conserve_energy") {
            f.conserve_energy = true;
        } else if (w == "irid") {
            expect_open("irid");
            f.irid = number();
            for (Token i = next(); !i.symbol("}"); i = next()) {
                if (i.word("thickness"))
                    f.irid_thickness = number();
                else if (i.word("turbulence"))
                    f.irid_turbulence = vector(3).v[0];
                else
                    expected(i, "thickness, turbulence or '}' in an irid block");
            }
        } else if (w == "subsurface" || w == "ior" || w == "refraction" || w == "caustics") {
            unsupported(t, "'" + w + "' in a finish");
        } else {
            expected(t, "a finish keyword or '}'");
        }
    }
}

void Parser::reflection(Finish& f) {
    if (!peek().symbol("{")) {
        // The old form: one colour for both ends, fresnel off, falloff 1.
        const std::array<double, 5> c = colour();
        f.reflection.min = f.reflection.max = {c[0], c[1], c[2]};
        f.reflection.falloff = 1;
        f.reflection.fresnel = false;
        return;
    }
    next();
    const std::array<double, 5> a = colour();
    if (peek().symbol(",")) next();
    f.reflection.min = f.reflection.max = {a[0], a[1], a[2]};
    bool second = false;
    if (starts_colour(peek())) {
        const std::array<double, 5> b = colour();
        f.reflection.max = {b[0], b[1], b[2]};
        second = true;
    }
    for (;;) {
        const Token t = next();
        if (t.symbol("}")) return;
        if (t.word("fresnel")) {
            const bool on = starts_float(peek()) ? number() != 0 : true;
            f.reflection.fresnel = on;
            // Fresnel without a second colour reflects nothing at normal incidence.
            if (on && !second) f.reflection.min = {0, 0, 0};
        } else if (t.word("falloff")) {
            f.reflection.falloff = number();
        } else if (t.word("exponent")) {
            f.reflection.exponent = number();
        } else if (t.word("metallic")) {
            f.reflection.metallic = starts_float(peek()) ? number() : 1.0;
        } else {
            expected(t, "fresnel, falloff, exponent, metallic or '}' in a reflection block");
        }
    }
}

ColourMap Parser::colour_map(const Token& k) {
    expect_open(k.text.c_str());
    ColourMap m;
    for (;;) {
        const Token t = next();
        if (t.symbol("}")) break;
        if (m.empty() && t.kind == Token::Kind::Identifier) {
            const Value* v = lookup(t.text);
            if (v && std::holds_alternative<ColourMap>(*v)) {
                m = std::get<ColourMap>(*v);
                continue;
            }
        }
        if (!t.symbol("[")) expected(t, "'[' of a colour map entry, or '}'");
        MapEntry a;
        // POV-Ray keeps map values in single precision.
        a.value = double(float(number()));
        if (peek().symbol(",")) next();
        // [a, b colour colour] is a range: two entries.
        if (starts_float(peek())) {
            MapEntry b;
            b.value = double(float(number()));
            a.colour = colour();
            b.colour = colour();
            m.push_back(a);
            m.push_back(b);
        } else {
            a.colour = colour();
            m.push_back(a);
        }
        expect_symbol("]");
        if (m.size() > 256)
            throw SyntaxError(t.at, "a colour map has at most 256 entries in POV-Ray");
    }
    if (m.empty()) throw SyntaxError(k.at, "a colour map needs at least one entry");
    return m;
}

bool Parser::pattern_modifier(Pattern& p, const Token& t) {
    const std::string& w = t.text;
    if (t.kind != Token::Kind::Identifier) return false;
    if (transform_step(p.transform, t)) return true;
    if (w == "turbulence") {
        p.numbers["turbulence"] = vector(3);
    } else if (w == "octaves" || w == "omega" || w == "lambda" || w == "frequency" ||
               w == "phase" || w == "noise_generator" || w == "agate_turb" || w == "mortar" ||
               w == "metric" || w == "offset") {
        p.numbers[w] = scalar(number());
    } else if (w == "brick_size") {
        p.numbers[w] = vector(3);
    } else if (w == "ramp_wave" || w == "triangle_wave" || w == "sine_wave" ||
               w == "scallop_wave" || w == "cubic_wave") {
        p.wave = w.substr(0, w.size() - 5);
    } else if (w == "poly_wave") {
        p.wave = "poly";
        // Without a number the exponent stays what it was (POV-Ray's default 1).
        if (starts_float(peek())) p.numbers["exponent"] = scalar(number());
    } else if (w == "color_map" || w == "colour_map") {
        p.map = colour_map(t);
        p.pigments.clear();
        p.list = false;
    } else if (w == "solid") {
        p.numbers["solid"] = scalar(1);
    } else if (w == "uv_mapping") {
        p.uv = true;
    } else if (w == "form") {
        p.numbers["form"] = vector(3);
    } else if (w == "warp") {
        p.transform.push_back(turbulence_warp(t));
    } else if (w == "pigment_map" || w == "normal_map" || w == "slope_map" || w == "density_map" ||
               w == "texture_map" || w == "material_map") {
        unsupported(t, "'" + w + "'");
    } else {
        return false;
    }
    return true;
}

Step Parser::turbulence_warp(const Token& k) {
    expect_open("warp");
    const Token kind = next();
    if (!kind.word("turbulence"))
        unsupported(kind, "'warp { " + kind.text + " }' (of the warps, turbulence is read)");
    Step s;
    s.kind = Step::Kind::Warp;
    const Vec v = vector(3);
    for (int i = 0; i < 3; ++i)
        s.m[std::size_t(i)] = v.v[std::size_t(i)];
    // POV-Ray's defaults; it keeps octaves within 1..10.
    s.m[3] = 6;
    s.m[4] = 0.5;
    s.m[5] = 2;
    for (;;) {
        const Token t = next();
        if (t.symbol("}")) break;
        if (t.word("octaves"))
            s.m[3] = std::clamp(std::trunc(number()), 1.0, 10.0);
        else if (t.word("omega"))
            s.m[4] = number();
        else if (t.word("lambda"))
            s.m[5] = number();
        else
            expected(t, "octaves, omega, lambda or '}' in a turbulence warp");
    }
    return s;
}

Interior Parser::interior(const Token& k) {
    expect_open("interior");
    Interior in;
    in.at = k.at;
    bool first = true;
    for (;;) {
        const Token t = next();
        if (t.symbol("}")) return in;
        const bool at_start = first;
        first = false;
        if (at_start && copy_identifier(t, in)) {
            in.at = k.at;
            continue;
        }
        const std::string& w = t.text;
        if (w == "ior") {
            in.ior = number();
        } else if (w == "caustics") {
            in.caustics = number();
        } else if (w == "fade_distance") {
            in.fade_distance = number();
        } else if (w == "fade_power") {
            in.fade_power = number();
        } else if (w == "fade_color" || w == "fade_colour") {
            const std::array<double, 5> c = colour();
            in.fade_colour = {c[0], c[1], c[2]};
        } else if (w == "dispersion") {
            in.dispersion = number();
        } else if (w == "dispersion_samples") {
            in.dispersion_samples = int(number());
        } else if (w == "media") {
            unsupported(t, "'media'");
        } else {
            expected(t, "an interior keyword or '}'");
        }
    }
}

}  // namespace specula::pov
