// SPDX-License-Identifier: Apache-2.0
#include "importer/pov_to_specula.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "materials/mapping/pattern.h"
#include "materials/model/plugin.h"
#include "translator/conventions.h"

namespace specula::pov {
namespace {

using json = nlohmann::json;

json rgb(const std::array<double, 5>& c) {
    return json::array({c[0], c[1], c[2]});
}
json rgb3(const std::array<double, 3>& c) {
    return json::array({c[0], c[1], c[2]});
}
bool any3(const std::array<double, 3>& c) {
    return c[0] != 0 || c[1] != 0 || c[2] != 0;
}

// A POV-Ray step in Specula's frame (translator/conventions.h, backwards).
json step(const Step& s) {
    const glm::dvec3 v(s.m[0], s.m[1], s.m[2]);
    switch (s.kind) {
        case Step::Kind::Translate: {
            const glm::dvec3 t = from_pov(v);
            return {{"translate", json::array({t.x, t.y, t.z})}};
        }
        case Step::Kind::Rotate: {
            const glm::dvec3 r = rotation_from_pov(v);
            return {{"rotate", json::array({r.x, r.y, r.z})}};
        }
        case Step::Kind::Scale:  // a per-axis scale is the same in both frames
            return {{"scale", json::array({v.x, v.y, v.z})}};
        case Step::Kind::Matrix: {
            const std::array<double, 12> m = matrix_from_pov(s.m);
            return {{"matrix", json(std::vector<double>(m.begin(), m.end()))}};
        }
        case Step::Kind::Warp:  // the amount per axis of POV-Ray's frame, as Specula reads it
            return {{"warp",
                     {{"turbulence", json::array({v.x, v.y, v.z})},
                      {"octaves", int(s.m[3])},
                      {"omega", s.m[4]},
                      {"lambda", s.m[5]}}}};
    }
    return {};
}

json steps(const std::vector<Step>& a, const std::vector<Step>& b) {
    json out = transform_json(a);
    for (const Step& s : b)
        out.push_back(step(s));
    return out;
}

// The keys a material takes from an interior, which no texture sets.
constexpr const char* kInteriorKeys[] = {
    "ior",      "fade_distance", "fade_power",        "fade_color",
    "caustics", "dispersion",    "dispersion_samples"};

// A pigment's pattern with its colour map: the one written, or the pattern's own in POV-Ray
// (bozo, wood, ...) from `maps`; the other patterns show a grey ramp without one.
Pattern with_default_map(Pattern p, const DefaultMaps& maps) {
    if (!p.map.empty()) return p;
    static const std::set<std::string> own = {"bozo",   "marble",  "wood",    "agate",
                                              "radial", "checker", "hexagon", "brick"};
    if (!own.count(p.name)) return p;
    if (maps) p.map = maps(p.name);
    if (p.map.empty())
        throw SyntaxError(p.at, "the default colour map of '" + p.name +
                                    "' is not supported by import" +
                                    (maps ? "" : " without POV-Ray to measure it from"));
    return p;
}

// The pattern binding for a POV-Ray pattern, its map giving component `c` of each entry's
// colour (-1: the rgb colour), with the texture's own steps after the pattern's.
// An image's keys, as image_map or bump_map gave them.
json image_keys(const Pattern& p) {
    json j = {{"pattern", "image"}};
    for (const auto& [k, v] : p.strings)
        j[k] = k == "once" ? json(true) : json(v);
    if (p.uv) j["mapping"] = "uv";
    return j;
}

// A pattern's keys without its map: the plugin, its keywords, wave, mapping and placement.
json pattern_keys(const Pattern& p, const std::vector<Step>& outer, const Registry& reg) {
    const std::string plugin = p.name == "bozo" ? "noise" : p.name;
    const PatternPlugin* pp = reg.find<PatternPlugin>(plugin);
    if (!pp) throw SyntaxError(p.at, "the pattern '" + p.name + "' is not supported by import");
    const ParamSchema& schema = pp->info().schema;
    json j = {{"pattern", plugin}};
    if (schema.find("noise")) j["noise"] = "povray";
    for (const auto& [key, v] : p.numbers) {
        if (!schema.find(key))
            throw SyntaxError(
                p.at, "'" + key + "' on the pattern '" + p.name + "' is not supported by import");
        if (key == "direction") {
            const glm::dvec3 d = from_pov({v.v[0], v.v[1], v.v[2]});
            j[key] = json::array({d.x, d.y, d.z});
        } else if (key == "solid") {
            j[key] = v.v[0] != 0;
        } else if (v.size == 1) {
            j[key] = v.v[0];
        } else if (key == "form" || key == "brick_size") {
            j[key] = json::array({v.v[0], v.v[1], v.v[2]});
        } else {
            // A vector amount acts per axis of POV-Ray's frame, as the plugins read it.
            j[key] = json::array({v.v[0], v.v[1], v.v[2]});
        }
    }
    if (!p.wave.empty()) {
        j["wave"] = p.wave;
    }
    if (p.uv) j["mapping"] = "uv";
    const json t = steps(p.transform, outer);
    if (!t.empty()) j["transform"] = t;
    return j;
}

// Whether POV-Ray moves the point of p's map entries by p's turbulence: every pattern but
// marble and wood, whose turbulence is part of their value.
bool turbulent(const Pattern& p) {
    const auto t = p.numbers.find("turbulence");
    if (t == p.numbers.end() || p.name == "marble" || p.name == "wood") return false;
    return t->second.v[0] != 0 || t->second.v[1] != 0 || t->second.v[2] != 0;
}

// Whether p's steps hold a warp.
bool warped(const Pattern& p) {
    return std::any_of(p.transform.begin(), p.transform.end(),
                       [](const Step& s) { return s.kind == Step::Kind::Warp; });
}

// The steps `own` then `outer`, as a sub-pattern placed within a pattern sees them.
std::vector<Step> steps_after(const std::vector<Step>& own, const std::vector<Step>& outer) {
    std::vector<Step> all = own;
    all.insert(all.end(), outer.begin(), outer.end());
    return all;
}

json binding(const Pattern& p, int c, const std::vector<Step>& outer, const Registry& reg,
             const DefaultMaps& maps) {
    if (p.name == "image") {
        if (c >= 0) throw SyntaxError(p.at, "an image's filter or transmit channel");
        json j = image_keys(p);
        const json t = steps(p.transform, outer);
        if (!t.empty()) j["transform"] = t;
        return j;
    }
    json j = pattern_keys(p, outer, reg);
    json map = json::array();
    std::vector<MapEntry> entries = p.map;
    if (entries.empty())  // no colour map: POV-Ray's grey ramp (the patterns with own maps
                          // have theirs filled in by with_default_map)
        entries = {MapEntry{0, {0, 0, 0, 0, 0}}, MapEntry{1, {1, 1, 1, 0, 0}}};
    const std::vector<Step> around = steps_after(p.transform, outer);
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const MapEntry& e = entries[i];
        const Pigment* sub = i < p.pigments.size() ? p.pigments[i].get() : nullptr;
        json out;
        if (sub && sub->pattern) {
            // A pigment of its own, read at the point the pattern saw: its steps, then the
            // pattern's. POV-Ray's turbulence would move that point too.
            if (turbulent(p))
                throw SyntaxError(sub->at,
                                  "a pattern in the map of a turbulent pattern is not "
                                  "supported by import (POV-Ray reads it at the turbulent point)");
            if (p.uv)
                throw SyntaxError(sub->at,
                                  "a pattern in the map of a uv-mapped pattern is not supported "
                                  "by import (POV-Ray reads it at (u, v, 0))");
            out = binding(with_default_map(*sub->pattern, maps), c, around, reg, maps);
        } else {
            const std::array<double, 5>& colour = sub ? sub->colour : e.colour;
            out = c < 0 ? rgb(colour) : json(colour[std::size_t(c)]);
        }
        if (p.list)
            map.push_back(out);
        else
            map.push_back(json::array({e.value, out}));
    }
    j["map"] = map;
    return j;
}

// The values channel c (3 filter, 4 transmit) of p's map takes, at every depth of its
// pigments. An image adds none: what it lets through is its own (a `once` image's outside).
void channel_values(const Pattern& p, int c, const DefaultMaps& maps, std::vector<double>& out) {
    if (p.name == "image") return;
    for (std::size_t i = 0; i < p.map.size(); ++i) {
        const Pigment* sub = i < p.pigments.size() ? p.pigments[i].get() : nullptr;
        if (sub && sub->pattern) {
            channel_values(with_default_map(*sub->pattern, maps), c, maps, out);
        } else {
            out.push_back(sub ? sub->colour[std::size_t(c)] : p.map[i].colour[std::size_t(c)]);
        }
    }
}

// A normal block as a material's "normal" on POV-Ray's method: the pattern's keywords as for
// a pigment (bozo and spotted are the noise plugin; bumps, dents, wrinkles, ripples and waves
// bring their own perturbations), its amount as bump_size, `accuracy` as the step, with the
// texture's own steps after the pattern's.
json normal_binding(const Normal& n, const std::vector<Step>& outer, const Registry& reg) {
    const Pattern& p = n.pattern;
    if (p.name.empty()) throw SyntaxError(n.at, "a 'normal' without a pattern");
    if (p.name == "image") {  // bump_map: the height is the image's grey
        json j = image_keys(p);
        j["bump_size"] = n.bump_size;
        j["method"] = "povray";
        const json t = steps(p.transform, outer);
        if (!t.empty()) j["transform"] = t;
        return j;
    }
    const std::string plugin = p.name == "bozo" || p.name == "spotted" ? "noise" : p.name;
    const PatternPlugin* pp = reg.find<PatternPlugin>(plugin);
    // A list pattern or an average is a normal only with its normals.
    const MapStyle style = pp ? pp->info().pattern.style : MapStyle::Direct;
    const bool list =
        (style == MapStyle::List || style == MapStyle::Average) && !n.normal_map.empty();
    if (!pp || (style != MapStyle::Blend && !list))
        throw SyntaxError(p.at, "the normal '" + p.name + "' is not supported by import");
    const ParamSchema& schema = pp->info().schema;
    json j = {{"pattern", plugin}, {"method", "povray"}, {"bump_size", n.bump_size}};
    if (schema.find("noise")) j["noise"] = "povray";
    for (const auto& [key, v] : p.numbers) {
        if (key == "accuracy") {
            j["step"] = v.v[0];
        } else if (!schema.find(key)) {
            throw SyntaxError(
                p.at, "'" + key + "' on the normal '" + p.name + "' is not supported by import");
        } else if (key == "direction") {
            const glm::dvec3 d = from_pov({v.v[0], v.v[1], v.v[2]});
            j[key] = json::array({d.x, d.y, d.z});
        } else if (v.size == 1) {
            j[key] = v.v[0];
        } else {
            j[key] = json::array({v.v[0], v.v[1], v.v[2]});
        }
    }
    if (!p.wave.empty()) {
        j["wave"] = p.wave;
    }
    // POV-Ray ignores a slope_map on the patterns with a normal of their own.
    const bool own_normal = pp->create(validate_params(schema, {}, ""))->pov_normal() != nullptr;
    if (!n.slope_map.empty() && !own_normal) {
        json map = json::array();
        for (const SlopeEntry& e : n.slope_map)
            map.push_back(json::array({e.value, json::array({e.height, e.slope})}));
        j["slope_map"] = map;
    }
    if (p.uv) j["mapping"] = "uv";
    const json t = steps(p.transform, outer);
    if (!t.empty()) j["transform"] = t;
    if (!n.normal_map.empty()) {
        // The entries perturb, each read at the point the pattern saw: their steps, then the
        // pattern's; the pattern's own amount, accuracy and slope_map do nothing then.
        if (turbulent(p))
            throw SyntaxError(n.at,
                              "a normal_map of a turbulent pattern is not supported by import "
                              "(POV-Ray reads its normals at the turbulent point)");
        for (const char* k : {"bump_size", "step", "slope_map"})
            j.erase(k);
        const std::vector<Step> around = steps_after(p.transform, outer);
        json map = json::array();
        for (const auto& [value, sub] : n.normal_map) {
            const json e = normal_binding(*sub, around, reg);
            map.push_back(pp->info().pattern.style == MapStyle::List ? e : json::array({value, e}));
        }
        j["normal_map"] = map;
    }
    return j;
}

json finish_terms(json m, const Finish& f) {
    // POV-Ray ignores a film whose amount is not positive.
    if (f.irid > 0) {
        m["irid"] = f.irid;
        if (f.irid_thickness != 0) m["irid_thickness"] = f.irid_thickness;
        if (f.irid_turbulence != 0) m["irid_turbulence"] = f.irid_turbulence;
    }
    if (any3(f.ambient)) m["ambient"] = {{"ka", rgb3(f.ambient)}};
    if (f.diffuse != 0 || f.diffuse_back != 0) {
        json d = {{"kd", f.diffuse}};
        if (f.brilliance != 1) d["brilliance"] = f.brilliance;
        if (f.diffuse_albedo) d["albedo"] = true;
        if (f.diffuse_back != 0) d["kd_back"] = f.diffuse_back;
        if (f.crand != 0) d["crand"] = f.crand;
        m["lambert"] = d;
    }
    if (f.phong != 0) {
        json p = {{"ks", f.phong}, {"ns", ns_from_phong_size(f.phong_size)}};
        if (f.metallic != 0) p["metallic"] = f.metallic;
        if (f.phong_albedo) p["albedo"] = true;
        m["phong"] = p;
    }
    if (f.specular != 0) {
        if (f.roughness == 0)
            throw SyntaxError(f.at, "'specular' with roughness 0 is not supported by import");
        json s = {{"ks", f.specular}, {"ns", blinn_ns_from_roughness(f.roughness)}};
        if (f.metallic != 0) s["metallic"] = f.metallic;
        if (f.specular_albedo) s["albedo"] = true;
        m["blinn_phong"] = s;
    }
    const ReflectionBlock& r = f.reflection;
    if (any3(r.max) || any3(r.min)) {
        json mr = {{"kr", rgb3(r.max)}, {"kr_min", rgb3(r.min)}};
        if (r.fresnel) mr["fresnel"] = true;
        if (r.falloff != 1) mr["falloff"] = r.falloff;
        if (r.exponent != 1) mr["exponent"] = r.exponent;
        if (r.metallic != 0) mr["metallic"] = r.metallic;
        m["mirror"] = mr;
    }
    if (any3(f.emission)) m["emission"] = {{"ke", rgb3(f.emission)}};
    return m;
}

json layer_material(const TextureLayer& l, const Interior* in, const Registry& reg,
                    const DefaultMaps& maps, const std::vector<Step>& outer = {});

// A term a texture of a patterned texture leaves out, as the same term at zero, so that the
// textures can be told apart by their values alone.
json zero_term(const std::string& term, json like) {
    static const std::map<std::string, std::vector<std::string>> coefficients = {
        {"ambient", {"ka"}},
        {"emission", {"ke"}},
        {"lambert", {"kd"}},
        {"phong", {"ks"}},
        {"blinn_phong", {"ks"}},
        {"mirror", {"kr", "kr_min"}},
        {"transparent", {"filter", "transmit"}}};
    const auto it = coefficients.find(term);
    if (it == coefficients.end() || !like.is_object()) return nullptr;
    for (const std::string& k : it->second)
        like[k] = like.contains(k) && like[k].is_array() ? json::array({0.0, 0.0, 0.0}) : json(0.0);
    return like;
}

// The value a texture's material leaves out when it is the default (finish_terms), which a
// patterned texture's other textures may set.
json omitted(const std::string& path) {
    static const std::map<std::string, json> d = {{"/lambert/brilliance", 1.0},
                                                  {"/lambert/albedo", false},
                                                  {"/lambert/kd_back", 0.0},
                                                  {"/lambert/crand", 0.0},
                                                  {"/phong/metallic", 0.0},
                                                  {"/phong/albedo", false},
                                                  {"/blinn_phong/metallic", 0.0},
                                                  {"/blinn_phong/albedo", false},
                                                  {"/mirror/fresnel", false},
                                                  {"/mirror/falloff", 1.0},
                                                  {"/mirror/exponent", 1.0},
                                                  {"/mirror/metallic", 0.0},
                                                  {"/transparent/conserve_energy", false},
                                                  {"/irid", 0.0},
                                                  {"/irid_thickness", 0.0},
                                                  {"/irid_turbulence", 0.0}};
    const auto it = d.find(path);
    return it == d.end() ? json(nullptr) : it->second;
}

// What a texture_map blends: POV-Ray mixes the textures' shaded colours, Specula the inputs
// it binds, which agree where the colour is affine in each input and no two of them that
// vary multiply each other.
bool blends_linearly(const std::vector<std::string>& varying) {
    static const std::set<std::string> linear = {
        "/lambert/kd",  "/phong/ks",  "/blinn_phong/ks",     "/ambient/ka",
        "/emission/ke", "/mirror/kr", "/transparent/filter", "/transparent/transmit"};
    bool colour = false, scales_colour = false;
    for (const std::string& v : varying) {
        if (v == "/color") {
            colour = true;
        } else if (!linear.count(v)) {
            return false;
        } else if (v == "/lambert/kd" || v == "/ambient/ka" || v == "/transparent/filter") {
            scales_colour = true;
        }
    }
    return !(colour && scales_colour);
}

// The materials of a patterned texture's textures made one: where they agree the value stays,
// where they differ the input follows the pattern, with a map of their values.
json merge(const std::vector<json>& subs, const std::string& path, const Pattern& p,
           const std::vector<double>& values, const json& keys, std::vector<std::string>& varying) {
    bool same = true;
    for (const json& m : subs)
        same = same && m == subs[0];
    if (same) return subs[0];
    const bool objects = std::all_of(subs.begin(), subs.end(), [](const json& m) {
        return m.is_object() && !m.contains("pattern");
    });
    if (objects) {
        std::set<std::string> names;
        for (const json& m : subs)
            for (const auto& [k, v] : m.items())
                names.insert(k);
        json out = json::object();
        for (const std::string& k : names) {
            std::vector<json> parts;
            const json* like = nullptr;
            for (const json& m : subs)
                if (m.contains(k)) like = &m[k];
            for (const json& m : subs) {
                if (m.contains(k)) {
                    parts.push_back(m[k]);
                    continue;
                }
                json z = omitted(path + "/" + k);
                if (z.is_null() && path.empty()) z = zero_term(k, *like);
                if (z.is_null())
                    throw SyntaxError(p.at, "the textures of this patterned texture differ in '" +
                                                path + "/" + k +
                                                "', which one of them leaves out and Specula "
                                                "cannot set to nothing");
                parts.push_back(z);
            }
            out[k] = merge(parts, path + "/" + k, p, values, keys, varying);
        }
        return out;
    }
    for (const json& m : subs)
        if (!(m.is_number() || (m.is_array() && m.size() == 3)))
            throw SyntaxError(p.at, "the textures of this patterned texture differ in '" + path +
                                        "', which Specula cannot bind to the pattern (a "
                                        "pattern in each, or a setting that is not a number "
                                        "or a colour)");
    varying.push_back(path);
    json b = keys;
    json map = json::array();
    for (std::size_t i = 0; i < subs.size(); ++i)
        map.push_back(p.list ? subs[i] : json::array({values[i], subs[i]}));
    b["map"] = map;
    return b;
}

json patterned_material(const TextureLayer& l, const Registry& reg, const DefaultMaps& maps,
                        const std::vector<Step>& outer) {
    const Pattern& p = *l.pattern;
    if (p.list && int(l.entries.size()) != (p.name == "hexagon" ? 3 : 2))
        throw SyntaxError(
            p.at, "'" + p.name + "' takes " + (p.name == "hexagon" ? "3" : "2") + " textures");
    // The patterned texture's own steps move its pattern and its textures alike.
    std::vector<Step> all = l.transform;
    all.insert(all.end(), outer.begin(), outer.end());
    std::vector<json> subs;
    std::vector<double> values;
    for (const auto& [v, t] : l.entries) {
        if (t->layers.size() != 1)
            throw SyntaxError(p.at,
                              "a layered texture within a patterned texture is not "
                              "supported by import");
        const TextureLayer& e = t->layers[0];
        if ((turbulent(p) || warped(p)) &&
            ((e.pigment && e.pigment->pattern) || e.normal || e.pattern))
            throw SyntaxError(p.at,
                              "a patterned texture within a turbulent pattern's textures is not "
                              "supported by import (POV-Ray reads it at the turbulent point)");
        subs.push_back(layer_material(e, nullptr, reg, maps, all));
        values.push_back(v);
    }
    std::vector<std::string> varying;
    const json keys = pattern_keys(p, all, reg);
    json m = merge(subs, "", p, values, keys, varying);
    if (!p.list && !blends_linearly(varying)) {
        std::string what;
        for (const std::string& v : varying)
            what += (what.empty() ? "" : ", ") + v;
        throw SyntaxError(p.at, "a texture_map whose textures differ in " + what +
                                    " is not supported by import: POV-Ray blends the textures' "
                                    "colours, Specula the inputs, and these do not blend alike");
    }
    return m;
}

// One texture layer as a material; `interior` adds the solid's keys; `outer`, the steps of the
// patterned textures it stands in, moves its patterns after its own.
json layer_material(const TextureLayer& l, const Interior* in, const Registry& reg,
                    const DefaultMaps& maps, const std::vector<Step>& outer) {
    if (l.pattern) {
        json m = patterned_material(l, reg, maps, outer);
        if (in) {  // the interior's keys, which no texture sets
            const json solid = layer_material(TextureLayer{}, in, reg, maps);
            for (const char* k : kInteriorKeys)
                if (solid.contains(k)) m[k] = solid[k];
        }
        return m;
    }
    std::vector<Step> steps_out = l.transform;
    steps_out.insert(steps_out.end(), outer.begin(), outer.end());
    json m = json::object();
    const Pigment pg = l.pigment ? *l.pigment : Pigment{};
    double filter = 0, transmit = 0;
    json filter_j, transmit_j;
    if (pg.pattern) {
        const Pattern p = with_default_map(*pg.pattern, maps);
        m["color"] = binding(p, -1, steps_out, reg, maps);
        // A channel the map holds at one value, at every depth, is that value, not a binding.
        const auto one_value = [&](int c, double& value) {
            std::vector<double> all;
            channel_values(p, c, maps, all);
            value = all.empty() ? 0.0 : all[0];
            return std::all_of(all.begin(), all.end(), [&](double x) { return x == value; });
        };
        if (!one_value(3, filter)) filter_j = binding(p, 3, steps_out, reg, maps);
        if (!one_value(4, transmit)) transmit_j = binding(p, 4, steps_out, reg, maps);
    } else {
        m["color"] = rgb(pg.colour);
        filter = pg.colour[3];
        transmit = pg.colour[4];
    }
    if (l.normal) m["normal"] = normal_binding(*l.normal, steps_out, reg);
    const Finish f = l.finish ? *l.finish : Finish{};
    m = finish_terms(m, f);
    if (filter != 0 || transmit != 0 || !filter_j.is_null() || !transmit_j.is_null()) {
        json t = {{"filter", filter_j.is_null() ? json(filter) : filter_j},
                  {"transmit", transmit_j.is_null() ? json(transmit) : transmit_j}};
        if (f.conserve_energy) t["conserve_energy"] = true;
        m["transparent"] = t;
    }
    if (in) {
        if (in->ior != 1) m["ior"] = in->ior;
        if (in->fade_distance != 0) m["fade_distance"] = in->fade_distance;
        if (in->fade_power != 0) m["fade_power"] = in->fade_power;
        if (any3(in->fade_colour)) m["fade_color"] = rgb3(in->fade_colour);
        if (in->caustics != 0) m["caustics"] = in->caustics;
        if (in->dispersion != 1) m["dispersion"] = in->dispersion;
        if (in->dispersion_samples != 7) m["dispersion_samples"] = in->dispersion_samples;
    }
    return m;
}

std::map<std::string, json> texture_materials(const std::string& name, const Texture& t,
                                              const Interior* in, const Registry& reg,
                                              const DefaultMaps& maps) {
    std::map<std::string, json> out;
    if (t.layers.size() == 1) {
        out[name] = layer_material(t.layers[0], in, reg, maps);
        return out;
    }
    json layers = json::array();
    for (std::size_t i = 0; i < t.layers.size(); ++i) {
        const std::string ln =
            name + "-layer" + std::to_string(i);  // no POV-Ray identifier has a -
        out[ln] = layer_material(t.layers[i], nullptr, reg, maps);
        layers.push_back(ln);
    }
    json m = {{"layers", layers}};
    if (in) {
        // The interior belongs to the stack, not to a layer.
        const json solid = layer_material(TextureLayer{}, in, reg, maps);
        for (const char* k : kInteriorKeys)
            if (solid.contains(k)) m[k] = solid[k];
    }
    out[name] = m;
    return out;
}

}  // namespace

json transform_json(const std::vector<Step>& steps) {
    json out = json::array();
    for (const Step& s : steps)
        out.push_back(step(s));
    return out;
}

bool is_material_item(const Value& v) {
    return std::holds_alternative<Texture>(v) || std::holds_alternative<Material>(v) ||
           std::holds_alternative<Pigment>(v) || std::holds_alternative<Finish>(v) ||
           std::holds_alternative<Interior>(v);
}

std::map<std::string, nlohmann::json> to_specula(const std::string& name, const Value& item,
                                                 const Registry& reg, const DefaultMaps& maps) {
    if (const Texture* t = std::get_if<Texture>(&item))
        return texture_materials(name, *t, nullptr, reg, maps);
    if (const Material* m = std::get_if<Material>(&item)) {
        Texture t = m->texture ? *m->texture : Texture{{TextureLayer{}}};
        return texture_materials(name, t, m->interior ? &*m->interior : nullptr, reg, maps);
    }
    if (const Pigment* p = std::get_if<Pigment>(&item)) {
        TextureLayer l;
        l.pigment = *p;
        return {{name, layer_material(l, nullptr, reg, maps)}};
    }
    if (const Finish* f = std::get_if<Finish>(&item)) {
        TextureLayer l;
        l.finish = *f;
        return {{name, layer_material(l, nullptr, reg, maps)}};
    }
    if (const Interior* in = std::get_if<Interior>(&item)) {
        TextureLayer l;
        return {{name, layer_material(l, in, reg, maps)}};
    }
    return {};
}

}  // namespace specula::pov
