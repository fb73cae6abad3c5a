// SPDX-License-Identifier: Apache-2.0
// What Geometry proves of an area light's rays without tracing them, checked against Embree
// tracing them: over random spheres, ellipsoids, boxes and planes, random points and random
// rectangles, every ray from the point to the rectangle (its corners, edges and inside) is
// blocked where blocked_from says so, and meets nothing where may_block_from (and, for the
// planes, planes_may_block_from) says nothing can be in the way, also when the rays leave a
// convex surface whose own shape the proof passes over. Each proof must also fire often, so
// that the checks cannot hold by proving nothing.
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "materials/model/registry.h"
#include "renderer/geometry.h"
#include "renderer/offsets.h"
#include "support/make_shape.h"

namespace specula {
namespace {

using testing::make_shape;

// One of four shapes of size about k around c: a sphere, an ellipsoid, a tilted box, a plane
// through c.
std::unique_ptr<Shape> random_shape(int kind, double k, const glm::dvec3& c, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const glm::dvec3 turn(90 * u(rng), 90 * u(rng), 90 * u(rng));
    const TransformStep move{TransformStep::Kind::Translate, c, {}};
    const TransformStep rotate{TransformStep::Kind::Rotate, turn, {}};
    switch (kind) {
        case 0:
            return make_shape("sphere", {{"radius", k * (0.5 + 0.4 * u(rng))}}, Transform({move}));
        case 1: {
            const glm::dvec3 s(1.0 + 0.5 * u(rng), 1.0 + 0.5 * u(rng), 1.0 + 0.5 * u(rng));
            return make_shape("sphere", {{"radius", k * 0.6}},
                              Transform({{TransformStep::Kind::Scale, s, {}}, rotate, move}));
        }
        case 2: {
            const glm::dvec3 h =
                k * glm::dvec3(0.4 + 0.3 * u(rng), 0.4 + 0.3 * u(rng), 0.4 + 0.3 * u(rng));
            return make_shape("box", {{"min", -h}, {"max", h}}, Transform({rotate, move}));
        }
        default: {
            const glm::dvec3 n = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)));
            return make_shape("plane", {{"normal", n}, {"offset", glm::dot(n, c)}}, Transform());
        }
    }
}

// Points of the rectangle: its corners, then random points of its edges and inside.
std::vector<glm::vec3> rectangle_points(const glm::vec3* corner, std::mt19937_64& rng) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<glm::vec3> q(corner, corner + 4);
    for (int i = 0; i < 40; ++i) {
        const float a = u(rng), b = i % 3 == 0 ? float(i % 2) : u(rng);
        const glm::vec3 lo = corner[0] + a * (corner[1] - corner[0]);
        const glm::vec3 hi = corner[3] + a * (corner[2] - corner[3]);
        q.push_back(lo + b * (hi - lo));
    }
    return q;
}

struct Tally {
    int blocked = 0, clear = 0, planes_clear = 0, own = 0;
};

// A rectangle light of half-sides up to about 0.3 k centred at L, facing the way `dir` goes.
void rectangle(const glm::dvec3& L, const glm::dvec3& dir, double k, std::mt19937_64& rng,
               glm::vec3* hull) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const glm::dvec3 a1 = glm::normalize(glm::cross(dir, glm::dvec3(u(rng), u(rng), u(rng))));
    const glm::dvec3 a2 = glm::cross(dir, a1);
    const double s1 = k * (0.17 + 0.15 * u(rng)), s2 = k * (0.17 + 0.15 * u(rng));
    hull[0] = glm::vec3(L - s1 * a1 - s2 * a2);
    hull[1] = glm::vec3(L + s1 * a1 - s2 * a2);
    hull[2] = glm::vec3(L + s1 * a1 + s2 * a2);
    hull[3] = glm::vec3(L - s1 * a1 + s2 * a2);
}

// One trial: a shape of size about k between a point and a rectangle light, off the line
// between them by a little, about its size, or well clear of it, so that each proof holds in
// some trials and fails in others; then the same shape lit from a point of its own surface.
void trial(int kind, double k, int i, std::mt19937_64& rng, Tally& t) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const glm::dvec3 A = k * glm::dvec3(u(rng), u(rng), u(rng));
    const glm::dvec3 dir = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)));
    const glm::dvec3 L = A + k * (4.0 + u(rng)) * dir;
    const glm::dvec3 side = glm::normalize(glm::cross(dir, glm::dvec3(u(rng), u(rng), u(rng))));
    const double off = k * (i % 3 == 0 ? 0.1 : i % 3 == 1 ? 0.7 : 2.5) * (1.0 + 0.3 * u(rng));
    const glm::dvec3 c = A + (0.5 + 0.15 * u(rng)) * (L - A) + off * side;
    const std::unique_ptr<Shape> shape = random_shape(kind, k, c, rng);
    const Geometry geo(std::vector<const Shape*>{shape.get()});
    glm::vec3 hull[4];
    rectangle(L, dir, k, rng, hull);
    const float tol = float(1e-3 * k), far = 1.0f - 1e-4f;
    // Whether every ray from `from` to a point of the rectangle is blocked (or clear).
    const auto every = [&](const glm::vec3& from, bool want_blocked) {
        for (const glm::vec3& e : rectangle_points(hull, rng)) {
            const glm::vec3 d = e - from;
            const float len = glm::length(d);
            if (geo.occluded(from, d / len, tol, len * far) != want_blocked) return false;
        }
        return true;
    };
    const glm::vec3 Af(A);
    if (geo.blocked_from(Pyramid(Af, hull, 4), tol, far, nullptr)) {
        ++t.blocked;
        EXPECT_TRUE(every(Af, true)) << "blocked_from: kind " << kind << " scale " << k;
    }
    if (kind < 3 && !geo.may_block_from(Pyramid(Af, hull, 4))) {
        ++t.clear;
        EXPECT_TRUE(every(Af, false)) << "may_block_from: kind " << kind << " scale " << k;
    }
    if (kind == 3 && !geo.planes_may_block_from(Pyramid(Af, hull, 4))) {
        ++t.planes_clear;
        EXPECT_TRUE(every(Af, false)) << "planes_may_block_from: scale " << k;
    }
    // From where a ray from A towards the shape meets it, to a light off its surface there,
    // some lights low enough that rays go into the solid.
    Hit h;
    if (!geo.intersect(Af, glm::normalize(glm::vec3(c - A)), 0.0f, INFINITY, h)) return;
    SurfaceInteraction si;
    si.P = h.o + h.t * h.d;
    si.object = 0;
    shape->decode(h, si, Fill{});
    const glm::vec3 P = si.P;
    const glm::dvec3 up =
        glm::normalize(glm::dvec3(si.Ng) + 1.2 * glm::dvec3(u(rng), u(rng), u(rng)));
    rectangle(glm::dvec3(P) + 3.0 * k * up, up, k, rng, hull);
    const LeavingSurface from{0, si.Ng, hit_error(Af, h.t, geo.error_scale(0)), tol};
    const Pyramid up_there(P, hull, 4);
    const int own = geo.leaves_for_good(from, up_there) ? 0 : -1;
    const bool clear =
        kind < 3 ? !geo.may_block_from(up_there, own) : !geo.planes_may_block_from(up_there, own);
    if (!clear) return;
    ++t.own;
    EXPECT_TRUE(every(P, false)) << "leaving its own surface: kind " << kind << " scale " << k;
}

TEST(ShadowProofs, WhatIsProvenOfAnAreaLightsRaysIsWhatTracingThemFinds) {
    std::mt19937_64 rng(20261225);
    for (int kind = 0; kind < 4; ++kind) {
        for (double k : {1e-2, 1.0, 1e2}) {
            Tally t;
            for (int i = 0; i < 400; ++i)
                trial(kind, k, i, rng, t);
            SCOPED_TRACE(::testing::Message() << "kind " << kind << " scale " << k);
            if (kind < 3) {
                EXPECT_GT(t.blocked, 20) << "blocked_from proves too little";
                EXPECT_GT(t.clear, 20) << "may_block_from proves too little";
            } else {
                EXPECT_GT(t.planes_clear, 20) << "planes_may_block_from proves too little";
            }
            EXPECT_GT(t.own, 20) << "the own surface is never passed over";
        }
    }
}

// From a point of a sphere's surface to a rectangle light: where crosses_own_once says so,
// every ray from the point to the rectangle meets the sphere once, beyond the skips a search
// from the point may take and short of the light's tolerance, and a search from there on
// meets nothing. Spheres of three scales, lights all round, some low enough that rays graze.
TEST(ShadowProofs, ARayFromASpheresFarSideCrossesItsOwnSurfaceOnceWhereProven) {
    std::mt19937_64 rng(20261226);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (double k : {1e-2, 1.0, 1e2}) {
        int proven = 0, refused = 0;
        for (int i = 0; i < 300; ++i) {
            const glm::dvec3 c = k * glm::dvec3(u(rng), u(rng), u(rng));
            const double r = k * (0.5 + 0.4 * u(rng));
            const TransformStep move{TransformStep::Kind::Translate, c, {}};
            const std::unique_ptr<Shape> ball =
                make_shape("sphere", {{"radius", r}}, Transform({move}));
            const Geometry geo(std::vector<const Shape*>{ball.get()});
            // A point of the surface, and a light some radii out, round from it by up to a
            // half turn, so that the rays go into the sphere, graze it or leave it.
            const glm::dvec3 n = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)));
            const glm::vec3 P(c + r * n);
            const glm::dvec3 to = glm::normalize(-n + 2.5 * glm::dvec3(u(rng), u(rng), u(rng)));
            const glm::dvec3 L = c + r * (2.0 + 3.0 * (1.0 + u(rng))) * to;
            glm::vec3 hull[4];
            rectangle(L, glm::normalize(L - glm::dvec3(P)), k, rng, hull);
            const float tol = float(1e-3 * k);
            SurfaceInteraction si;
            si.P = P;
            si.Ng = glm::vec3(n);
            const float err = hit_error(glm::vec3(0.0f), float(3.0 * k), geo.error_scale(0));
            const LeavingSurface from{0, si.Ng, err, tol};
            if (!geo.crosses_own_once(from, Pyramid(P, hull, 4))) {
                ++refused;
                continue;
            }
            ++proven;
            for (const glm::vec3& e : rectangle_points(hull, rng)) {
                const glm::vec3 d = glm::normalize(e - P);
                const float len = glm::length(e - P);
                const float tmax = RayTolerances{kMinHitDistance, tol}.shadow_end(len, err);
                Hit h;
                ASSERT_TRUE(geo.intersect(P, d, tol, tmax, h)) << "scale " << k;
                EXPECT_GT(h.t, 2.0f * kSkipReach * tol);
                si.P = h.o + h.t * h.d;
                ball->decode(h, si, Fill{});
                const float exit_err = hit_error(P, h.t, geo.error_scale(0));
                const Departure on = RayTolerances::leave(si.P, si.Ng, exit_err, d, tol);
                Hit again;
                EXPECT_FALSE(geo.intersect(
                    on.o, d, on.tmin,
                    RayTolerances{kMinHitDistance, tol}.shadow_end(len - h.t, exit_err), again))
                    << "scale " << k;
            }
        }
        SCOPED_TRACE(::testing::Message() << "scale " << k);
        EXPECT_GT(proven, 30) << "crosses_own_once proves too little";
        EXPECT_GT(refused, 30) << "crosses_own_once proves everything";
    }
}

// An opaque sphere's ball does not prove a ray blocked once the object lets light through,
// nor when the light lies between the point and the ball, nor from a point inside a box's
// bounds (which may be inside its solid).
TEST(ShadowProofs, BlockedOnlyByAnOpaqueSolidBetweenThePointAndTheLight) {
    const std::unique_ptr<Shape> ball = make_shape("sphere", {{"radius", 1.0}}, Transform());
    const Geometry geo(std::vector<const Shape*>{ball.get()});
    const glm::vec3 light[4] = {
        {-0.2f, 5, -0.2f}, {0.2f, 5, -0.2f}, {0.2f, 5, 0.2f}, {-0.2f, 5, 0.2f}};
    const glm::vec3 below(0, -3, 0);
    EXPECT_TRUE(geo.blocked_from(Pyramid(below, light, 4), 1e-3f, 0.999f, nullptr));
    const char opaque = 1, clear = 0;
    EXPECT_TRUE(geo.blocked_from(Pyramid(below, light, 4), 1e-3f, 0.999f, &opaque));
    EXPECT_FALSE(geo.blocked_from(Pyramid(below, light, 4), 1e-3f, 0.999f, &clear));
    // The light between the ball and the point.
    const glm::vec3 near_light[4] = {
        {-0.2f, -2, -0.2f}, {0.2f, -2, -0.2f}, {0.2f, -2, 0.2f}, {-0.2f, -2, 0.2f}};
    EXPECT_FALSE(geo.blocked_from(Pyramid(below, near_light, 4), 1e-3f, 0.999f, nullptr));
    // A light wider than the ball's shadow.
    const glm::vec3 wide[4] = {{-9, 5, -9}, {9, 5, -9}, {9, 5, 9}, {-9, 5, 9}};
    EXPECT_FALSE(geo.blocked_from(Pyramid(below, wide, 4), 1e-3f, 0.999f, nullptr));

    const std::unique_ptr<Shape> box =
        make_shape("box", {{"min", glm::dvec3(-1, -1, -1)}, {"max", glm::dvec3(1, 1, 1)}},
                   Transform({{TransformStep::Kind::Scale, glm::dvec3(4, 1, 1), {}}}));
    const Geometry boxed(std::vector<const Shape*>{box.get()});
    // From inside the box, off its inner ball, to a light inside it too: the rays pass
    // through the ball and cross no surface.
    const glm::vec3 inside[4] = {
        {-3, -0.1f, -0.1f}, {-3, 0.1f, -0.1f}, {-3, 0.1f, 0.1f}, {-3, -0.1f, 0.1f}};
    EXPECT_FALSE(boxed.occluded({3, 0, 0}, {-1, 0, 0}, 1e-3f, 5.99f));
    EXPECT_FALSE(boxed.blocked_from(Pyramid({3, 0, 0}, inside, 4), 1e-3f, 0.999f, nullptr));
    EXPECT_TRUE(boxed.blocked_from(Pyramid(below, light, 4), 1e-3f, 0.999f, nullptr));
}

}  // namespace
}  // namespace specula
