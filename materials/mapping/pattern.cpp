// SPDX-License-Identifier: Apache-2.0
#include "materials/mapping/pattern.h"

#include <algorithm>
#include <cmath>

namespace specula {

const char* to_string(Mapping m) {
    return m == Mapping::UV ? "uv" : "solid";
}

bool parallel(const PatternBinding& a, const PatternBinding& b) {
    if (a.pattern.type != b.pattern.type ||
        a.pattern.params.values() != b.pattern.params.values() || a.mapping != b.mapping ||
        a.style != b.style || a.map.size() != b.map.size() ||
        a.placement.matrix() != b.placement.matrix() || a.warps.size() != b.warps.size())
        return false;
    for (std::size_t i = 0; i < a.warps.size(); ++i) {
        const TurbulenceWarp &x = a.warps[i], &y = b.warps[i];
        if (x.at != y.at || x.amount != y.amount || x.turbulence.octaves != y.turbulence.octaves ||
            x.turbulence.omega != y.turbulence.omega || x.turbulence.lambda != y.turbulence.lambda)
            return false;
    }
    // Equal products can hide different steps on either side of a warp.
    if (!a.warps.empty()) {
        const auto &sa = a.placement.steps(), &sb = b.placement.steps();
        if (sa.size() != sb.size()) return false;
        for (std::size_t i = 0; i < sa.size(); ++i)
            if (sa[i].kind != sb[i].kind || sa[i].v != sb[i].v || sa[i].m != sb[i].m) return false;
    }
    for (std::size_t i = 0; i < a.map.size(); ++i) {
        const MapEntry &x = a.map[i], &y = b.map[i];
        if (x.value != y.value || bool(x.sub) != bool(y.sub)) return false;
        if (x.sub && !parallel(*x.sub, *y.sub)) return false;
    }
    return true;
}

bool nested(const PatternBinding& b) {
    return std::any_of(b.map.begin(), b.map.end(), [](const MapEntry& e) { return bool(e.sub); });
}

double total_weight(const std::vector<MapEntry>& map) {
    double total = 0;
    for (const MapEntry& e : map)
        total += e.value;
    return total;
}

}  // namespace specula
