// SPDX-License-Identifier: Apache-2.0
// Geometry::crossings, the one search that finds every surface a shadow ray crosses, checked
// against the nearest-hit search asked again past each hit it finds, on random scenes of
// spheres, ellipsoids (Embree's user shapes), boxes and planes, some opaque: the same
// crossings, the same stop, and the overflow past Crossings::kMax reported.
#include <algorithm>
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
#include "support/make_shape.h"

namespace specula {
namespace {

using testing::make_shape;

std::unique_ptr<Shape> random_shape(int kind, const glm::dvec3& c, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const TransformStep move{TransformStep::Kind::Translate, c, {}};
    const TransformStep rotate{
        TransformStep::Kind::Rotate, glm::dvec3(90 * u(rng), 90 * u(rng), 90 * u(rng)), {}};
    switch (kind) {
        case 0:
            return make_shape("sphere", {{"radius", 0.6 + 0.3 * u(rng)}}, Transform({move}));
        case 1: {
            const glm::dvec3 s(1.0 + 0.5 * u(rng), 1.0 + 0.5 * u(rng), 1.0 + 0.5 * u(rng));
            return make_shape("sphere", {{"radius", 0.6}},
                              Transform({{TransformStep::Kind::Scale, s, {}}, rotate, move}));
        }
        case 2: {
            const glm::dvec3 h(0.5 + 0.2 * u(rng), 0.5 + 0.2 * u(rng), 0.5 + 0.2 * u(rng));
            return make_shape("box", {{"min", -h}, {"max", h}}, Transform({rotate, move}));
        }
        default: {
            const glm::dvec3 n = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)));
            return make_shape("plane", {{"normal", n}, {"offset", glm::dot(n, c)}}, Transform());
        }
    }
}

// The crossings as the nearest-hit search finds them, asked again just past each: every
// see-through one before the first opaque one, and that one.
struct Stepped {
    std::vector<std::pair<float, int>> hits;
    bool stopped = false;
    float stop_t = 0.0f;
    int stop_object = -1;
};
Stepped stepped(const Geometry& geo, const glm::vec3& o, const glm::vec3& d, float tmin, float tmax,
                const std::vector<char>& opaque) {
    Stepped s;
    Hit h;
    while (int(s.hits.size()) <= Crossings::kMax && geo.intersect(o, d, tmin, tmax, h)) {
        if (opaque[std::size_t(h.object)]) {
            s.stopped = true;
            s.stop_t = h.t;
            s.stop_object = h.object;
            break;
        }
        s.hits.emplace_back(h.t, h.object);
        tmin = std::nextafter(h.t, INFINITY);
    }
    return s;
}

TEST(Crossings, OneSearchFindsWhatTheNearestHitFindsAskedPastEachHit) {
    std::mt19937_64 rng(20261225);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int compared = 0, several = 0, stops = 0, user_hits = 0, plane_hits = 0, packed = 0;
    for (int scene = 0; scene < 60; ++scene) {
        std::vector<std::unique_ptr<Shape>> shapes;
        std::vector<const Shape*> raw;
        std::vector<int> kinds;
        std::vector<char> opaque;
        const int count = 3 + scene % 6;
        for (int i = 0; i < count; ++i) {
            // Planes are rare, so that rays reach the shapes behind them.
            const int kind = i == 0 && scene % 4 == 0 ? 3 : int(rng() % 3);
            shapes.push_back(random_shape(kind, 2.0 * glm::dvec3(u(rng), u(rng), u(rng)), rng));
            raw.push_back(shapes.back().get());
            kinds.push_back(kind);
            opaque.push_back(char(scene % 3 != 0 && rng() % 4 == 0));
        }
        const Geometry geo(raw);
        Crossings c;
        RayBatch batch;
        std::vector<Stepped> wanted;
        for (int r = 0; r < 200; ++r) {
            const glm::vec3 o(glm::dvec3(u(rng), u(rng), u(rng)) * 5.0);
            const glm::vec3 to(glm::dvec3(u(rng), u(rng), u(rng)) * 1.5);
            const glm::vec3 d = glm::normalize(to - o);
            const float tmax = 12.0f;
            const Stepped want = stepped(geo, o, d, 1e-3f, tmax, opaque);
            batch.push(o, d, 1e-3f, tmax);
            wanted.push_back(want);
            if (int(want.hits.size()) > Crossings::kMax) continue;
            ASSERT_TRUE(geo.crossings(o, d, 1e-3f, tmax, opaque.data(), true, c));
            std::vector<std::pair<float, int>> got;
            for (const Hit& h : c.hits) {
                got.emplace_back(h.t, h.object);
                EXPECT_EQ(h.o, o);
                EXPECT_EQ(h.d, d);
                user_hits += kinds[std::size_t(h.object)] == 1;
                plane_hits += kinds[std::size_t(h.object)] == 3;
            }
            // A ray through an edge meets both triangles there, at one t: one crossing, as
            // the nearest-hit search asked past it finds (and as the tracer, which skips a
            // crossing within the last one's tolerance, takes it).
            std::sort(got.begin(), got.end());
            got.erase(std::unique(got.begin(), got.end()), got.end());
            EXPECT_EQ(got, want.hits) << "scene " << scene << " ray " << r;
            ASSERT_EQ(c.stopped, want.stopped) << "scene " << scene << " ray " << r;
            if (c.stopped) {
                EXPECT_EQ(c.stop.t, want.stop_t);
                EXPECT_EQ(c.stop.object, want.stop_object);
                ++stops;
            }
            ++compared;
            several += got.size() >= 2;
        }
        // The packets: each ray's crossings kept where they are all it meets (and few
        // enough), else blocked, as the same search asked again finds.
        std::vector<char> state;
        CrossingBatch kept;
        geo.occluded_crossings(batch, state, nullptr, opaque.data(), kept);
        for (int r = 0; r < batch.size(); ++r) {
            const Stepped& want = wanted[std::size_t(r)];
            std::vector<std::pair<float, int>> got;
            for (int k = 0; k < kept.count[std::size_t(r)]; ++k) {
                const Hit& h = kept.hits[std::size_t(r * CrossingBatch::kPerRay + k)];
                got.emplace_back(h.t, h.object);
            }
            std::sort(got.begin(), got.end());
            got.erase(std::unique(got.begin(), got.end()), got.end());
            const bool plane = std::any_of(want.hits.begin(), want.hits.end(), [&](auto& h) {
                return kinds[std::size_t(h.second)] == 3;
            });
            const char expect = want.hits.empty() && !want.stopped ? 0
                                : want.stopped || plane            ? CrossingBatch::kBlocked
                                : got.size() < want.hits.size()    ? CrossingBatch::kBlocked
                                                                   : CrossingBatch::kCrossed;
            EXPECT_EQ(state[std::size_t(r)], expect) << "scene " << scene << " ray " << r;
            if (state[std::size_t(r)] != CrossingBatch::kCrossed) continue;
            // The packet kernels round t their own way.
            ASSERT_EQ(got.size(), want.hits.size()) << "scene " << scene << " ray " << r;
            for (std::size_t k = 0; k < got.size(); ++k) {
                EXPECT_EQ(got[k].second, want.hits[k].second);
                EXPECT_NEAR(got[k].first, want.hits[k].first, 1e-5f * want.hits[k].first);
            }
            ++packed;
        }
    }
    EXPECT_GT(packed, 2000);
    // The comparisons must reach what they check.
    EXPECT_GT(compared, 10000);
    EXPECT_GT(several, 2000);
    EXPECT_GT(stops, 500);
    EXPECT_GT(user_hits, 1000);
    EXPECT_GT(plane_hits, 100);
}

// Past Crossings::kMax see-through surfaces the search says so; below it, it answers, and a
// plane search (bounded false) leaves Embree's shapes out.
TEST(Crossings, MoreThanItKeepsIsReportedAndPlanesAloneLeaveTheShapesOut) {
    std::vector<std::unique_ptr<Shape>> shapes;
    std::vector<const Shape*> raw;
    for (int i = 0; i < 40; ++i) {
        const TransformStep move{TransformStep::Kind::Translate, glm::dvec3(0, 0, -3.0 * i), {}};
        shapes.push_back(make_shape("sphere", {{"radius", 1.0}}, Transform({move})));
        raw.push_back(shapes.back().get());
    }
    shapes.push_back(make_shape("plane", {{"normal", glm::dvec3(0, 0, 1)}, {"offset", 2.0}}, {}));
    raw.push_back(shapes.back().get());
    const Geometry geo(raw);
    std::vector<char> opaque(raw.size(), 0);
    Crossings c;
    const glm::vec3 o(0, 0, 5), d(0, 0, -1);
    EXPECT_FALSE(geo.crossings(o, d, 1e-3f, 200.0f, opaque.data(), true, c));
    // The plane, then the first 19 spheres twice (the 19th's far side at 60).
    EXPECT_TRUE(geo.crossings(o, d, 1e-3f, 60.5f, opaque.data(), true, c));
    EXPECT_EQ(c.hits.size(), 1u + 2u * 19u);
    EXPECT_FALSE(c.stopped);
    opaque[5] = 1;
    EXPECT_TRUE(geo.crossings(o, d, 1e-3f, 200.0f, opaque.data(), true, c));
    EXPECT_EQ(c.hits.size(), 1u + 2u * 5u);
    ASSERT_TRUE(c.stopped);
    EXPECT_EQ(c.stop.object, 5);
    EXPECT_FLOAT_EQ(c.stop.t, 5.0f + 15.0f - 1.0f);
    EXPECT_TRUE(geo.crossings(o, d, 1e-3f, 200.0f, opaque.data(), false, c));
    ASSERT_EQ(c.hits.size(), 1u);
    EXPECT_EQ(c.hits[0].object, 40);
    EXPECT_FALSE(c.stopped);
}

}  // namespace
}  // namespace specula
