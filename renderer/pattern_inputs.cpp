// SPDX-License-Identifier: Apache-2.0
#include "renderer/pattern_inputs.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace specula {
namespace {

// The footprint's (u, v) steps from its render-space step dP: the least-squares solution of
// dP = du dP/du + dv dP/dv (as pbrt's), zero where the tangents are degenerate.
glm::dvec3 uv_step(const SurfaceInteraction& si, const glm::vec3& dP) {
    const glm::dvec3 pu(si.dpdu), pv(si.dpdv), d(dP);
    const double a = glm::dot(pu, pu), b = glm::dot(pu, pv), c = glm::dot(pv, pv);
    const double det = a * c - b * b;
    if (!(std::abs(det) > 0.0)) return glm::dvec3(0.0);
    const double ru = glm::dot(pu, d), rv = glm::dot(pv, d);
    return {(c * ru - b * rv) / det, (a * rv - b * ru) / det, 0.0};
}

// Where binding b reads its pattern at si, with the footprint when the pattern filters.
// Inlined into both callers: it runs for every patterned input of every hit, and a call
// costs as much as its uv-free arithmetic.
[[gnu::always_inline]] inline PatternPoint pattern_point(const CompiledBinding& b,
                                                         const SurfaceInteraction& si,
                                                         const glm::dmat3& object_from_render) {
    PatternPoint pp;
    const glm::dmat3 placement(b.from_object);
    if (b.mapping == Mapping::UV) {
        pp.q = glm::dvec3(b.from_object * glm::dvec4(si.uv.x, si.uv.y, 0.0, 1.0));
        if (b.direct) {
            pp.dqdx = placement * uv_step(si, si.dpdx);
            pp.dqdy = placement * uv_step(si, si.dpdy);
        }
    } else {
        pp.q = glm::dvec3(b.from_object * glm::dvec4(si.P_object, 1.0));
        if (b.direct) {
            const glm::dmat3 to_pattern = placement * object_from_render;
            pp.dqdx = to_pattern * glm::dvec3(si.dpdx);
            pp.dqdy = to_pattern * glm::dvec3(si.dpdy);
        }
    }
    return pp;
}

// Binding b's output at si, with what a Direct pattern lets through; a map entry with a
// pattern of its own gives that pattern's output there, blended as POV-Ray blends a
// pigment_map's pigments (colour and transmit alike).
PatternColor output(const CompiledBinding& b, const SurfaceInteraction& si,
                    const glm::dmat3& object_from_render) {
    const PatternPoint pp = pattern_point(b, si, object_from_render);
    if (b.direct) return b.pattern->color(pp, si);
    const auto entry = [&](std::size_t i) {
        return b.subs[i] ? output(*b.subs[i], si, object_from_render)
                         : PatternColor{b.map[i].out, 0.0};
    };
    if (b.style == MapStyle::Average) {
        if (b.subs.empty()) return {lookup(b.map, b.style, 0.0), 0.0};
        PatternColor sum{glm::dvec3(0.0), 0.0};
        for (std::size_t i = 0; i < b.map.size(); ++i) {
            const PatternColor c = entry(i);
            sum.rgb += b.map[i].value * c.rgb;
            sum.transmit += b.map[i].value * c.transmit;
        }
        const double total = total_weight(b.map);
        return {sum.rgb / total, sum.transmit / total};
    }
    const double v = b.pattern->value(pp.q, si);
    if (b.subs.empty()) return {lookup(b.map, b.style, v), 0.0};
    const MapSpan s = map_span(b.map, b.style, v);
    const PatternColor cur = entry(s.cur);
    if (s.prev == s.cur) return cur;
    const PatternColor prev = entry(s.prev);
    return {prev.rgb + s.f * (cur.rgb - prev.rgb),
            prev.transmit + s.f * (cur.transmit - prev.transmit)};
}

}  // namespace

const float* bound_inputs(const CompiledMaterial& m, const SurfaceInteraction& si,
                          const glm::dmat3& object_from_render, float* buf, float& transmit) {
    transmit = 0.0f;
    std::copy(m.record.begin(), m.record.end(), buf);
    for (const CompiledBinding& b : m.bindings) {
        glm::dvec3 out;
        if (!b.subs.empty() || b.direct) {
            const PatternColor pc = output(b, si, object_from_render);
            out = pc.rgb;
            transmit = std::max(transmit, float(pc.transmit));
        } else {  // a map of constants, the common case, without the recursion's calls
            const double v = b.style == MapStyle::Average
                                 ? 0.0
                                 : b.pattern->value(pattern_point(b, si, object_from_render).q, si);
            out = lookup(b.map, b.style, v);
        }
        buf[b.slot] = float(out.x);
        if (b.colour) {
            buf[b.slot + 1] = float(out.y);
            buf[b.slot + 2] = float(out.z);
        }
    }
    return buf;
}

}  // namespace specula
