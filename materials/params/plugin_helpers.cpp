// SPDX-License-Identifier: Apache-2.0
#include "materials/params/plugin_helpers.h"

#include <algorithm>
#include <limits>

#include "materials/mapping/pattern.h"
#include "materials/model/plugin.h"

namespace specula {

bool is_zero(const ParamSet& p, const std::string& name) {
    const ParamValue& v = p.value(name);
    if (const double* d = std::get_if<double>(&v)) return *d == 0;
    if (const glm::dvec3* c = std::get_if<glm::dvec3>(&v)) return *c == glm::dvec3(0.0);
    if (const PatternBinding* b = p.binding(name)) {
        // A pattern giving a colour of its own (an image), at any depth, is not known zero.
        bool zero = true;
        for_each_binding(*b, [&](const PatternBinding& x) {
            zero = zero && x.style != MapStyle::Direct;
            for (const MapEntry& e : x.map)
                zero = zero && (e.sub || e.out == glm::dvec3(0.0));
        });
        return zero;
    }
    return false;
}

bool is_constant(const ParamSet& p, const std::string& name, double v) {
    const double* d = std::get_if<double>(&p.value(name));
    return d && *d == v;
}

double upper_bound(const ParamSet& p, const std::string& name) {
    if (const PatternBinding* b = p.binding(name)) {
        double m = -std::numeric_limits<double>::infinity();
        for_each_binding(*b, [&](const PatternBinding& x) {
            for (const MapEntry& e : x.map)
                if (!e.sub) m = std::max(m, e.out.x);
        });
        return m;
    }
    return p.number(name);
}

ParamSpec nonlinear(ParamSpec s) {
    s.blends_linearly = false;
    return s;
}

PluginInfo light_info(PluginInfo i) {
    i.kind = PluginKind::Light;
    i.needs = Need::DirectLight | Need::ShadowRays;
    i.needs_of = light_needs;
    return i;
}

Need light_needs(const ParamSet& p) {
    if (is_zero(p, "color")) return Need::None;
    return p.flag("shadows") ? Need::DirectLight | Need::ShadowRays : Need::DirectLight;
}

}  // namespace specula
