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
        a.placement.matrix() != b.placement.matrix())
        return false;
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
