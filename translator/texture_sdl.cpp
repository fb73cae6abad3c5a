// SPDX-License-Identifier: Apache-2.0
#include "translator/texture_sdl.h"

#include <algorithm>
#include <map>
#include <set>
#include <vector>

#include "imaging/error.h"
#include "materials/mapping/bump.h"
#include "materials/mapping/pattern.h"
#include "materials/params/format.h"
#include "translator/conventions.h"
#include "translator/sdl.h"

namespace specula {
namespace {

// The non-blank lines of a term's finish text, trimmed of their indentation.
std::vector<std::string> split_lines(const std::string& text) {
    std::vector<std::string> lines;
    std::size_t pos = 0;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        const std::string line = text.substr(pos, end - pos);
        const std::size_t first = line.find_first_not_of(' ');
        if (first != std::string::npos) lines.push_back(line.substr(first));
        pos = end + 1;
    }
    return lines;
}

// A term's finish lines, indented for wherever the texture ends up nested.
void add_finish_lines(const std::string& text, std::string& finish) {
    for (const std::string& line : split_lines(text))
        finish += "\n  " + line;
}

// POV-Ray's parser holds at most this many entries in one color_map, texture_map or
// slope_map ("Blend_Map too long" above it).
constexpr std::size_t kMaxPovMapEntries = 256;

// InputError unless POV-Ray can hold a map of `n` entries. Splitting a longer map into nested
// maps would change what the pattern's value means at each level, so it is refused instead.
void check_map_length(std::size_t n, const std::string& where, const char* map) {
    if (n > kMaxPovMapEntries)
        throw InputError(where + ": " + std::to_string(n) + " map entries; POV-Ray's " + map +
                         " holds at most " + std::to_string(kMaxPovMapEntries) +
                         " (the native renderer takes more; the export cannot)");
}

std::string where_of(const PovContext& ctx, const MaterialDesc& m) {
    return ctx.scene.source + ": material '" + m.name + "'";
}

// Every term's finish and pigment text, with the checks that one finish can hold them.
void term_text(const MaterialDesc& m, const Registry& reg, const PovContext& ctx,
               std::string& finish, std::string& pigment) {
    std::set<std::string> seen;
    std::map<std::string, std::string> keyword_owner;  // SDL keyword -> term that set it
    std::set<std::string> emitted;                     // finish lines, trimmed
    for (const PluginUse& t : m.terms) {
        const PovPlugin p = require_pov_plugin(reg, PluginKind::Term, t.type, where_of(ctx, m));
        // One finish holds each keyword once, so a repeated term cannot be expressed.
        if (!seen.insert(t.type).second)
            throw InputError(where_of(ctx, m) + ": term '" + t.type +
                             "' appears twice; a POV-Ray finish can express it only once");
        PovContext term_ctx = ctx;
        term_ctx.where = ctx.scene.source + ": /materials/" + m.name + "/" + t.type;
        PovImpl::TermParts parts = p.impl.emit_term(p.info, t.params, term_ctx);
        // A finish-level line two terms share word for word (both highlights' "metallic 1")
        // is written once: POV-Ray's one value serves both.
        std::string own;
        for (const std::string& line : split_lines(parts.finish))
            if (emitted.insert(line).second) own += line + "\n";
        parts.finish = own;
        // POV-Ray keeps the last value of a repeated keyword, so two terms writing the same
        // one (lambert's and an external term's `diffuse`) would silently lose one.
        for (const std::string& kw : sdl_keywords(parts.finish + "\n" + parts.pigment)) {
            auto [it, fresh] = keyword_owner.emplace(kw, t.type);
            if (!fresh)
                throw InputError(where_of(ctx, m) + ": terms '" + it->second + "' and '" + t.type +
                                 "' both set the POV-Ray keyword '" + kw +
                                 "'; POV-Ray cannot express both");
        }
        add_finish_lines(parts.finish, finish);
        pigment += parts.pigment;
    }
    // The film belongs to the finish as a whole, not to a term (materials/model/irid.h).
    if (m.irid > 0)
        add_finish_lines("irid { " + sdl_number(m.irid) + " thickness " +
                             sdl_number(m.irid_thickness) + " turbulence " +
                             sdl_number(m.irid_turbulence) + " }",
                         finish);
    // POV-Ray's own ambient 0.1 and diffuse 0.6 are no part of Specula's model: a finish in
    // which no term sets one of them states it as 0, and only then, so that each keyword is
    // written once with the value that holds.
    const std::vector<std::string> set = sdl_keywords(finish);
    std::string zero;
    for (const char* kw : {"ambient", "diffuse"})
        if (std::find(set.begin(), set.end(), kw) == set.end())
            zero += std::string("\n  ") + kw + " 0";
    finish = zero + finish;
}

// A pattern's placement as POV-Ray's modifiers: its steps, each turbulence warp written where
// it stands among them (POV-Ray applies both in the order written).
std::string placement_sdl(const PatternBinding& b) {
    if (b.warps.empty()) return pov_transform(b.placement.steps());
    const std::vector<std::vector<TransformStep>> groups = placement_groups(b);
    std::string s;
    for (std::size_t k = 0; k < b.warps.size(); ++k) {
        const TurbulenceWarp& w = b.warps[k];
        s += pov_transform(groups[k]) + " warp { turbulence " + sdl_vector(w.amount) + " octaves " +
             std::to_string(w.turbulence.octaves) + " omega " + sdl_number(w.turbulence.omega) +
             " lambda " + sdl_number(w.turbulence.lambda) + " }";
    }
    return s + pov_transform(groups.back());
}

// POV-Ray evaluates an entry of a patterned texture or pigment at the point its enclosing
// pattern saw after all its warps (already through that pattern's placement), so an entry's own
// pattern first undoes the enclosing placement to stand, like Specula's, directly in object
// space. A turbulent enclosing pattern (but marble and wood, whose turbulence is part of
// their value, and Specula's noise, written as a function) moves that point by its
// turbulence, which no step undoes, and a uv-mapped one hands them (u, v, 0): both are
// refused, `where` naming the entry.
std::string undo(const PatternBinding* outer, const std::string& where) {
    if (!outer) return "";
    // A uv-mapped pattern hands its entries the (u, v, 0) it read, not the object's point.
    if (outer->mapping == Mapping::UV)
        throw InputError(where +
                         ": POV-Ray reads the entries of a uv-mapped pattern's map at (u, v, 0); a "
                         "solid pattern within them has no POV-Ray form");
    const ParamSet& p = outer->pattern.params;
    const bool own = outer->pattern.type == "marble" || outer->pattern.type == "wood";
    const bool function = p.has("noise") && p.str("noise") == "specula";
    if ((!own && !function && p.has("turbulence") && p.vec("turbulence") != glm::dvec3(0.0)) ||
        !outer->warps.empty())
        throw InputError(where +
                         ": POV-Ray reads the entries of a turbulent pattern's map at its "
                         "turbulent point; a pattern within them has no POV-Ray form");
    if (outer->placement.steps().empty()) return "";
    return " transform {" + pov_transform(outer->placement.steps()) + " inverse }";
}

std::string colour(const glm::dvec3& c, const std::string& suffix) {
    return "rgb " + sdl_vector(c) + suffix;
}

// A term's pigment suffix (" filter f transmit t") as image_map writes it: for all texels.
std::string all_suffix(const std::string& suffix) {
    std::string out;
    std::size_t pos = 0;
    const std::string text = suffix;
    while (pos < text.size()) {
        const std::size_t start = text.find_first_not_of(' ', pos);
        if (start == std::string::npos) break;
        std::size_t end = text.find(' ', start);
        if (end == std::string::npos) end = text.size();
        const std::string word = text.substr(start, end - start);
        out += (out.empty() ? "" : " ") + word;
        if (word == "filter" || word == "transmit") out += " all";
        pos = end;
    }
    return out;
}

// A list pattern with its entries: POV-Ray reads them right after the pattern's keyword, before
// its modifiers (brick_size, turbulence), so they go there.
std::string with_entries(const std::string& pattern, const std::string& entries) {
    const std::size_t end = pattern.find_first_of(" \n");
    if (end == std::string::npos) return pattern + entries;
    return pattern.substr(0, end) + entries + pattern.substr(end);
}

// The inside of a pigment block for binding b: its pattern, map and placement.
// `entry_suffix`: per map entry, the suffix to write instead of `suffix` (an rgbft colour map).
// A map with patterns among its entries is POV-Ray's pigment_map (a list pattern's pigment
// list), each pattern entry a pigment body of its own.
std::string pigment_body(const PatternBinding& b, const std::string& suffix, const Registry& reg,
                         const PovContext& ctx, const PatternBinding* outer,
                         const std::vector<std::string>& entry_suffix = {}) {
    std::string body = pattern_sdl(b, reg, ctx);
    const auto own_suffix = [&](std::size_t i) {
        return entry_suffix.empty() ? suffix : entry_suffix[i];
    };
    // Entry i as a pigment body: its colour, or its own pattern's body.
    const auto entry = [&](std::size_t i) {
        const MapEntry& e = b.map[i];
        if (!e.sub) return colour(e.out, own_suffix(i));
        PovContext sub_ctx = ctx;
        sub_ctx.where = ctx.where + "/map/" + std::to_string(i);
        return pigment_body(*e.sub, suffix, reg, sub_ctx, &b);
    };
    // POV-Ray's average takes a pigment_map only.
    const bool pigments = nested(b) || b.style == MapStyle::Average;
    if (b.style == MapStyle::Direct) {
        // The pattern is the pigment (an image_map); a term's filter and transmit apply to all
        // of its texels, written inside its block.
        const std::size_t close = body.rfind('}');
        if (!suffix.empty() && close != std::string::npos)
            body.insert(close, all_suffix(suffix) + " ");
    } else if (b.style == MapStyle::List) {
        // POV-Ray's list takes colours, or pigments only.
        std::string entries;
        for (std::size_t i = 0; i < b.map.size(); ++i)
            entries += (i ? ", " : " ") + (pigments ? "pigment { " + entry(i) + " }" : entry(i));
        body = with_entries(body, entries);
    } else {
        check_map_length(b.map.size(), ctx.where + "/map", pigments ? "pigment_map" : "color_map");
        body += pigments ? " pigment_map {" : " color_map {";
        for (std::size_t i = 0; i < b.map.size(); ++i)
            body += " [" + sdl_number(b.map[i].value) + " " + entry(i) + "]";
        body += " }";
    }
    // A uv-mapped pigment reads (u, v, 0) whatever encloses it, so it undoes nothing.
    if (b.mapping == Mapping::UV) return "uv_mapping " + body + placement_sdl(b);
    return body + placement_sdl(b) + undo(outer, ctx.where);
}

std::string pigment_sdl(const MaterialDesc& m, const std::string& suffix, const Registry& reg,
                        const PovContext& ctx, const PatternBinding* outer,
                        const std::vector<std::string>& entry_suffix = {}) {
    const BindingPtr* bp = std::get_if<BindingPtr>(&m.color);
    if (!bp) return "pigment { " + colour(std::get<glm::dvec3>(m.color), suffix) + " }";
    // The binding's own JSON path, for the messages of patterns that read files.
    PovContext colour_ctx = ctx;
    colour_ctx.where = ctx.scene.source + ": /materials/" + m.name + "/color";
    return "pigment { " + pigment_body(**bp, suffix, reg, colour_ctx, outer, entry_suffix) + " }";
}

// The inside of a normal block for `bump`: its pattern, amount and maps, and its placement.
// A normal_map's entries are normal bodies of their own, read at the point (and in the frame)
// the enclosing pattern saw; a list pattern's as its list of normals.
std::string normal_body(const BumpDesc& bump, const Registry& reg, const PovContext& ctx,
                        const PatternBinding* outer) {
    const PatternBinding& h = bump.height;
    std::string body = pattern_sdl(h, reg, ctx);
    const std::string amount = " bump_size " + sdl_number(bump.size);
    const std::string image = "image_map {";
    if (!bump.normal_map.empty()) {
        const auto entry = [&](std::size_t i) {
            PovContext sub = ctx;
            sub.where = ctx.where + "/normal_map/" + std::to_string(i);
            return normal_body(*bump.normal_map[i].normal, reg, sub, &h);
        };
        if (h.style == MapStyle::List) {
            std::string entries;
            for (std::size_t i = 0; i < bump.normal_map.size(); ++i)
                entries += std::string(i ? ", " : " ") + "normal { " + entry(i) + " }";
            body = with_entries(body, entries);
        } else {
            check_map_length(bump.normal_map.size(), ctx.where + "/normal_map", "normal_map");
            body += " normal_map {";
            for (std::size_t i = 0; i < bump.normal_map.size(); ++i)
                body += " [" + sdl_number(bump.normal_map[i].value) + " " + entry(i) + "]";
            body += " }";
        }
    } else if (body.compare(0, image.size(), image) == 0) {
        // The image emitter's block with the bump keyword; its texture-surface matrix, if any,
        // follows the block and has no braces, so the last one closes it.
        body.replace(0, image.size(), "bump_map {");
        body.insert(body.rfind('}'), amount.substr(1) + " ");
    } else {
        if (h.style == MapStyle::Direct)
            throw InputError(ctx.where + ": pattern '" + h.pattern.type +
                             "' has no POV-Ray normal form");
        body += amount + " accuracy " + sdl_number(bump.step);
        if (!bump.slope_map.empty()) {
            check_map_length(bump.slope_map.size(), ctx.where + "/slope_map", "slope_map");
            body += " slope_map {";
            for (const SlopeEntry& e : bump.slope_map)
                body += " [" + sdl_number(e.value) + " <" + sdl_number(e.height) + ", " +
                        sdl_number(e.slope) + ">]";
            body += " }";
        }
    }
    // uv-mapped, POV-Ray reads (u, v, 0) whatever encloses the normal, as for a pigment.
    if (h.mapping == Mapping::UV) return "uv_mapping " + body + placement_sdl(h);
    return body + placement_sdl(h) + undo(outer, ctx.where);
}

// The material's bump map as a normal block (docs/povray-semantics.md 10): an image as `bump_map`
// with its mapping and filter, any other pattern as a normal pattern with its `accuracy` and
// `slope_map` (POV-Ray's bumps, dents, wrinkles, ripples and waves then take their own
// perturbation, which the native side's PovNormalForm matches), a normal_map as one. POV-Ray
// knows only its own methods, so a bump with Blinn's method is written as POV-Ray's with a
// comment saying so (the two differ; docs/povray-mapping.md).
std::string normal_sdl(const MaterialDesc& m, const Registry& reg, const PovContext& ctx,
                       const PatternBinding* outer) {
    if (!m.normal) return "";
    PovContext nctx = ctx;
    nctx.where = ctx.scene.source + ": /materials/" + m.name + "/normal";
    const std::string note =
        m.normal->method == BumpMethod::Blinn
            ? "  // Specula's Blinn method has no POV-Ray form: POV-Ray's own method instead"
            : "";
    return "\nnormal { " + normal_body(*m.normal, reg, nctx, outer) + " }" + note;
}

std::string indent(const std::string& text, const std::string& by) {
    std::string out = by;
    for (char c : text) {
        out += c;
        if (c == '\n') out += by;
    }
    return out;
}

// The inside of a texture block (a TEXTURE_BODY in POV-Ray's grammar: what a texture_map
// entry holds without the `texture` keyword), unindented.
std::string texture_body(const MaterialDesc& m, const Registry& reg, const PovContext& ctx,
                         const PatternBinding* outer) {
    if (transparency_in_pigment(m) && m.terms.size() > 0) {
        // Each entry's filter and transmit written with its colour: the finish is the same for
        // all (filter and transmit are pigment keywords), taken from the first entry's.
        const PatternBinding& b = **std::get_if<BindingPtr>(&m.color);
        std::vector<std::string> suffixes;
        std::string finish;
        for (std::size_t i = 0; i < b.map.size(); ++i) {
            MaterialDesc one = m;
            for (PluginUse& t : one.terms)
                if (t.type == "transparent")
                    for (const char* name : {"filter", "transmit"})
                        if (const PatternBinding* tb = t.params.binding(name))
                            t.params.set_unchecked(name, tb->map[i].out.x);
            std::string f, pigment;
            term_text(one, reg, ctx, f, pigment);
            if (i == 0) finish = f;
            suffixes.push_back(pigment);
        }
        return render_template(builtin_template("texture.pov"),
                               {{"pigment", pigment_sdl(m, "", reg, ctx, outer, suffixes)},
                                {"normal", normal_sdl(m, reg, ctx, outer)},
                                {"terms", finish.substr(3)}},
                               "texture.pov");
    }
    // The first term input bound to a pattern becomes the outermost texture pattern.
    for (std::size_t ti = 0; ti < m.terms.size(); ++ti) {
        const PluginUse& t = m.terms[ti];
        for (const auto& [name, v] : t.params.values()) {
            const PatternBinding* b = t.params.binding(name);
            if (!b) continue;
            const std::string at =
                ctx.scene.source + ": /materials/" + m.name + "/" + t.type + "/" + name;
            const TermPlugin* plugin = reg.find<TermPlugin>(t.type);
            const ParamSpec* spec = plugin ? plugin->info().schema.find(name) : nullptr;
            if (b->style == MapStyle::Direct)
                throw InputError(at + ": pattern '" + b->pattern.type +
                                 "' gives a colour of its own; POV-Ray can express it as the "
                                 "material's colour only");
            if (b->mapping == Mapping::UV)
                throw InputError(at +
                                 ": a uv-mapped pattern on a term input has no POV-Ray form "
                                 "here yet (the material's colour can be uv-mapped)");
            const bool mapped = b->style == MapStyle::Blend || b->style == MapStyle::Average;
            if (mapped && spec && !spec->blends_linearly)
                throw InputError(at + ": POV-Ray blends lit textures, which equals a blend of '" +
                                 name +
                                 "' only for inputs the lit colour is linear in; use a list "
                                 "pattern (checker) for this one");
            std::string body = pattern_sdl(*b, reg, ctx), entries;
            if (mapped) {
                check_map_length(b->map.size(), at + "/map", "texture_map");
                body += "\ntexture_map {";
            }
            for (const MapEntry& e : b->map) {
                MaterialDesc one = m;
                // An entry with a pattern of its own is a patterned texture in its turn.
                const ParamValue value = e.sub                           ? ParamValue(e.sub)
                                         : b->yields == ParamType::Color ? ParamValue(e.out)
                                                                         : ParamValue(e.out.x);
                one.terms[ti].params.set_unchecked(name, value);
                const std::string inner = texture_body(one, reg, ctx, b);
                if (b->style == MapStyle::List)
                    entries += "\ntexture {\n" + indent(inner, "  ") + "\n}";
                else
                    body += "\n  [" + sdl_number(e.value) + "\n" + indent(inner, "    ") + "\n  ]";
            }
            if (b->style == MapStyle::List) body = with_entries(body, entries);
            if (mapped) body += "\n}";
            const std::string place = placement_sdl(*b) + undo(outer, at);
            return body + (place.empty() ? "" : "\n" + place.substr(1));
        }
    }
    std::string finish, pigment;
    term_text(m, reg, ctx, finish, pigment);
    return render_template(builtin_template("texture.pov"),
                           {{"pigment", pigment_sdl(m, pigment, reg, ctx, outer)},
                            {"normal", normal_sdl(m, reg, ctx, outer)},
                            {"terms", finish.substr(3)}},
                           "texture.pov");
}

}  // namespace

bool transparency_in_pigment(const MaterialDesc& m) {
    const BindingPtr* colour = std::get_if<BindingPtr>(&m.color);
    if (!colour || (*colour)->style == MapStyle::Direct || (*colour)->mapping == Mapping::UV ||
        nested(**colour))
        return false;
    bool any = false;
    for (const PluginUse& t : m.terms)
        for (const auto& [name, v] : t.params.values()) {
            const PatternBinding* b = t.params.binding(name);
            if (!b) continue;
            if (t.type != "transparent" || (name != "filter" && name != "transmit") ||
                !parallel(*b, **colour))
                return false;
            any = true;
        }
    return any;
}

std::string pattern_sdl(const PatternBinding& b, const Registry& reg, const PovContext& ctx) {
    const PovPlugin p = require_pov_plugin(reg, PluginKind::Pattern, b.pattern.type, ctx.where);
    return p.impl.emit(p.info, b.pattern.params, ctx);
}

std::string texture_sdl(const MaterialDesc& m, const Registry& reg, const PovContext& ctx) {
    return "texture {\n" + indent(texture_body(m, reg, ctx, nullptr), "  ") + "\n}";
}

}  // namespace specula
