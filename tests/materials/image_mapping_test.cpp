// SPDX-License-Identifier: Apache-2.0
// The image mappings (materials/mapping/image_mapping.h) against POV-Ray's conventions
// (docs/povray-semantics.md 9.1): every formula and its inverse, the +x meridian seam, the sphere's
// poles, the cylinder's axis, `once`'s bounds, and the binding's placement as the renderer applies
// it (inputs_at: q = placement^-1 * P). The seam and placement checks go through the image pattern
// itself, on a small in-memory texture whose texels name their own column and row.
#include "materials/mapping/image_mapping.h"

#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "imaging/error.h"
#include "imaging/texture.h"
#include "materials/mapping/pattern.h"
#include "materials/model/registry.h"
#include "sceneio/scene_json.h"

namespace specula {
namespace {

constexpr double kPi = 3.1415926535897932384626433832795;
constexpr ImageMapType kPlanar = ImageMapType::planar;
constexpr ImageMapType kSpherical = ImageMapType::spherical;
constexpr ImageMapType kCylindrical = ImageMapType::cylindrical;

ImageCoordinates map(ImageMapType type, const glm::dvec3& q, bool once = false) {
    return image_coordinates(type, q, once);
}

void expect_near(const glm::dvec3& got, const glm::dvec3& want, double tol, const char* what) {
    EXPECT_NEAR(got.x, want.x, tol) << what;
    EXPECT_NEAR(got.y, want.y, tol) << what;
    EXPECT_NEAR(got.z, want.z, tol) << what;
}

TEST(ImageMapping, PlanarIsXAndYOfThePoint) {
    const ImageCoordinates c = map(kPlanar, {0.25, 0.75, -3.0});
    ASSERT_TRUE(c.ok);
    EXPECT_EQ(c.s, 0.25);
    EXPECT_EQ(c.t, 0.75);
    // Without `once` there is no bound: the pattern wraps, the mapping does not.
    const ImageCoordinates far = map(kPlanar, {-2.5, 7.25, 1.0});
    ASSERT_TRUE(far.ok);
    EXPECT_EQ(far.s, -2.5);
    EXPECT_EQ(far.t, 7.25);
}

// POV-Ray's longitude is 0 on +x and grows towards its +z, which is Specula's -z; latitude
// is 0 at -y. Points exact in double along the axes give exact quarters.
TEST(ImageMapping, SphericalConventionsOnTheAxes) {
    struct Case {
        glm::dvec3 q;
        double s, t;
    };
    const Case cases[] = {
        {{1, 0, 0}, 0.0, 0.5},  {{0, 0, -1}, 0.25, 0.5}, {{-1, 0, 0}, 0.5, 0.5},
        {{0, 0, 1}, 0.75, 0.5}, {{0, -1, 0}, 0.0, 0.0},  {{0, 1, 0}, 0.0, 1.0},
        {{3, 0, 0}, 0.0, 0.5},  // the radius is ignored
    };
    for (const Case& k : cases) {
        const ImageCoordinates c = map(kSpherical, k.q);
        ASSERT_TRUE(c.ok);
        EXPECT_NEAR(c.s, k.s, 1e-15) << k.q.x << " " << k.q.y << " " << k.q.z;
        EXPECT_NEAR(c.t, k.t, 1e-15) << k.q.x << " " << k.q.y << " " << k.q.z;
    }
    // 45 degrees up on the -z meridian: t = 1/2 + (pi/4)/pi = 3/4.
    const ImageCoordinates c = map(kSpherical, {0, 1, -1});
    EXPECT_NEAR(c.s, 0.25, 1e-15);
    EXPECT_NEAR(c.t, 0.75, 1e-15);
    // 60 degrees round from +x towards -z, at the equator: s = 1/6.
    EXPECT_NEAR(map(kSpherical, {0.5, 0, -std::sqrt(0.75)}).s, 1.0 / 6.0, 1e-15);
    EXPECT_FALSE(map(kSpherical, {0, 0, 0}).ok);  // the centre has no direction
}

TEST(ImageMapping, CylindricalConventions) {
    const ImageCoordinates a = map(kCylindrical, {2, 0.3, 0});
    ASSERT_TRUE(a.ok);
    EXPECT_EQ(a.s, 0.0);
    EXPECT_EQ(a.t, 0.3);  // the height, not normalised
    const ImageCoordinates b = map(kCylindrical, {0, 2.5, -0.5});
    ASSERT_TRUE(b.ok);
    EXPECT_NEAR(b.s, 0.25, 1e-15);  // Specula's -z, POV-Ray's +z
    EXPECT_EQ(b.t, 2.5);
    EXPECT_NEAR(map(kCylindrical, {-1, -4, 0}).s, 0.5, 1e-15);
    EXPECT_NEAR(map(kCylindrical, {0, 0, 7}).s, 0.75, 1e-15);
}

// Forward then inverse over a grid of (s, t): every map gives back its (s, t). The sphere's
// poles are left out (s is 0 there by definition, below) and the seam s = 0 is included.
TEST(ImageMapping, ForwardThenInverseRoundTrips) {
    for (ImageMapType type : {kPlanar, kSpherical, kCylindrical}) {
        for (int i = 0; i < 64; ++i) {
            for (int j = 1; j < 64; ++j) {
                const double s = i / 64.0, t = j / 64.0;
                const glm::dvec3 p = image_surface_point(type, s, t);
                const ImageCoordinates c = map(type, p);
                ASSERT_TRUE(c.ok) << int(type) << " " << s << " " << t;
                // The seam: s = 0 may come back as 0 or as a hair below 1 (the same meridian).
                const double ds = std::remainder(c.s - s, 1.0);
                EXPECT_NEAR(ds, 0.0, 1e-6) << int(type) << " s " << s << " t " << t;
                EXPECT_NEAR(c.t, t, 1e-6) << int(type) << " s " << s << " t " << t;
            }
        }
    }
}

// Inverse then forward on random surface points: the point comes back (spherical: its
// direction on the unit sphere; cylindrical: its projection onto the unit cylinder, at its
// own height; planar: its projection onto z = 0).
TEST(ImageMapping, InverseThenForwardGivesThePointBack) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int n = 0; n < 2000; ++n) {
        const glm::dvec3 q(u(rng), u(rng), u(rng));
        ImageCoordinates c = map(kPlanar, q);
        ASSERT_TRUE(c.ok);
        expect_near(image_surface_point(kPlanar, c.s, c.t), {q.x, q.y, 0.0}, 1e-12, "planar");

        c = map(kSpherical, q);
        ASSERT_TRUE(c.ok);
        EXPECT_GE(c.s, 0.0);
        EXPECT_LE(c.s, 1.0);
        EXPECT_GE(c.t, 0.0);
        EXPECT_LE(c.t, 1.0);
        expect_near(image_surface_point(kSpherical, c.s, c.t), glm::normalize(q), 1e-6,
                    "spherical");

        c = map(kCylindrical, q);
        ASSERT_TRUE(c.ok);
        const double ring = std::hypot(q.x, q.z);
        expect_near(image_surface_point(kCylindrical, c.s, c.t), {q.x / ring, q.y, q.z / ring},
                    1e-6, "cylindrical");
    }
}

// Across the +x meridian: Specula's z < 0 is POV-Ray's z' > 0, the start of the circle (s
// just above 0); z > 0 is its end (s just below 1). On the meridian itself s = 0 exactly.
// POV-Ray's acos(x / ring) is ill-conditioned there: x / ring = 1 - eps^2 / 2 carries an
// absolute rounding of ulp(1) / 2, so the angle is off by about 1.1e-16 / eps (the tolerance
// below, with 2x to spare); under eps ~ 1.5e-8 it rounds to 1 and the angle to 0.
TEST(ImageMapping, SeamOnThePlusXMeridian) {
    for (ImageMapType type : {kSpherical, kCylindrical}) {
        for (double eps : {1e-2, 1e-4, 1e-6, 1e-7}) {
            const ImageCoordinates before = map(type, {1, 0.25, -eps});
            const ImageCoordinates after = map(type, {1, 0.25, eps});
            ASSERT_TRUE(before.ok && after.ok);
            const double want = std::atan(eps) / (2 * kPi), tol = 2.2e-16 / eps / (2 * kPi);
            EXPECT_GT(before.s, 0.0);
            EXPECT_NEAR(before.s, want, tol) << eps;
            EXPECT_LT(after.s, 1.0);
            EXPECT_NEAR(after.s, 1.0 - want, tol) << eps;
        }
        EXPECT_EQ(map(type, {1, 0.25, 0.0}).s, 0.0);
        EXPECT_EQ(map(type, {1, 0.25, -0.0}).s, 0.0);
        // Closer than that, x / ring rounds to 1 while z is still nonzero, so acos gives 0:
        // s = 0 before the seam, and after it the mirror gives exactly 2 pi, s = 1. That is
        // POV-Ray's arithmetic too, and 1 wraps to the same texel column as 0 (below).
        for (double eps : {1e-9, 1e-12, 1e-20}) {
            EXPECT_EQ(map(type, {1, 0.25, -eps}).s, 0.0) << eps;
            EXPECT_EQ(map(type, {1, 0.25, eps}).s, 1.0) << eps;
        }
    }
}

// At the poles the longitude is undefined: POV-Ray takes 0, and nothing is NaN however close
// to the axis the point is.
TEST(ImageMapping, SpherePolesGiveSZeroAndNoNaN) {
    for (double r : {1e-100, 1e-3, 1.0, 1e100}) {
        const ImageCoordinates north = map(kSpherical, {0, r, 0});
        const ImageCoordinates south = map(kSpherical, {0, -r, 0});
        ASSERT_TRUE(north.ok && south.ok) << r;
        EXPECT_EQ(north.s, 0.0);
        EXPECT_EQ(north.t, 1.0);
        EXPECT_EQ(south.s, 0.0);
        EXPECT_EQ(south.t, 0.0);
    }
    for (double eps : {1e-8, 1e-15, 1e-30, 1e-200}) {
        for (const glm::dvec3 q : {glm::dvec3(eps, 1, 0), glm::dvec3(0, 1, eps),
                                   glm::dvec3(-eps, -1, -eps), glm::dvec3(eps, -1, eps)}) {
            const ImageCoordinates c = map(kSpherical, q);
            ASSERT_TRUE(c.ok);
            EXPECT_TRUE(std::isfinite(c.s) && std::isfinite(c.t)) << eps;
            EXPECT_GE(c.s, 0.0);
            EXPECT_LE(c.s, 1.0);
            EXPECT_NEAR(c.t, q.y > 0 ? 1.0 : 0.0, 1e-8);
        }
    }
}

// The cylinder's axis has no longitude: no answer, at any height, with or without once.
TEST(ImageMapping, CylinderAxisHasNoAnswer) {
    for (double y : {-2.0, 0.0, 0.5, 1.0, 3.0}) {
        EXPECT_FALSE(map(kCylindrical, {0, y, 0}).ok) << y;
        EXPECT_FALSE(map(kCylindrical, {0, y, 0}, true).ok) << y;
    }
    EXPECT_TRUE(map(kCylindrical, {1e-100, 0.5, 0}).ok);  // off the axis, however little
    // ... down to where x^2 underflows (|x| < 1e-154 next to y = 0.5): that counts as the axis.
    EXPECT_FALSE(map(kCylindrical, {1e-300, 0.5, 0}).ok);
}

// `once`: planar keeps [0, 1]^2 (edges included), cylindrical keeps heights [0, 1], spherical
// has no bound (the sphere is covered once anyway).
TEST(ImageMapping, OnceBounds) {
    EXPECT_TRUE(map(kPlanar, {0, 0, 5}, true).ok);
    EXPECT_TRUE(map(kPlanar, {1, 1, -5}, true).ok);
    EXPECT_TRUE(map(kPlanar, {0.5, 0.5, 0}, true).ok);
    for (const glm::dvec3 q : {glm::dvec3(-1e-12, 0.5, 0), glm::dvec3(1 + 1e-12, 0.5, 0),
                               glm::dvec3(0.5, -1e-12, 0), glm::dvec3(0.5, 1 + 1e-12, 0)}) {
        EXPECT_FALSE(map(kPlanar, q, true).ok) << q.x << " " << q.y;
        EXPECT_TRUE(map(kPlanar, q, false).ok);
    }
    EXPECT_TRUE(map(kCylindrical, {1, 0, 0}, true).ok);
    EXPECT_TRUE(map(kCylindrical, {1, 1, 0}, true).ok);
    EXPECT_FALSE(map(kCylindrical, {1, -1e-12, 0}, true).ok);
    EXPECT_FALSE(map(kCylindrical, {1, 1 + 1e-12, 0}, true).ok);
    EXPECT_TRUE(map(kSpherical, {1, 5, 0}, true).ok);
}

// ---- Through the image pattern: which texel a mapped point reads. ----

// A texture whose texel (x, y) is (x, y, 0.5): a lookup says which texel it read.
class IndexTextures final : public TextureSource {
  public:
    IndexTextures(int w, int h) : tex_(std::make_shared<Texture>()) {
        tex_->path = "/mem/index.exr";
        tex_->colorspace = "raw";
        tex_->width = w;
        tex_->height = h;
        tex_->channels = 3;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                tex_->texels.insert(tex_->texels.end(), {float(x), float(y), 0.5f});
    }
    std::shared_ptr<const Texture> get(const std::string&, const std::string&) override {
        return tex_;
    }

  private:
    std::shared_ptr<Texture> tex_;
};

std::unique_ptr<Pattern> image_pattern(TextureSource& textures,
                                       std::map<std::string, ParamValue> given) {
    const PatternPlugin* p = Registry::global().find<PatternPlugin>("image");
    if (!p) throw std::logic_error("no image pattern");
    given.emplace("file", std::string("index.exr"));
    std::unique_ptr<Pattern> pat = p->create(validate_params(p->info().schema, given, "test: "));
    pat->prepare({&textures, "test: /materials/m/color"});
    return pat;
}

glm::dvec3 colour(const Pattern& p, const glm::dvec3& q) {
    return p.color({q, {}, {}}, SurfaceInteraction{}).rgb;
}

// Nearest: the column flips from 0 to w - 1 exactly at the meridian (the meridian itself, and
// the s = 1 rounding case, read column 0); bilinear is continuous across it, both sides
// tending to the mean of columns 0 and w - 1 (the repeat wrap joins them).
TEST(ImageMapping, SeamColourIsContinuousThroughThePattern) {
    IndexTextures tex(8, 4);
    const auto nearest = image_pattern(tex, {{"map_type", std::string("spherical")}});
    EXPECT_EQ(colour(*nearest, {1, 0.1, -1e-6}).x, 0.0);
    EXPECT_EQ(colour(*nearest, {1, 0.1, 1e-6}).x, 7.0);
    EXPECT_EQ(colour(*nearest, {1, 0.1, 0.0}).x, 0.0);
    EXPECT_EQ(colour(*nearest, {1, 0.1, 1e-20}).x, 0.0);  // s = 1 wraps to column 0
    // Row: latitude 0.1 / |q| above the equator, t slightly above 1/2, row 1 of 4 counted
    // from the top (rows grow downwards while t grows upwards).
    EXPECT_EQ(colour(*nearest, {1, 0.1, -1e-6}).y, 1.0);

    const auto bilinear = image_pattern(
        tex, {{"map_type", std::string("spherical")}, {"filter", std::string("bilinear")}});
    for (double eps : {1e-3, 1e-6, 1e-9}) {
        const glm::dvec3 a = colour(*bilinear, {1, 0.1, -eps});
        const glm::dvec3 b = colour(*bilinear, {1, 0.1, eps});
        // Column 7 (value 7) weighs 1/2 - 8 s before the seam and 1/2 + 8 (1 - s) after it,
        // column 0 (value 0) the rest: POV-Ray's bilinear weights with the nudge of 1e-10.
        const double sa = map(kSpherical, {1, 0.1, -eps}).s;
        const double sb = map(kSpherical, {1, 0.1, eps}).s;
        EXPECT_NEAR(a.x, 7 * (0.5 - 8 * sa - 1e-10), 1e-9) << eps;
        EXPECT_NEAR(b.x, 7 * (0.5 + 8 * (1 - sb) - 1e-10), 1e-9) << eps;
        EXPECT_NEAR(a.x, b.x, 120 * eps) << eps;  // continuous: the jump shrinks with eps
        EXPECT_NEAR(a.y, b.y, 1e-6) << eps;
    }
}

// The sphere's poles read column 0. Rows follow docs/povray-semantics.md 9.1 to the letter: row =
// wrap(-(t h + 1e-10), h), so the south pole (t = 0) reads the bottom row, and so does the north
// pole itself (t = 1 exactly: -(h + 1e-10) wraps to just below h), while a hair below the north
// pole reads the top row. POV-Ray computes the same; it is confined to the exact pole.
TEST(ImageMapping, PolesReadColumnZeroOfTheEdgeRows) {
    IndexTextures tex(8, 4);
    const auto p = image_pattern(tex, {{"map_type", std::string("spherical")}});
    EXPECT_EQ(colour(*p, {0, -1, 0}), glm::dvec3(0, 3, 0.5));
    EXPECT_EQ(colour(*p, {0, 1, 0}), glm::dvec3(0, 3, 0.5));
    EXPECT_EQ(colour(*p, {1e-4, 1, 0}), glm::dvec3(0, 0, 0.5));
    EXPECT_EQ(colour(*p, {1e-4, -1, 0}), glm::dvec3(0, 3, 0.5));
    const auto bilinear = image_pattern(
        tex, {{"map_type", std::string("spherical")}, {"filter", std::string("bilinear")}});
    for (const glm::dvec3 q : {glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0)}) {
        const glm::dvec3 c = colour(*bilinear, q);
        EXPECT_TRUE(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z));
    }
}

// The binding's placement, as inputs_at applies it: q = placement^-1 * P. With the suite's
// wall placement (scale x by 2, then move by -1 in x) the unit image square lands on
// [-1, 1] x [0, 1] of the object, the top-left texel at the top-left.
TEST(ImageMapping, PlacementMapsTheImageOntoTheIntendedSquare) {
    const Scene s = load_scene_text(R"({
      "materials": {"m": {"color": {"pattern": "image", "file": "index.exr",
                                    "transform": [{"scale": [2, 1, 1]},
                                                  {"translate": [-1, 0, 0]}]}}},
      "objects": [{"type": "plane", "material": "m"}]})",
                                    "t.json");
    const BindingPtr* b = std::get_if<BindingPtr>(&s.materials.at(0).color);
    ASSERT_TRUE(b && *b);
    const glm::dmat4 from_object = (*b)->placement.inverse();  // as compile_binding takes it
    const auto q_of = [&](const glm::dvec3& P) {
        return glm::dvec3(from_object * glm::dvec4(P, 1.0));
    };
    expect_near(q_of({-1, 0, 0.3}), {0, 0, 0.3}, 1e-15, "bottom-left corner");
    expect_near(q_of({1, 1, 0}), {1, 1, 0}, 1e-15, "top-right corner");
    expect_near(q_of({0, 0.5, 0}), {0.5, 0.5, 0}, 1e-15, "centre");

    IndexTextures tex(4, 2);  // two rows: row 0 is the top half of the square
    const auto p = image_pattern(tex, {});
    const auto texel = [&](const glm::dvec3& P) {
        const glm::dvec3 c = colour(*p, q_of(P));
        return glm::ivec2(int(c.x), int(c.y));
    };
    EXPECT_EQ(texel({-0.9, 0.9, 0}), glm::ivec2(0, 0));  // top-left
    EXPECT_EQ(texel({0.9, 0.9, 0}), glm::ivec2(3, 0));   // top-right
    EXPECT_EQ(texel({-0.9, 0.1, 0}), glm::ivec2(0, 1));  // bottom-left
    EXPECT_EQ(texel({0.9, 0.1, 0}), glm::ivec2(3, 1));   // bottom-right
    EXPECT_EQ(texel({-0.4, 0.6, 0}), glm::ivec2(1, 0));  // each column half a unit wide
    EXPECT_EQ(texel({1.1, 0.9, 0}), glm::ivec2(0, 0));   // the next tile starts at x = 1
    EXPECT_EQ(texel({-1.1, 0.9, 0}), glm::ivec2(3, 0));  // and the previous ends at -1
}

// The textbook texture-surface transformation u = a_u s + b_u t + c_u, v = a_v s + b_v t + c_v,
// scanned inversely: the point (u, v) reads the texel at (s, t). Here the image covers u in
// [0.25, 0.75] (a_u = 0.5, c_u = 0.25) and v in [0, 2] (a_v = 0, b_v = 2), sheared by b_u.
TEST(ImageMapping, TextureSurfaceTransformIsScannedInversely) {
    IndexTextures tex(4, 2);
    const auto p = image_pattern(tex, {{"u_from_st", glm::dvec3(0.5, 0.1, 0.25)},
                                       {"v_from_st", glm::dvec3(0, 2, 0)},
                                       {"once", true}});
    const auto texel_at_st = [&](double s, double t) {
        // (u, v) of texture point (s, t), then the lookup must come back to (s, t)'s texel.
        const glm::dvec3 q(0.5 * s + 0.1 * t + 0.25, 2 * t, 0.0);
        const PatternColor c = p->color({q, {}, {}}, SurfaceInteraction{});
        EXPECT_EQ(c.transmit, 0.0) << s << ", " << t;
        return glm::ivec2(int(c.rgb.x), int(c.rgb.y));
    };
    EXPECT_EQ(texel_at_st(0.1, 0.9), glm::ivec2(0, 0));   // top-left texel
    EXPECT_EQ(texel_at_st(0.9, 0.9), glm::ivec2(3, 0));   // top-right
    EXPECT_EQ(texel_at_st(0.6, 0.2), glm::ivec2(2, 1));   // bottom row, third column
    EXPECT_EQ(texel_at_st(0.3, 0.45), glm::ivec2(1, 1));  // just below the middle
    // Outside the single copy: u = 0.2 is s = -0.1 at t = 0 (transparent white).
    const PatternColor off = p->color({{0.2, 0.0, 0.0}, {}, {}}, SurfaceInteraction{});
    EXPECT_EQ(off.transmit, 1.0);
    EXPECT_EQ(off.rgb, glm::dvec3(1.0));
}

TEST(ImageMapping, SingularTextureSurfaceTransformIsRefused) {
    const PatternPlugin* p = Registry::global().find<PatternPlugin>("image");
    ASSERT_TRUE(p);
    const ParamSet params = validate_params(p->info().schema,
                                            {{"file", std::string("x.png")},
                                             {"u_from_st", glm::dvec3(1, 2, 0)},
                                             {"v_from_st", glm::dvec3(2, 4, 0)}},
                                            "test: ");
    EXPECT_NE(p->info().check(params).find("can be inverted"), std::string::npos);
}

// The footprint reaches the texture in texels: a pixel step of a whole image width along x
// makes the summed-area filter average the whole row it stands in, exactly.
TEST(ImageMapping, FootprintIsCarriedThroughThePlanarMapInTexels) {
    IndexTextures tex(4, 2);
    const auto p = image_pattern(tex, {{"filter", std::string("sat")}});
    const glm::dvec3 q(0.375, 0.25, 0.0);  // the centre of texel (1, 1)
    // POV-Ray's +1e-10 nudge moves the point by that much of a texel (x 4, 2 texels a unit).
    constexpr double kNudged = 1e-9;
    const PatternColor point = p->color({q, {}, {}}, SurfaceInteraction{});
    EXPECT_NEAR(point.rgb.x, 1.0, kNudged);  // no footprint: that texel (bilinear at its centre)
    EXPECT_NEAR(point.rgb.y, 1.0, kNudged);
    const PatternColor wide = p->color({q, {1.0, 0, 0}, {0, 0, 0}}, SurfaceInteraction{});
    EXPECT_NEAR(wide.rgb.x, 1.5, kNudged);  // columns 0..3 averaged
    EXPECT_NEAR(wide.rgb.y, 1.0, kNudged);  // still row 1 only
    // y grows up the image while rows grow down: a step in y spans the rows.
    const PatternColor tall = p->color({q, {0, 0, 0}, {0, 1.0, 0}}, SurfaceInteraction{});
    EXPECT_NEAR(tall.rgb.x, 1.0, kNudged);
    EXPECT_NEAR(tall.rgb.y, 0.5, kNudged);  // rows 0 and 1 averaged
}

TEST(ImageMapping, NoTextureSourceIsAClearError) {
    const PatternPlugin* p = Registry::global().find<PatternPlugin>("image");
    ASSERT_TRUE(p);
    auto pat =
        p->create(validate_params(p->info().schema, {{"file", std::string("a.png")}}, "test: "));
    try {
        pat->prepare({nullptr, "s.json: /materials/m/color"});
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(
            std::string(e.what()).rfind("s.json: /materials/m/color/file: cannot read 'a.png'", 0),
            0u)
            << e.what();
    }
}

}  // namespace
}  // namespace specula
