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
        a.placement.matrix() != b.placement.matrix() || a.warps != b.warps)
        return false;
    // Equal products can hide different steps on either side of a warp.
    if (!a.warps.empty() && a.placement.steps() != b.placement.steps()) return false;
    for (std::size_t i = 0; i < a.map.size(); ++i) {
        const MapEntry &x = a.map[i], &y = b.map[i];
        if (x.value != y.value || bool(x.sub) != bool(y.sub)) return false;
        if (x.sub && !parallel(*x.sub, *y.sub)) return false;
    }
    return true;
}

std::vector<std::vector<TransformStep>> placement_groups(const PatternBinding& b) {
    const std::vector<TransformStep>& steps = b.placement.steps();
    std::vector<std::vector<TransformStep>> groups;
    std::size_t from = 0;
    for (const TurbulenceWarp& w : b.warps) {
        groups.emplace_back(steps.begin() + std::ptrdiff_t(from),
                            steps.begin() + std::ptrdiff_t(w.at));
        from = w.at;
    }
    groups.emplace_back(steps.begin() + std::ptrdiff_t(from), steps.end());
    return groups;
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
