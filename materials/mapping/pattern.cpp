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

MapSpan map_span(const std::vector<MapEntry>& map, MapStyle style, double v) {
    if (style == MapStyle::List) {
        const double i = std::floor(v);
        const std::size_t k = i <= 0 ? 0 : std::min(map.size() - 1, std::size_t(i));
        return {k, k, 0.0};
    }
    // POV-Ray's order: the last entry first, which matters for maps whose values do not
    // increase (POV-Ray accepts them, and so does Specula).
    const std::size_t last = map.size() - 1;
    if (v >= map.back().value) return {last, last, 0.0};
    if (v <= map.front().value) return {0, 0, 0.0};
    std::size_t c = 1;
    while (v > map[c].value)
        ++c;
    if (v == map[c].value) return {c, c, 0.0};
    return {c - 1, c, (v - map[c - 1].value) / (map[c].value - map[c - 1].value)};
}

double total_weight(const std::vector<MapEntry>& map) {
    double total = 0;
    for (const MapEntry& e : map)
        total += e.value;
    return total;
}

glm::dvec3 lookup(const std::vector<MapEntry>& map, MapStyle style, double v) {
    if (style == MapStyle::Average) {
        glm::dvec3 sum(0.0);
        for (const MapEntry& e : map)
            sum += e.value * e.out;
        return sum / total_weight(map);
    }
    const MapSpan s = map_span(map, style, v);
    if (s.prev == s.cur) return map[s.cur].out;
    const glm::dvec3& a = map[s.prev].out;
    return a + s.f * (map[s.cur].out - a);
}

}  // namespace specula
