// SPDX-License-Identifier: Apache-2.0
// Pattern objects and bumps in scene files (docs/scene-format.md): read into requests, with
// their sub-patterns and normal_map entries, and validated by materials/params/binding.h.
#include <string>

#include "materials/mapping/noise.h"
#include "materials/model/scene_schema.h"
#include "sceneio/scene_reader.h"

namespace specula::sceneio_detail {

// {"pattern": name, "map": [...], "transform": [...], "mapping": "solid"|"uv", params...}
BindingPtr Reader::binding(const json& j, const std::string& ptr, const ParamSpec& target) const {
    return resolve_binding(*m_reg, target, request(j, ptr, target), m_src + ": " + ptr);
}

// A pattern object as written; a map output that is itself a pattern object is a
// sub-pattern (POV-Ray's pigment_map entry), read the same way.
BindingRequest Reader::request(const json& j, const std::string& ptr,
                               const ParamSpec& target) const {
    if (!j.contains("pattern"))
        fail(ptr, "a pattern object needs \"pattern\" (known: " +
                      m_reg->names(PluginKind::Pattern) + ")");
    BindingRequest req;
    req.pattern = string(j["pattern"], ptr + "/pattern");
    const PatternPlugin* plugin = &find_pattern(*m_reg, req.pattern, m_src + ": " + ptr);
    req.params = params(j, ptr, plugin->info().schema, {"pattern", "map", "transform", "mapping"});
    if (j.contains("transform")) pattern_transform(j["transform"], ptr + "/transform", req);
    if (j.contains("mapping")) req.mapping = mapping(j["mapping"], ptr + "/mapping");
    if (plugin->info().pattern.style == MapStyle::Direct) {
        if (j.contains("map"))
            fail(ptr + "/map", "pattern \"" + printable(req.pattern) +
                                   "\" gives a colour of its own and takes no map");
        return req;
    }
    if (!j.contains("map")) fail(ptr, "missing key \"map\"");
    const json& map = j["map"];
    if (!map.is_array() || map.empty()) fail(ptr + "/map", "expected a non-empty array");
    const bool list = plugin->info().pattern.style == MapStyle::List;
    const bool colour = target.type == ParamType::Color;
    const auto add = [&](double value, const json& v, const std::string& oat) {
        if (v.is_object()) {
            req.subs.resize(req.map.size());
            req.map.push_back({value, glm::dvec3(0.0)});
            req.subs.push_back(std::make_shared<BindingRequest>(request(v, oat, target)));
            return;
        }
        req.map.push_back({value, colour ? vec3(v, oat) : glm::dvec3(number(v, oat), 0, 0)});
        if (!req.subs.empty()) req.subs.push_back(nullptr);
    };
    for (std::size_t i = 0; i < map.size(); ++i) {
        const std::string at = ptr + "/map/" + std::to_string(i);
        if (list) {
            add(0, map[i], at);
            req.map_where.push_back({i, 0, 1});
            continue;
        }
        // [value, out], or POV-Ray's range entry [a, b, out_a, out_b]: two entries; an
        // output may be a pattern object.
        if (!map[i].is_array() || (map[i].size() != 2 && map[i].size() != 4))
            fail(at, std::string("expected [value, ") + (colour ? "colour" : "number") +
                         "] or a range [from, to, " +
                         (colour ? "colour, colour" : "number, number") +
                         "] (an output may be a pattern object), got " + shown(map[i]));
        const std::size_t n = map[i].size() / 2;  // values first, then as many outputs
        for (std::size_t k = 0; k < n; ++k) {
            add(number(map[i][k], at + "/" + std::to_string(k)), map[i][n + k],
                at + "/" + std::to_string(n + k));
            req.map_where.push_back({i, int(k), int(n + k)});
        }
    }
    return req;
}

// Steps as everywhere, and {"warp": {"turbulence": t, "octaves": n, "omega": w, "lambda": l}}
// (POV-Ray's warp { turbulence }) among them, validated with the binding.
void Reader::pattern_transform(const json& j, const std::string& ptr, BindingRequest& req) const {
    steps_array(j, ptr);
    static const ParamSchema warp(Turbulence::params());
    for (std::size_t i = 0; i < j.size(); ++i) {
        const std::string at = ptr + "/" + std::to_string(i);
        if (j[i].is_object() && j[i].size() == 1 && j[i].contains("warp")) {
            const json& w = object(j[i]["warp"], at + "/warp");
            if (!w.contains("turbulence"))
                fail(at + "/warp",
                     "a warp needs \"turbulence\" (a number or [x, y, z]; the only warp there "
                     "is), with \"octaves\", \"omega\" and \"lambda\" if not the defaults");
            req.warps.push_back({req.placement.size(), params(w, at + "/warp", warp, {})});
            continue;
        }
        req.placement.push_back(step(j[i], at, true));
    }
}

BumpPtr Reader::bump(const json& j, const std::string& ptr) const {
    return resolve_bump(*m_reg, bump_request(j, ptr), m_src + ": " + ptr);
}

BumpRequest Reader::bump_request(const json& j, const std::string& ptr) const {
    object(j, ptr);
    if (!j.contains("pattern"))
        fail(ptr, "a bump needs \"pattern\" (known: " + m_reg->names(PluginKind::Pattern) + ")");
    BumpRequest req;
    BindingRequest& h = req.height;
    h.pattern = string(j["pattern"], ptr + "/pattern");
    const PatternPlugin* plugin = &find_pattern(*m_reg, h.pattern, m_src + ": " + ptr);
    h.params = params(j, ptr, plugin->info().schema,
                      {"pattern", "transform", "mapping", "bump_size", "method", "step",
                       "slope_map", "normal_map"});
    if (j.contains("slope_map")) {
        const json& map = j["slope_map"];
        const std::string at = ptr + "/slope_map";
        if (!map.is_array() || map.empty()) fail(at, "expected a non-empty array");
        for (std::size_t i = 0; i < map.size(); ++i) {
            const std::string e = at + "/" + std::to_string(i);
            const json& v = map[i];
            if (!v.is_array() || v.size() != 2 || !v[1].is_array() || v[1].size() != 2)
                fail(e, "expected [value, [height, slope]], got " + shown(v));
            req.slope_map.push_back(
                {number(v[0], e + "/0"), number(v[1][0], e + "/1/0"), number(v[1][1], e + "/1/1")});
        }
    }
    if (j.contains("normal_map")) {
        // A list pattern's normals, or [value, normal] entries: each a bump object of its own.
        const json& map = j["normal_map"];
        const std::string at = ptr + "/normal_map";
        if (!map.is_array() || map.empty()) fail(at, "expected a non-empty array");
        const bool list = plugin->info().pattern.style == MapStyle::List;
        for (std::size_t i = 0; i < map.size(); ++i) {
            const std::string e = at + "/" + std::to_string(i);
            const json& v = map[i];
            if (list) {
                req.normal_map.push_back({0.0, std::make_shared<BumpRequest>(bump_request(v, e))});
                continue;
            }
            if (!v.is_array() || v.size() != 2 || !v[1].is_object())
                fail(e, "expected [value, normal object], got " + shown(v));
            req.normal_map.push_back({number(v[0], e + "/0"),
                                      std::make_shared<BumpRequest>(bump_request(v[1], e + "/1"))});
        }
    }
    if (j.contains("transform")) pattern_transform(j["transform"], ptr + "/transform", h);
    if (j.contains("mapping")) h.mapping = mapping(j["mapping"], ptr + "/mapping");
    if (j.contains("method") && j["method"] == "seed")
        fail(ptr + "/method", "\"seed\" is not a bump method: Blinn's perturbation is \"blinn\"");
    json own = json::object();
    for (const char* key : {"bump_size", "method", "step"})
        if (j.contains(key)) own[key] = j[key];
    if (!req.normal_map.empty())
        for (const char* key : {"bump_size", "step", "slope_map"})
            if (j.contains(key))
                fail(ptr + "/" + key,
                     "a normal with a normal_map takes its perturbation from its entries, each "
                     "with its own; this key has no meaning here");
    const ParamSet p = validate_params(bump_schema(), params(own, ptr, bump_schema(), {}),
                                       m_src + ": " + ptr + "/");
    req.size = p.number("bump_size");
    req.step = p.number("step");
    req.method = p.str("method") == "blinn" ? BumpMethod::Blinn : BumpMethod::PovRay;
    return req;
}

}  // namespace specula::sceneio_detail
