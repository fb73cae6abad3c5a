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
    for (std::size_t i = 0; i < a.map.size(); ++i)
        if (a.map[i].value != b.map[i].value) return false;
    return true;
}

glm::dvec3 lookup(const std::vector<MapEntry>& map, MapStyle style, double v) {
    if (style == MapStyle::List) {
        const double i = std::floor(v);
        const std::size_t k = i <= 0 ? 0 : std::min(map.size() - 1, std::size_t(i));
        return map[k].out;
    }
    // POV-Ray's order: the last entry first, which matters for maps whose values do not
    // increase (POV-Ray accepts them, and so does Specula).
    if (v >= map.back().value) return map.back().out;
    if (v <= map.front().value) return map.front().out;
    std::size_t c = 1;
    while (v > map[c].value)
        ++c;
    const MapEntry& cur = map[c];
    if (v == cur.value) return cur.out;
    const MapEntry& prev = map[c - 1];
    const double f = (v - prev.value) / (cur.value - prev.value);
    return prev.out + f * (cur.out - prev.out);
}

}  // namespace specula
