// SPDX-License-Identifier: Apache-2.0
#include "materials/params/binding.h"

#include <cmath>

#include "imaging/error.h"
#include "materials/mapping/pov_pattern.h"
#include "materials/model/scene.h"
#include "materials/model/scene_schema.h"
#include "materials/params/format.h"

namespace specula {

const PatternPlugin& find_pattern(const Registry& reg, const std::string& name,
                                  const std::string& where) {
    const PatternPlugin* plugin = reg.find<PatternPlugin>(name);
    if (!plugin)
        throw InputError(where + "/pattern: unknown pattern \"" + printable(name) +
                         "\" (known: " + reg.names(PluginKind::Pattern) + ")");
    return *plugin;
}

namespace {

// The request's turbulence warps, validated as a pattern's turbulence is; each named by its
// place in the written list of steps ("/transform/2/warp/octaves").
std::vector<TurbulenceWarp> resolve_warps(const BindingRequest& req, const std::string& where) {
    static const ParamSchema schema(Turbulence::params());
    std::vector<TurbulenceWarp> out;
    for (std::size_t k = 0; k < req.warps.size(); ++k) {
        const BindingRequest::Warp& w = req.warps[k];
        const std::string at = where + "/transform/" + std::to_string(w.at + k) + "/warp";
        if (w.at > req.placement.size() || (k > 0 && w.at < req.warps[k - 1].at))
            throw InputError(at + ": a warp's place among the steps is out of order");
        const PatternTurbulence t =
            PatternTurbulence::from(validate_params(schema, w.params, at + "/"));
        out.push_back({w.at, t.amount, t.pov});
    }
    return out;
}

}  // namespace

BindingPtr resolve_binding(const Registry& reg, const ParamSpec& target, const BindingRequest& req,
                           const std::string& where) {
    if (!is_input(target.type))
        throw InputError(where + ": expected " + target.expectation() +
                         "; only numbers and colours can follow a pattern");
    const PatternPlugin* plugin = &find_pattern(reg, req.pattern, where);
    auto b = std::make_shared<PatternBinding>();
    b->pattern = {req.pattern, validate_params(plugin->info().schema, req.params, where + "/")};
    if (plugin->info().check)
        if (const std::string why = plugin->info().check(b->pattern.params); !why.empty())
            throw InputError(where + "/" + why);
    try {
        b->placement = Transform(req.placement);
    } catch (const std::invalid_argument& e) {
        throw InputError(where + "/transform: " + e.what());
    }
    b->warps = resolve_warps(req, where);
    b->mapping = req.mapping;
    b->yields = target.type;
    const PatternTraits traits = plugin->info().pattern;
    b->style = traits.style;
    const bool colour = target.type == ParamType::Color;
    const std::string what = colour ? "colours" : "numbers";
    if (traits.style == MapStyle::Direct) {
        // The pattern is the colour: there is nothing to map, and no number to take from it.
        if (!colour)
            throw InputError(where + ": pattern \"" + req.pattern +
                             "\" gives a colour of its own; it can drive colour inputs only");
        if (!req.map.empty())
            throw InputError(where + "/map: pattern \"" + req.pattern +
                             "\" gives a colour of its own and takes no map");
        return b;
    }
    if (traits.style == MapStyle::List) {
        if (int(req.map.size()) != traits.list_entries)
            throw InputError(where + "/map: pattern \"" + req.pattern + "\" takes a list of " +
                             std::to_string(traits.list_entries) + " " + what + ", got " +
                             std::to_string(req.map.size()) + " entries");
    } else if (req.map.empty()) {
        throw InputError(where + "/map: expected at least one [value, " +
                         (colour ? std::string("colour") : std::string("number")) + "] entry");
    }
    if (!req.subs.empty() && req.subs.size() != req.map.size())
        throw InputError(where + "/map: " + std::to_string(req.subs.size()) + " sub-patterns for " +
                         std::to_string(req.map.size()) + " entries");
    for (std::size_t i = 0; i < req.map.size(); ++i) {
        MapEntry e = req.map[i];
        const BindingRequest::Source src =
            i < req.map_where.size() ? req.map_where[i] : BindingRequest::Source{i, 0, 1};
        const std::string at = where + "/map/" + std::to_string(src.entry);
        const std::string value_at = at + "/" + std::to_string(src.value);
        if (traits.style == MapStyle::List) {
            e.value = double(i);
        } else {
            // POV-Ray takes any value; beyond +-1e6 no pattern value reaches it in float.
            if (!std::isfinite(e.value) || std::abs(e.value) > kMaxMapValue)
                throw InputError(value_at + ": expected a map value in [-1e6, 1e6], got " +
                                 format_number(e.value));
            // A negative weight would take the mean outside its entries, and the input out of
            // the range its entries are checked against (POV-Ray takes any).
            if (traits.style == MapStyle::Average && e.value < 0)
                throw InputError(value_at + ": expected an average's weight >= 0, got " +
                                 format_number(e.value));
        }
        if (i < req.subs.size() && req.subs[i]) {
            // The entry is a pattern feeding the same input: validated as one, where written.
            e.sub = resolve_binding(
                reg, target, *req.subs[i],
                traits.style == MapStyle::List ? at : at + "/" + std::to_string(src.output));
            b->map.push_back(e);
            continue;
        }
        // Beyond this no float shading can carry the value (materials/model/scene.h, as for the
        // constant colours check_scene accepts).
        for (int c = 0; c < (colour ? 3 : 1); ++c)
            if (!(std::abs(e.out[c]) <= kMaxCoordinate))
                throw InputError(at +
                                 (traits.style == MapStyle::List
                                      ? std::string()
                                      : "/" + std::to_string(src.output)) +
                                 ": expected map outputs within +-1e15 (what float shading can "
                                 "carry), got " +
                                 format_number(e.out[c]));
        // The entry's output must be a valid value of the input it feeds.
        const ParamValue out = colour ? ParamValue(e.out) : ParamValue(e.out.x);
        ParamSpec spec = target;
        spec.name = traits.style == MapStyle::List ? std::to_string(i) : std::to_string(src.output);
        validate_params(ParamSchema{spec}, {{spec.name, out}},
                        (traits.style == MapStyle::List ? where + "/map/" : at + "/"));
        b->map.push_back(e);
    }
    // An average divides by its weights' sum, as POV-Ray does.
    if (traits.style == MapStyle::Average && total_weight(b->map) == 0.0)
        throw InputError(where + "/map: the weights (entry values) of an average sum to 0");
    return b;
}

BumpPtr resolve_bump(const Registry& reg, const BumpRequest& req, const std::string& where) {
    const PatternPlugin* plugin = &find_pattern(reg, req.height.pattern, where);
    if (!req.height.map.empty())
        throw InputError(where +
                         "/map: a bump pattern takes no map; its value (an image's "
                         "greyscale) is the height");
    validate_params(bump_schema(),
                    {{"bump_size", req.size},
                     {"step", req.step},
                     {"method", std::string(to_string(req.method))}},
                    where + "/");
    auto bump = std::make_shared<BumpDesc>();
    std::map<std::string, ParamValue> params = req.height.params;
    // A height map is data: read it as stored unless the scene says otherwise.
    if (plugin->info().schema.find("colorspace") && !params.count("colorspace"))
        params["colorspace"] = std::string("raw");
    PatternBinding& b = bump->height;
    b.pattern = {req.height.pattern, validate_params(plugin->info().schema, params, where + "/")};
    if (plugin->info().check)
        if (const std::string why = plugin->info().check(b.pattern.params); !why.empty())
            throw InputError(where + "/" + why);
    try {
        b.placement = Transform(req.height.placement);
    } catch (const std::invalid_argument& e) {
        throw InputError(where + "/transform: " + e.what());
    }
    b.warps = resolve_warps(req.height, where);
    b.mapping = req.height.mapping;
    b.yields = ParamType::Number;
    b.style = plugin->info().pattern.style;
    if (!req.normal_map.empty()) {
        // POV-Ray blends its own normals by the pattern's value: entries in the pattern's
        // frame, on its method, looked up as a colour map's.
        if (req.method != BumpMethod::PovRay)
            throw InputError(where +
                             "/method: a normal_map blends POV-Ray's normals; expected \"povray\"");
        if (b.style == MapStyle::Direct)
            throw InputError(where + "/normal_map: pattern \"" + req.height.pattern +
                             "\" is a bump map of its own and takes no normal_map");
        if (b.mapping == Mapping::UV)
            throw InputError(where +
                             "/mapping: a normal_map's pattern and its entries read the surface "
                             "point here (uv mapping in a normal_map has no native form yet)");
        const PatternTraits traits = plugin->info().pattern;
        if (traits.style == MapStyle::List && int(req.normal_map.size()) != traits.list_entries)
            throw InputError(where + "/normal_map: pattern \"" + req.height.pattern +
                             "\" takes a list of " + std::to_string(traits.list_entries) +
                             " normals, got " + std::to_string(req.normal_map.size()));
        for (std::size_t i = 0; i < req.normal_map.size(); ++i) {
            const auto& [value, sub] = req.normal_map[i];
            const std::string at = where + "/normal_map/" + std::to_string(i);
            const bool list = traits.style == MapStyle::List;
            if (!list && (!std::isfinite(value) || std::abs(value) > kMaxMapValue))
                throw InputError(at + "/0: expected a map value in [-1e6, 1e6], got " +
                                 format_number(value));
            BumpPtr entry = resolve_bump(reg, *sub, list ? at : at + "/1");
            if (entry->height.mapping == Mapping::UV)
                throw InputError((list ? at : at + "/1") +
                                 "/mapping: a normal_map's pattern and its entries read the "
                                 "surface point here (uv mapping in a normal_map has no native "
                                 "form yet)");
            bump->normal_map.push_back({list ? double(i) : value, entry});
        }
        double total = 0;
        for (const NormalEntry& e : bump->normal_map)
            total += e.value;
        if (traits.style == MapStyle::Average && total == 0.0)
            throw InputError(where +
                             "/normal_map: the weights (entry values) of an average sum to 0");
    } else if (b.style == MapStyle::Average) {
        throw InputError(where + ": pattern \"average\" takes its normals from a normal_map");
    }
    bump->size = req.size;
    bump->method = req.method;
    bump->step = req.step;
    if (!req.slope_map.empty()) {
        // POV-Ray takes a slope_map on the slope method only: not on an image's bump_map, and
        // its patterns with a normal of their own ignore it.
        if (b.style == MapStyle::Direct)
            throw InputError(where + "/slope_map: pattern \"" + req.height.pattern +
                             "\" is a bump map of its own and takes no slope_map");
        if (req.method == BumpMethod::PovRay &&
            plugin->create(b.pattern.params)->pov_normal() != nullptr)
            throw InputError(where + "/slope_map: POV-Ray's normal \"" + req.height.pattern +
                             "\" is a perturbation of its own, not a slope, and ignores a "
                             "slope_map");
        for (std::size_t i = 0; i < req.slope_map.size(); ++i) {
            const SlopeEntry& e = req.slope_map[i];
            if (!std::isfinite(e.value) || std::abs(e.value) > kMaxMapValue)
                throw InputError(where + "/slope_map/" + std::to_string(i) +
                                 "/0: expected a map value in [-1e6, 1e6], got " +
                                 format_number(e.value));
            if (!(std::abs(e.height) <= kMaxMapValue) || !(std::abs(e.slope) <= kMaxMapValue))
                throw InputError(where + "/slope_map/" + std::to_string(i) +
                                 "/1: expected a height and slope in [-1e6, 1e6]");
        }
        bump->slope_map = req.slope_map;
    }
    return bump;
}

PatternRef& PatternRef::param(const std::string& name, Arg v) {
    m_req.params[name] = std::move(v.value);
    return *this;
}
PatternRef& PatternRef::translate(const glm::dvec3& v) {
    m_req.placement.push_back({TransformStep::Kind::Translate, v});
    return *this;
}
PatternRef& PatternRef::rotate(const glm::dvec3& v) {
    m_req.placement.push_back({TransformStep::Kind::Rotate, v});
    return *this;
}
PatternRef& PatternRef::scale(const glm::dvec3& v) {
    m_req.placement.push_back({TransformStep::Kind::Scale, v});
    return *this;
}
PatternRef& PatternRef::turbulence_warp(Arg amount, int octaves, double omega, double lambda) {
    m_req.warps.push_back({m_req.placement.size(),
                           {{"turbulence", std::move(amount.value)},
                            {"octaves", double(octaves)},
                            {"omega", omega},
                            {"lambda", lambda}}});
    return *this;
}
PatternRef& PatternRef::uv_mapping() {
    m_req.mapping = Mapping::UV;
    return *this;
}
PatternRef& PatternRef::colors(const std::vector<glm::dvec3>& outputs) {
    m_req.map.clear();
    m_req.subs.clear();
    for (const glm::dvec3& o : outputs)
        m_req.map.push_back({0, o});
    return *this;
}
PatternRef& PatternRef::values(const std::vector<double>& outputs) {
    m_req.map.clear();
    m_req.subs.clear();
    for (double o : outputs)
        m_req.map.push_back({0, {o, 0, 0}});
    return *this;
}
PatternRef& PatternRef::color_map(const std::vector<std::pair<double, glm::dvec3>>& entries) {
    m_req.map.clear();
    m_req.subs.clear();
    for (const auto& [v, o] : entries)
        m_req.map.push_back({v, o});
    return *this;
}
PatternRef& PatternRef::entry(double value, const PatternRef& sub) {
    // Earlier constant entries have no sub-pattern: the list is filled to the map's length.
    m_req.subs.resize(m_req.map.size());
    m_req.map.push_back({value, glm::dvec3(0.0)});
    m_req.subs.push_back(std::make_shared<BindingRequest>(sub.request()));
    return *this;
}
PatternRef& PatternRef::entry(double value, const glm::dvec3& output) {
    m_req.map.push_back({value, output});
    if (!m_req.subs.empty()) m_req.subs.push_back(nullptr);
    return *this;
}
PatternRef& PatternRef::value_map(const std::vector<std::pair<double, double>>& entries) {
    m_req.map.clear();
    m_req.subs.clear();
    for (const auto& [v, o] : entries)
        m_req.map.push_back({v, {o, 0, 0}});
    return *this;
}

}  // namespace specula
