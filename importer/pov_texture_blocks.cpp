// SPDX-License-Identifier: Apache-2.0
// Textures in POV-Ray's language: a texture's pigment, normal and finish (its layers when
// several follow each other), a patterned texture (a list pattern's textures, or a pattern
// with a texture_map), and the material that holds a texture and an interior, each starting
// from an identifier of its kind when one comes first (docs/povray-import.md).
#include "importer/pov_keywords.h"
#include "importer/pov_parser.h"

namespace specula::pov {

void settle_steps(TextureLayer& l, const std::vector<Step>& steps) {
    if (l.pigment && l.pigment->pattern)
        l.pigment->pattern->transform.insert(l.pigment->pattern->transform.end(), steps.begin(),
                                             steps.end());
    if (l.normal && !l.normal->pattern.name.empty())
        l.normal->pattern.transform.insert(l.normal->pattern.transform.end(), steps.begin(),
                                           steps.end());
}

Texture Parser::texture(const Token& k) {
    expect_open("texture");
    return texture_body(k, "}");
}

Texture Parser::texture_body(const Token& k, const char* close) {
    Texture tx;
    TextureLayer layer;
    layer.at = k.at;
    bool first = true, from_identifier = false, uv = false;
    for (;;) {
        const Token t = next();
        if (t.symbol(close)) break;
        const bool at_start = first;
        first = false;
        if (at_start && copy_identifier(t, tx)) {
            from_identifier = true;
            continue;
        }
        // What follows an identifier modifies its top layer (or all layers, for transforms).
        TextureLayer& target = from_identifier && !tx.layers.empty() ? tx.layers.back() : layer;
        if (t.word("uv_mapping")) {
            uv = true;
        } else if (t.word("pigment") || t.word("normal")) {
            if (target.pattern)
                unsupported(t, "a " + t.text + " on a patterned texture (give it to its textures)");
            // The block modifies the layer's pigment or normal as it stands, moved by the
            // steps read so far; the steps read later move it too.
            settle_steps(target, target.transform);
            target.transform.clear();
            if (t.text == "pigment")
                target.pigment = pigment(t, target.pigment ? &*target.pigment : nullptr);
            else
                target.normal = normal(t, target.normal ? &*target.normal : nullptr);
        } else if (t.word("finish")) {
            target.finish = finish(t, target.finish ? &*target.finish : nullptr);
        } else if (transform_step(target.transform, t)) {
            if (from_identifier) {
                const Step s = target.transform.back();
                target.transform.pop_back();
                for (TextureLayer& l : tx.layers)
                    l.transform.push_back(s);
            }
        } else if (!from_identifier && !target.pattern && !target.pigment && !target.normal &&
                   !target.finish && t.kind == Token::Kind::Identifier &&
                   pattern_names().count(t.text)) {
            texture_pattern(target, t);
        } else if (target.pattern && t.word("texture")) {
            if (list_entries(target.pattern->name) == 0)
                expected(t,
                         "a texture_map: only checker, hexagon and brick take textures in a "
                         "list");
            if (int(target.entries.size()) == list_entries(target.pattern->name))
                expected(t, "no more than " + std::to_string(list_entries(target.pattern->name)) +
                                " textures after " + target.pattern->name);
            target.entries.emplace_back(double(target.entries.size()),
                                        std::make_shared<const Texture>(texture(t)));
        } else if (target.pattern && t.word("texture_map")) {
            texture_map(target, t);
        } else if (target.pattern && pattern_modifier(*target.pattern, t)) {
        } else if (t.word("texture_map") || t.word("material_map") || t.word("image_pattern")) {
            unsupported(t, "a patterned texture ('" + t.text + "')");
        } else {
            expected(t, "pigment, normal, finish, a transformation or '}' in a texture");
        }
    }
    if (!from_identifier) tx.layers.push_back(layer);
    for (const TextureLayer& l : tx.layers)
        if (l.pattern && l.entries.empty())
            throw SyntaxError(l.pattern->at,
                              "a patterned texture needs its textures (a list or "
                              "a texture_map)");
    // A texture's uv_mapping maps each of its patterns.
    if (uv)
        for (TextureLayer& l : tx.layers) {
            if (l.pigment && l.pigment->pattern) l.pigment->pattern->uv = true;
            if (l.normal) l.normal->pattern.uv = true;
            if (l.pattern) l.pattern->uv = true;
        }
    return tx;
}

void Parser::texture_pattern(TextureLayer& layer, const Token& t) {
    Pattern p = pattern_start(t, nullptr);
    p.list = list_entries(t.text) > 0;
    layer.pattern = std::move(p);
}

void Parser::texture_map(TextureLayer& layer, const Token& k) {
    if (layer.pattern->list) expected(k, "the textures of " + layer.pattern->name + " in a list");
    expect_open("texture_map");
    for (;;) {
        const Token t = next();
        if (t.symbol("}")) break;
        if (!t.symbol("[")) expected(t, "'[' of a texture_map entry, or '}'");
        // POV-Ray keeps map values in single precision.
        const double v = double(float(number()));
        if (peek().symbol(",")) next();
        layer.entries.emplace_back(v, std::make_shared<const Texture>(texture_body(t, "]")));
        if (layer.entries.size() > 256)
            throw SyntaxError(t.at, "a texture_map has at most 256 entries in POV-Ray");
    }
    if (layer.entries.empty()) throw SyntaxError(k.at, "a texture_map needs at least one entry");
}

Material Parser::material(const Token& k) {
    expect_open("material");
    Material m;
    m.at = k.at;
    bool first = true;
    for (;;) {
        const Token t = next();
        if (t.symbol("}")) return m;
        const bool at_start = first;
        first = false;
        if (at_start && copy_identifier(t, m)) {
            m.at = k.at;
            continue;
        }
        if (t.word("texture")) {
            Texture tx = texture(t);
            while (peek().word("texture")) {
                const Token more = next();
                Texture l = texture(more);
                tx.layers.insert(tx.layers.end(), l.layers.begin(), l.layers.end());
            }
            m.texture = std::move(tx);
        } else if (t.word("interior")) {
            m.interior = interior(t);
        } else if (t.word("translate") || t.word("rotate") || t.word("scale") || t.word("matrix")) {
            if (!m.texture) expected(t, "a texture before a transformation in a material");
            std::vector<Step> steps;
            transform_step(steps, t);
            for (TextureLayer& l : m.texture->layers)
                l.transform.push_back(steps.back());
        } else {
            expected(t, "texture, interior, a transformation or '}' in a material");
        }
    }
}

}  // namespace specula::pov
