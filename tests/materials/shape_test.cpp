// SPDX-License-Identifier: Apache-2.0
// The built-in shapes: POV-Ray's uv maps at points worked by hand, normals under non-uniform
// placements, inside tests and bounds. Each shape is created as the renderer creates it.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "materials/model/registry.h"

namespace specula {
namespace {

std::unique_ptr<Shape> make(const std::string& name, const std::map<std::string, ParamValue>& given,
                            const Placement& place = {}, const RenderFrame& frame = {}) {
    const ShapePlugin* p = Registry::global().find<ShapePlugin>(name);
    if (!p) throw std::logic_error("no shape " + name);
    return p->create(validate_params(p->info().schema, given, "test: "), Transform(place.steps()),
                     frame);
}

// Decodes a hit of the ray from `o` along `d` (unit) at distance t, with everything filled.
SurfaceInteraction hit(const Shape& s, glm::vec3 o, glm::vec3 d, float t, unsigned prim = 0) {
    SurfaceInteraction si{};
    si.P = o + t * d;
    si.prim = prim;
    s.decode({o, d, t, prim, {0, 0}, {0, 0, 0}}, si, Fill{true, true, true});
    return si;
}

TEST(SphereShape, UvIsPovRaysSphericalMapInItsAxes) {
    const auto s = make("sphere", {{"center", glm::dvec3(0)}, {"radius", 2.0}});
    // From +x looking back: u = 0, v = 0.5 at the equator.
    SurfaceInteraction a = hit(*s, {5, 0, 0}, {-1, 0, 0}, 3);
    EXPECT_NEAR(a.uv.x, 0, 1e-6);
    EXPECT_NEAR(a.uv.y, 0.5, 1e-6);
    // POV-Ray's +z (Specula's -z) is u = 0.25; -x is 0.5; POV-Ray's -z is 0.75.
    EXPECT_NEAR(hit(*s, {0, 0, -5}, {0, 0, 1}, 3).uv.x, 0.25, 1e-6);
    EXPECT_NEAR(hit(*s, {-5, 0, 0}, {1, 0, 0}, 3).uv.x, 0.5, 1e-6);
    EXPECT_NEAR(hit(*s, {0, 0, 5}, {0, 0, -1}, 3).uv.x, 0.75, 1e-6);
    // The top pole is v = 1.
    EXPECT_NEAR(hit(*s, {0, 5, 0}, {0, -1, 0}, 3).uv.y, 1, 1e-6);
    // dP/du at u = 0 on the equator points along POV-Ray's +z, length 2 pi r.
    EXPECT_NEAR(a.dpdu.z, -2 * M_PI * 2, 1e-4);
    EXPECT_NEAR(a.dpdv.y, M_PI * 2, 1e-4);
    EXPECT_NEAR(a.Ng.x, 1, 1e-6);
}

TEST(SphereShape, EllipsoidNormalIsTheInverseTranspose) {
    const auto s = make("sphere", {{"radius", 1.0}}, Placement().scale({2, 1, 1}));
    // The ellipsoid x^2/4 + y^2 = 1 at (sqrt 2, sqrt 0.5): normal ~ (x/4, y) = (0.354, 0.707).
    const glm::dvec3 p(std::sqrt(2.0), std::sqrt(0.5), 0);
    float t;
    glm::vec3 Ng;
    const glm::vec3 o(glm::dvec3(p) + glm::dvec3(0, 3, 0)), d(0, -1, 0);
    ASSERT_TRUE(s->intersect(0, o, d, 0, 10, t, Ng));
    EXPECT_NEAR(t, 3, 1e-5);
    const SurfaceInteraction si = hit(*s, o, d, t);
    const glm::dvec3 want = glm::normalize(glm::dvec3(p.x / 4, p.y, 0));
    EXPECT_NEAR(si.Ng.x, want.x, 1e-6);
    EXPECT_NEAR(si.Ng.y, want.y, 1e-6);
    // The object-space point lies on the unit sphere to double precision (the float ray's).
    EXPECT_NEAR(glm::length(si.P_object), 1, 1e-14);
    EXPECT_TRUE(s->inside({1.9, 0, 0}));
    EXPECT_FALSE(s->inside({0, 1.1, 0}));
    const Aabb b = s->bounds();
    EXPECT_NEAR(b.hi.x, 2, 1e-12);
    EXPECT_NEAR(b.hi.y, 1, 1e-12);
}

TEST(BoxShape, UvIsPovRaysCubeCross) {
    // A unit box: face centres land in the middle of their cross cells.
    const auto b = make("box", {{"min", glm::dvec3(0)}, {"max", glm::dvec3(1)}});
    // Face 0 (-x, triangles 0-1): u = p_z'/4, v = 1/3 + p_y/3 with p_z' = 1 - z.
    SurfaceInteraction a = hit(*b, {-1, 0.5, 0.25}, {1, 0, 0}, 1, 0);
    EXPECT_NEAR(a.uv.x, 0.75 / 4, 1e-6);
    EXPECT_NEAR(a.uv.y, 0.5, 1e-6);
    EXPECT_EQ(a.P_object.x, 0);  // on its face exactly
    // Face 3 (+y, triangles 6-7): u = 1/4 + x/4, v = 1 - p_z'/3.
    SurfaceInteraction top = hit(*b, {0.5, 2, 0.25}, {0, -1, 0}, 1, 6);
    EXPECT_NEAR(top.uv.x, 0.375, 1e-6);
    EXPECT_NEAR(top.uv.y, 1 - 0.75 / 3, 1e-6);
    EXPECT_NEAR(top.Ng.y, 1, 1e-6);
}

TEST(PlaneShape, UvIsTheWorldXAndYWhateverThePlacement) {
    // POV-Ray's fallback (no UVCoord for planes): world x and y, so render space plus origin.
    const auto p = make("plane", {{"normal", glm::dvec3(0, 0, 1)}, {"offset", 0.0}},
                        Placement().rotate({0, 20, 0}).translate({0.1, 0.2, 0}),
                        RenderFrame{glm::dvec3(100, 0, 0)});
    const glm::vec3 o(0.3f, 0.4f, 5.0f), d(0, 0, -1);
    // Where the ray meets the plane in render space:
    const Transform t(Placement().rotate({0, 20, 0}).translate({0.1, 0.2, 0}).steps());
    const glm::dvec3 n = t.normal({0, 0, 1});
    const double off = glm::dot(n, t.point({0, 0, 0}));
    const double dist = (off - glm::dot(n, glm::dvec3(o))) / glm::dot(n, glm::dvec3(d));
    const SurfaceInteraction si = hit(*p, o, d, float(dist));
    EXPECT_NEAR(si.uv.x, 100.3, 1e-4);
    EXPECT_NEAR(si.uv.y, 0.4, 1e-6);
    EXPECT_NEAR(si.P_object.z, 0, 1e-15);  // on the plane to double precision
    EXPECT_TRUE(p->bounds().infinite);
}

}  // namespace
}  // namespace specula
