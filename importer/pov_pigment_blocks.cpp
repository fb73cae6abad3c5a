// SPDX-License-Identifier: Apache-2.0
// POV-Ray's pigment and normal blocks: a solid colour or a pattern with its modifiers, its
// colour map or pigment_map (a list pattern's colours or pigments), a normal's amount,
// accuracy, slope_map and normal_map (a list pattern's normals); each starting from an
// identifier of its kind when one comes first (docs/povray-semantics.md 11.9).
#include <functional>
#include <string>

#include "importer/pov_keywords.h"
#include "importer/pov_parser.h"

namespace specula::pov {

Pigment Parser::pigment(const Token& k, const Pigment* base) {
    expect_open("pigment");
    return pigment_body(k, "}", base);
}

// The [value BODY] entries of a pigment_map or normal_map, up to its '}': each entry's value
// (single precision, as POV-Ray keeps it; an average's weight may be left out, 1) and the
// token it starts at, for `entry` to read its body up to the ']'.
void Parser::blend_entries(const Token& k, const char* map, bool average,
                           const std::function<void(double, const Token&)>& entry) {
    expect_open(map);
    std::size_t n = 0;
    for (;;) {
        const Token t = next();
        if (t.symbol("}")) break;
        if (!t.symbol("[")) expected(t, std::string("'[' of a ") + map + " entry, or '}'");
        const double value = average && !starts_float(peek()) ? 1.0 : double(float(number()));
        if (peek().symbol(",")) next();
        entry(value, t);
        if (++n > 256)
            throw SyntaxError(t.at,
                              std::string("a ") + map + " has at most 256 entries in POV-Ray");
    }
    if (n == 0) throw SyntaxError(k.at, std::string("a ") + map + " needs at least one entry");
}

void Parser::pigment_map(Pattern& p, const Token& k) {
    p.map.clear();
    p.pigments.clear();
    p.list = false;
    blend_entries(k, "pigment_map", p.name == "average", [&](double value, const Token& t) {
        MapEntry e;
        e.value = value;
        p.map.push_back(e);
        p.pigments.push_back(std::make_shared<const Pigment>(pigment_body(t, "]")));
    });
}

namespace {

// The patterns whose own wave is the triangle wave (the others' is the ramp).
bool triangle_wave_by_default(const std::string& name) {
    return name == "marble" || name == "wood" || name == "spiral1" || name == "spiral2";
}

}  // namespace

// A pattern keyword in a block that modifies a pattern retypes it, as POV-Ray's Parse_Pattern
// does: the transformations, turbulence, frequency, phase, wave and map stay, the pattern's
// own parameters go (crackle's, brick's, agate's, a gradient's direction, an image's file),
// and marble, wood and the spirals set the triangle wave. A list pattern brings its own list.
Pattern Parser::pattern_start(const Token& t, const Pattern* base) {
    const bool list = list_entries(t.text) > 0;
    Pattern p;
    if (base) {
        if (list_entries(base->name) > 0 && !list)
            unsupported(t, "a pattern retyping the list pattern '" + base->name + "'");
        p = *base;
        for (const char* own : {"direction", "arms", "metric", "offset", "form", "solid",
                                "agate_turb", "mortar", "brick_size"})
            p.numbers.erase(own);
        p.strings.clear();
        if (p.wave.empty() && triangle_wave_by_default(base->name)) p.wave = "triangle";
        if (triangle_wave_by_default(t.text)) p.wave.clear();
        if (list) {
            p.map.clear();
            p.pigments.clear();
        }
    }
    p.name = t.text == "spotted" ? "bozo" : t.text;
    p.at = t.at;
    if (t.text == "gradient") p.numbers["direction"] = vector(3);
    if (t.text == "spiral1" || t.text == "spiral2") p.numbers["arms"] = scalar(number());
    return p;
}

Pigment Parser::pigment_body(const Token& k, const char* close, const Pigment* base) {
    Pigment pg = base ? *base : Pigment{};
    pg.at = k.at;
    // POV-Ray takes an identifier first, then the pattern's type (or a colour), then modifiers.
    bool first = true, type_allowed = true, uv = false;
    for (;;) {
        const Token t = next();
        if (t.symbol(close)) {
            if (uv && pg.pattern) pg.pattern->uv = true;
            return pg;
        }
        if (t.word("uv_mapping") && type_allowed) {  // before the pattern: it applies to it
            uv = true;
            continue;
        }
        const bool at_start = first, typing = type_allowed;
        first = type_allowed = false;
        if (at_start && copy_identifier(t, pg)) {
            pg.at = k.at;
            type_allowed = true;
            continue;
        }
        if (typing && t.word("image_map")) {
            pg.pattern = image_map(t, nullptr);
            continue;
        }
        if (typing && t.kind == Token::Kind::Identifier && pattern_names().count(t.text)) {
            Pattern p = pattern_start(t, pg.pattern ? &*pg.pattern : nullptr);
            if (const int n = list_entries(t.text); n > 0) {
                p.list = true;
                // Optional colours: checker A, B.
                // Colours, or pigments only (POV-Ray decides by the first).
                const bool pigments = peek().word("pigment");
                for (int i = 0; i < n; ++i) {
                    if (pigments ? !peek().word("pigment") : !starts_colour(peek())) break;
                    MapEntry e;
                    e.value = i;
                    if (pigments)
                        p.pigments.push_back(std::make_shared<const Pigment>(pigment(next())));
                    else
                        e.colour = colour();
                    p.map.push_back(e);
                    if (peek().symbol(",")) next();
                }
            }
            pg.pattern = std::move(p);
            continue;
        }
        if (typing && pg.pattern && starts_colour(t)) {  // a colour makes the pigment solid
            pg.pattern.reset();
            unget(t);
            pg.colour = colour();
            continue;
        }
        if (pg.pattern && t.word("pigment_map")) {
            pigment_map(*pg.pattern, t);
            continue;
        }
        if (pg.pattern && pattern_modifier(*pg.pattern, t)) continue;
        if (t.word("image_map") || t.word("function") || t.word("pigment_pattern") ||
            t.word("average") || t.word("object") || t.word("density_file"))
            unsupported(t, "the pigment '" + t.text + "'");
        if (t.word("quick_color") || t.word("quick_colour")) {
            colour();  // only used by POV-Ray below quality 5
            continue;
        }
        if (!pg.pattern) {
            std::vector<Step> unused;  // a solid colour is the same everywhere
            if (transform_step(unused, t)) continue;
            unget(t);
            pg.colour = colour();
            continue;
        }
        expected(t, "a pigment keyword or '}'");
    }
}

Normal Parser::normal(const Token& k, const Normal* base) {
    expect_open("normal");
    return normal_body(k, "}", base);
}

void Parser::normal_map(Normal& n, const Token& k) {
    n.normal_map.clear();
    blend_entries(k, "normal_map", n.pattern.name == "average", [&](double value, const Token& t) {
        n.normal_map.emplace_back(value, std::make_shared<const Normal>(normal_body(t, "]")));
    });
}

Normal Parser::normal_body(const Token& k, const char* close, const Normal* base) {
    Normal n = base ? *base : Normal{};
    n.at = k.at;
    // As for a pigment: an identifier, the pattern's type, then (as POV-Ray reads it whether
    // or not a type came) the amount, then modifiers.
    bool first = true, type_allowed = true, amount_allowed = true;
    for (;;) {
        const Token t = next();
        if (t.symbol(close)) return n;
        if (t.word("uv_mapping")) {
            n.pattern.uv = true;
            continue;
        }
        const bool at_start = first, typing = type_allowed, amount = amount_allowed;
        first = type_allowed = amount_allowed = false;
        if (at_start && copy_identifier(t, n)) {
            n.at = k.at;
            type_allowed = amount_allowed = true;
            continue;
        }
        if (typing && t.word("bump_map")) {
            const bool uv = n.pattern.uv;
            n.pattern = image_map(t, &n);
            n.pattern.uv = uv;
            continue;
        }
        if (typing && t.kind == Token::Kind::Identifier && pattern_names().count(t.text)) {
            n.pattern = pattern_start(t, n.pattern.name.empty() ? nullptr : &n.pattern);
            // A list pattern's normals come first (checker normal { A }, normal { B }).
            if (const int count = list_entries(t.text); count > 0) {
                n.normal_map.clear();
                for (int i = 0; i < count && peek().word("normal"); ++i) {
                    n.normal_map.emplace_back(i, std::make_shared<const Normal>(normal(next())));
                    if (peek().symbol(",")) next();
                }
            }
            if (peek().symbol(",")) next();
            amount_allowed = true;
            continue;
        }
        if (amount && !t.symbol(",") && starts_float(t)) {
            unget(t);
            n.bump_size = number();
            continue;
        }
        if (t.word("bump_size")) {
            n.bump_size = number();
            continue;
        }
        if (t.word("accuracy")) {
            n.pattern.numbers["accuracy"] = scalar(number());
            continue;
        }
        if (t.word("slope_map")) {
            n.slope_map = slope_map(t);
            continue;
        }
        if (t.word("normal_map") && !n.pattern.name.empty()) {
            normal_map(n, t);
            continue;
        }
        if (pattern_modifier(n.pattern, t)) continue;
        if (t.word("bump_map") || t.word("function") || t.word("normal_map") || t.word("average") ||
            t.word("facets"))
            unsupported(t, "the normal '" + t.text + "'");
        expected(t, "a normal keyword or '}'");
    }
}

std::vector<SlopeEntry> Parser::slope_map(const Token& k) {
    expect_open("slope_map");
    std::vector<SlopeEntry> m;
    for (;;) {
        const Token t = next();
        if (t.symbol("}")) break;
        if (!t.symbol("[")) expected(t, "'[' of a slope map entry, or '}'");
        SlopeEntry e;
        // The value stops before a comparison: in `[0 <0, 1>]` the '<' opens the entry's
        // vector, as POV-Ray reads it.
        const Token first = peek();
        const Value at = additive();
        if (!std::holds_alternative<double>(at)) expected(first, "a float");
        // POV-Ray keeps map values in single precision.
        e.value = double(float(std::get<double>(at)));
        if (peek().symbol(",")) next();
        const Vec v = vector(2);
        e.height = v.v[0];
        e.slope = v.v[1];
        expect_symbol("]");
        m.push_back(e);
        if (m.size() > 256)
            throw SyntaxError(t.at, "a slope map has at most 256 entries in POV-Ray");
    }
    if (m.empty()) throw SyntaxError(k.at, "a slope map needs at least one entry");
    return m;
}

}  // namespace specula::pov
