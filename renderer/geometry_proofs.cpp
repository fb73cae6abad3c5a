// SPDX-License-Identifier: Apache-2.0
// What Geometry proves of shadow rays without tracing them: that no shape can meet any ray of
// a batch or of a hit's pyramid towards an area light (the rays then ask the planes only, or
// nothing), or that an opaque object blocks all of them. Each proof holds in exact arithmetic
// with margins some thousand times float's rounding, so that the render it spares is the one
// it would have traced, to the bit.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "renderer/geometry.h"
#include "renderer/offsets.h"

namespace specula {

bool Geometry::may_block(const RayBatch& rays) const {
    if (m_unbounded) return true;
    if (m_balls.empty()) return false;
    const int n = rays.size();
    if (n == 0) return false;
    // The far ends: all within `spread` of the first one, A. The cone's axis: from A to the
    // origins' mean.
    const auto far_end = [&](std::size_t i) {
        return glm::dvec3(rays.o[i]) + double(rays.tmax[i]) * glm::dvec3(rays.d[i]);
    };
    const glm::dvec3 A = far_end(0);
    double spread2 = 0.0;
    glm::dvec3 mean(0.0);
    for (std::size_t i = 0; i < std::size_t(n); ++i) {
        const glm::dvec3 e = far_end(i) - A;
        const double e2 = glm::dot(e, e);
        if (!std::isfinite(e2)) return true;  // a directional light's rays: no common end
        spread2 = std::max(spread2, e2);
        mean += glm::dvec3(rays.o[i]);
    }
    glm::dvec3 axis = mean / double(n) - A;
    const double axis_len = glm::length(axis);
    if (!(axis_len > 0.0)) return true;
    axis /= axis_len;
    // The cone from A around `axis` holding every origin: the cosine of its half-angle (its
    // square, from squares, so that no root is taken per ray), and how far its origins reach.
    double cos2_half = 1.0, reach2 = 0.0;
    for (std::size_t i = 0; i < std::size_t(n); ++i) {
        // An origin like the ray before's (an area light's samples from one point) changes
        // neither bound below.
        if (i > 0 && rays.o[i] == rays.o[i - 1]) continue;
        const glm::dvec3 w = glm::dvec3(rays.o[i]) - A;
        const double w2 = glm::dot(w, w), c = glm::dot(w, axis);
        reach2 = std::max(reach2, w2);
        // Past a quarter turn from the axis the argument below fails: nothing is shown.
        if (!(c > 0.0)) return true;
        if (w2 > 0.0) cos2_half = std::min(cos2_half, c * c / w2);
    }
    return cone_meets_balls(A, axis, cos2_half, std::sqrt(reach2), std::sqrt(spread2));
}

namespace {

// The cone from A around the unit `axis`, of half-angle acos(sqrt(cos2_half)), no farther
// than `reach` from A, and the points within `spread` of it: the callers show that every point
// of every ray lies there. Geometry::cone_meets_balls keeps the same test inline, as its
// loop takes 4 % more instructions through this struct (measured on NineSpheresRender).
struct ConeTest {
    glm::dvec3 A, axis;
    double cos_half, sin_half, reach, spread;
    bool open;  // false: too wide for the test below

    // The margin for a ball of radius r whose centre lies D from A.
    double margin(double D, double r) const { return 1e-4 * (D + r + reach) + 1e-6; }

    ConeTest(const glm::dvec3& a, const glm::dvec3& ax, double cos2_half, double r, double s)
        : A(a),
          axis(ax),
          cos_half(std::sqrt(cos2_half)),
          sin_half(std::sqrt(1.0 - cos2_half)),
          reach(r),
          spread(s),
          open(cos_half > 0.1) {}

    // A ball, grown by the spread and by a margin for float rounding in the rays and the
    // shapes' intersectors (relative 1e-4, some thousand times float's), can meet such a
    // point only if it meets the cone within the reach: its centre no farther than its grown
    // radius R beyond the reach, and seen from A at most the half-angle plus asin(R / D) off
    // the axis.
    bool may_meet(const glm::dvec3& c, double r) const {
        const glm::dvec3 w = c - A;
        const double D = glm::length(w);
        const double R = r + spread + margin(D, r);
        if (D <= R) return true;          // A inside the ball
        if (D - R > reach) return false;  // beyond the reach
        const double sin_b = R / D, cos_b = std::sqrt(1.0 - sin_b * sin_b);
        // cos(half + asin(R/D)), or below -1 when that angle passes a half turn.
        const double cos_limit =
            cos_half * cos_b - sin_half * sin_b;  // the angle sum is < pi: half < pi/2
        return glm::dot(w, axis) / D >= cos_limit;
    }
};

// Whether a plane parts the pyramid from the shape's bounding box grown by `margin`: along
// one of the three axes, the normals of the pyramid's sides or that of its base, the box lies
// wholly beyond the pyramid's farthest vertex. A direction that parts nothing (a side's normal
// turned the wrong way, a degenerate base) only loses the proof.
bool separated(const Pyramid& p, const Aabb& box, double margin) {
    if (p.count < 3) return false;
    glm::dvec3 centre(0.0);
    for (int i = 0; i < p.count; ++i)
        centre += p.end[i] / double(p.count);
    const glm::dvec3 lo = box.lo - margin, hi = box.hi + margin;
    const auto parts = [&](const glm::dvec3& n) {
        double top = glm::dot(n, p.apex), low = 0.0;
        for (int i = 0; i < p.count; ++i)
            top = std::max(top, glm::dot(n, p.end[i]));
        for (int a = 0; a < 3; ++a)
            low += n[a] * (n[a] > 0.0 ? lo[a] : hi[a]);
        return low > top;
    };
    for (int a = 0; a < 3; ++a) {
        glm::dvec3 e(0.0);
        e[a] = 1.0;
        if (parts(e) || parts(-e)) return true;
    }
    for (int i = 0; i < p.count; ++i) {
        glm::dvec3 n = glm::cross(p.edge[i], p.edge[(i + 1) % p.count]);
        if (glm::dot(n, centre - p.apex) > 0.0) n = -n;
        if (parts(n)) return true;
    }
    glm::dvec3 n = glm::cross(p.end[1] - p.end[0], p.end[2] - p.end[0]);
    if (glm::dot(n, -p.edge[0]) > 0.0) n = -n;
    return parts(n);
}

}  // namespace

Pyramid::Pyramid(const glm::vec3& from, const glm::vec3* ends, int n) : apex(from), count(n) {
    if (n < 1 || n > 4) return;
    glm::dvec3 sum(0.0);
    for (int i = 0; i < n; ++i) {
        end[i] = glm::dvec3(ends[i]);
        edge[i] = end[i] - apex;
        const double len = glm::length(edge[i]);
        if (!(len > 0.0) || !std::isfinite(len)) return;
        unit[i] = edge[i] / len;
        reach = std::max(reach, len);
        sum += edge[i];
    }
    const double sum_len = glm::length(sum);
    if (!(sum_len > 0.0)) return;
    axis = sum / sum_len;
    valid = true;
}

bool Geometry::may_block_from(const Pyramid& p, int passed_over) const {
    if (m_unbounded) return true;
    if (m_balls.empty()) return false;
    if (!p.valid) return true;
    // The cone from the apex over the ends, around the axis towards their mean, holds every
    // segment from the apex to a point of their hull (a convex set holding the apex and every
    // end), no farther than the farthest end.
    double cos2_half = 1.0;
    for (int i = 0; i < p.count; ++i) {
        const double c = glm::dot(p.unit[i], p.axis);
        if (!(c > 0.0)) return true;
        cos2_half = std::min(cos2_half, c * c);
    }
    const ConeTest cone(p.apex, p.axis, cos2_half, p.reach, 0.0);
    if (!cone.open) return true;
    for (const Ball& b : m_balls)
        if (b.object != passed_over && cone.may_meet(b.c, b.r) &&
            !separated(p, b.box, cone.margin(glm::length(b.c - p.apex), b.r)))
            return true;
    return false;
}

// Every ray from the surface's point towards the hull of the ends rises above its tangent
// plane by at least tmin times the least sine of its elevation by the time a hit may count:
// more than the point's error, so a convex solid (all below that plane) is never met again.
bool Geometry::leaves_for_good(const LeavingSurface& from, const Pyramid& p) const {
    if (!m_convex[std::size_t(from.object)] || !p.valid) return false;
    const double rise = p.least_height(glm::dvec3(from.Ng));
    return double(from.tmin) * (rise / p.reach) > 2.0 * double(from.err) + 1e-4 * double(from.tmin);
}

bool Geometry::crosses_own_once(const LeavingSurface& from, const Pyramid& p) const {
    const SolidBall& b = m_solid[std::size_t(from.object)];
    if (!b.whole || !p.valid || p.count < 3) return false;
    const glm::dvec3 w = p.apex - b.centre;
    const double R = glm::length(w);
    // A thousand times the float intersectors' error, as blocked_from's.
    const double slop = 1e-3 * (R + b.radius + p.reach) + 1e-6;
    if (!(std::abs(R - b.radius) < slop)) return false;  // the apex on the sphere
    // Every end lies `depth` or more below the tangent plane at the apex, so every ray's
    // cosine to the inward normal is at least depth / reach (a linear height over a convex
    // distance, both at their worst on an end), and its chord twice that times the radius.
    const glm::dvec3 in = -w / R;
    const double depth = p.least_height(in);
    if (!(depth > 0.0)) return false;
    const double chord = 2.0 * R * depth / p.reach - slop;
    if (!(chord > 2.0 * double(kSkipReach) * double(from.tmin))) return false;
    // How far every end lies beyond the sphere along u (any unit vector; the ends' normal,
    // turned away from the centre): (E - X).u >= (E - C).u - radius for X on the sphere, and
    // the hull's least (E - C).u is an end's, so every ray leaves the surface at least `gap`
    // short of its end.
    glm::dvec3 u = glm::normalize(glm::cross(p.end[1] - p.end[0], p.end[p.count - 1] - p.end[0]));
    if (glm::dot(p.end[0] - b.centre, u) < 0.0) u = -u;
    double gap = INFINITY;
    for (int i = 0; i < p.count; ++i)
        gap = std::min(gap, glm::dot(p.end[i] - b.centre, u));
    gap -= b.radius + slop;
    const double end_tolerance =
        std::max(double(from.tmin), p.reach * double(kHitError) + double(from.err));
    return gap > 2.0 * end_tolerance;
}

bool Geometry::blocked_from(const Pyramid& p, float near, float far, const char* opaque) const {
    if (m_blockers.empty() || !p.valid) return false;
    // Every point q of the hull lies at least h_min along the axis from the apex A. Take a
    // ball inside an object's solid, seen from A within a cone that holds every end's
    // direction, and reaching along the axis no farther than far * h_min: the ball's cone from
    // A is convex, so it holds the hull's directions too, and each segment from A to q passes
    // through the ball at a point x nearer than far * |q - A| (x and q lie on one ray from A).
    // With A outside the solid, farther than `near`, the segment crosses the surface before x.
    double h_min = p.reach;
    for (int i = 0; i < p.count; ++i)
        h_min = std::min(h_min, glm::dot(p.edge[i], p.axis));
    // The rays' own ends are float's, within some 1e-7 of these.
    h_min -= 1e-4 * p.reach + 1e-6;
    if (!(h_min > 0.0)) return false;
    for (const Blocker& b : m_blockers) {
        if (opaque && !opaque[b.object]) continue;
        const glm::dvec3 w = b.ball.centre - p.apex;
        const double D = glm::length(w);
        // Shrunk by a margin a thousand times the float intersectors' error; a ball so small
        // beside its distance that the margin is most of it proves nothing.
        const double r = b.ball.radius - (1e-3 * (D + b.ball.radius + p.reach) + 1e-6);
        if (!(r > 0.01 * D)) continue;
        if (!(glm::dot(w, p.axis) + r < double(far) * h_min)) continue;
        // How near A the solid can be: the ball's own surface when the ball is the solid,
        // else the shape's bounds.
        const glm::dvec3 out = glm::max(b.box.lo - p.apex, p.apex - b.box.hi);
        const double gap = b.ball.whole ? D - b.ball.radius : glm::length(glm::max(out, 0.0));
        if (!(gap > double(near) + 1e-4 * (D + b.ball.radius) + 1e-6)) continue;
        bool holds = true;
        for (int i = 0; i < p.count && holds; ++i) {
            const double along = glm::dot(p.unit[i], w);
            holds = along > 0.0 && D * D - along * along < r * r;
        }
        if (holds) return true;
    }
    return false;
}

bool Geometry::cone_meets_balls(const glm::dvec3& A, const glm::dvec3& axis, double cos2_half,
                                double reach, double spread) const {
    const double cos_half = std::sqrt(cos2_half), sin_half = std::sqrt(1.0 - cos2_half);
    if (!(cos_half > 0.1)) return true;
    // The callers show that every point of every ray lies within `spread` of a segment from A
    // that lies in the cone (a convex set) no farther than `reach` from A. A shape's ball, grown by
    // that spread and by a margin for float rounding in the rays and the shapes' intersectors
    // (relative 1e-4, some thousand times float's), can meet such a point only if it meets
    // the cone within that reach: its centre no farther than its grown radius R beyond the
    // reach, and seen from A at most the half-angle plus asin(R / D) off the axis.
    for (const Ball& b : m_balls) {
        const glm::dvec3 w = b.c - A;
        const double D = glm::length(w);
        const double R = b.r + spread + 1e-4 * (D + b.r + reach) + 1e-6;
        if (D <= R) return true;      // A inside the ball
        if (D - R > reach) continue;  // beyond the reach
        const double sin_b = R / D, cos_b = std::sqrt(1.0 - sin_b * sin_b);
        // cos(half + asin(R/D)), or below -1 when that angle passes a half turn.
        const double cos_limit =
            cos_half * cos_b - sin_half * sin_b;  // the angle sum is < pi: half < pi/2
        if (glm::dot(w, axis) / D >= cos_limit) return true;
    }
    return false;
}

bool Geometry::planes_may_block_from(const Pyramid& p, int passed_over) const {
    if (m_planes.empty()) return false;
    if (!p.valid) return true;
    for (const PlaneF& pl : m_planes) {
        if (pl.object == passed_over) continue;
        // A plane with every vertex of the pyramid on one side of it, beyond the margin,
        // meets none of its segments.
        const glm::dvec3 n(pl.n);
        const double offset = double(pl.offset);
        const double margin = 1e-4 * (std::abs(offset) + glm::length(p.apex) + p.reach) + 1e-6;
        const double a = glm::dot(n, p.apex) - offset;
        bool apart = std::abs(a) > margin;
        for (int i = 0; i < p.count && apart; ++i) {
            const double e = glm::dot(n, p.end[i]) - offset;
            apart = std::abs(e) > margin && (e > 0.0) == (a > 0.0);
        }
        if (!apart) return true;
    }
    return false;
}

}  // namespace specula
