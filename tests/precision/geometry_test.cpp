// SPDX-License-Identifier: Apache-2.0
// Geometric robustness of hits and secondary rays: spheres, planes and boxes at 1e-4, 1, 1e4
// and 1e6 scale, 1e6 from the origin, and seen and lit at grazing angles. Each scene is the
// same scene scaled, so a convex object alone must show (docs/precision.md):
// - no shadow acne: with shadows on, every pixel lit at N.L > kLitCosine is as bright as with
//   the light shadowless (a convex solid cannot shadow its own lit side);
// - no self-intersection: as a perfect mirror it reflects only the background (every pixel
//   is exactly the background colour: a reflected ray that hit its own surface would darken);
// - no lost hits: the pixels it covers are those it covers at scale 1, but for a few on its
//   outline.
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "materials/registry.h"
#include "renderer/geometry.h"
#include "renderer/render.h"
#include "sceneio/scene_json.h"

namespace specula {
namespace {

constexpr int kW = 64, kH = 48;
const glm::vec3 kBackground(0.25f, 0.5f, 0.75f);
// Below this N.L a shadow ray leaves nearly tangent to the surface, and the documented limit
// applies (docs/precision.md: the shadow tolerance against the hit point's error).
constexpr float kLitCosine = 0.02f;

std::string num(double x) {
    std::ostringstream o;
    o.precision(17);
    o << x;
    return o.str();
}
std::string vec(double x, double y, double z) {
    return "[" + num(x) + ", " + num(y) + ", " + num(z) + "]";
}

enum class Shape { Sphere, Plane, Box };
enum class View { Front, Grazing };

struct Setup {
    Shape shape;
    double scale;   // the scene's size: sphere radius, box half-side, plane depth below 0
    double offset;  // everything moved by (offset, offset, offset) from the origin
    View view = View::Front;
};

std::string describe(const Setup& s) {
    const char* shapes[] = {"sphere", "plane", "box"};
    return std::string(shapes[int(s.shape)]) + " scale " + num(s.scale) + " offset " +
           num(s.offset) + (s.view == View::Grazing ? " grazing" : "");
}

// The scene of `s` with material "lit" (Lambert, kd 1) or "mirror" (kr 1 only).
std::string scene(const Setup& s, bool mirror, bool shadows) {
    const double k = s.scale, o = s.offset;
    auto at = [&](double x, double y, double z) { return vec(o + k * x, o + k * y, o + k * z); };
    std::string camera, light;
    if (s.view == View::Front) {
        camera = "\"location\": " + at(0.3, 1.5, 4) + ", \"look_at\": " + at(0, 0, 0);
        light = at(3, 5, 4);
    } else {
        // The camera 1/100 above the plane y = -1 (the sphere's and box's bottom), looking
        // along it; the light low over it as well, so that both rays graze.
        camera = "\"location\": " + at(0, -0.99, 6) + ", \"look_at\": " + at(0, -1, -6);
        light = at(2, -0.9, -20);
    }
    std::string object;
    switch (s.shape) {
        case Shape::Sphere:
            object = "{\"type\": \"sphere\", \"center\": " + at(0, 0, 0) +
                     ", \"radius\": " + num(k) + ", \"material\": \"m\"}";
            break;
        case Shape::Plane:
            object = "{\"type\": \"plane\", \"normal\": [0, 1, 0], \"offset\": " + num(o - k) +
                     ", \"material\": \"m\"}";
            break;
        case Shape::Box:
            object = "{\"type\": \"box\", \"min\": " + at(-1, -1, -1) +
                     ", \"max\": " + at(1, 1, 1) + ", \"material\": \"m\"}";
            break;
    }
    const std::string material = mirror ? R"({"mirror": {"kr": [1, 1, 1]}})"
                                        : R"({"color": [1, 1, 1], "lambert": {"kd": 1}})";
    return "{\"image\": {\"width\": " + std::to_string(kW) + ", \"height\": " + std::to_string(kH) +
           "}, \"camera\": {" + camera + ", \"angle\": 50}, \"background\": [0.25, 0.5, 0.75]," +
           " \"lights\": [{\"type\": \"point\", \"position\": " + light +
           ", \"shadows\": " + (shadows ? "true" : "false") +
           "}], \"materials\": {\"m\": " + material + "}, \"objects\": [" + object + "]}";
}

Image render_scene(const std::string& text) {
    RenderOptions o;
    o.threads = 2;
    return render(load_scene_text(text, "geometry.json"), o);
}

bool is_background(const glm::vec3& c) {
    return c == kBackground;
}

struct Findings {
    int acne = 0;           // lit pixels darker with shadows on
    int reflected = 0;      // mirror pixels other than the background
    int coverage = 0;       // pixels covered here and not at scale 1, or the reverse
    float darkest_lit = 0;  // the largest N.L (unshadowed value) of an acne pixel
};

Findings examine(const Setup& s) {
    Findings f;
    const Image lit = render_scene(scene(s, false, true));
    const Image free = render_scene(scene(s, false, false));
    const Image mirror = render_scene(scene(s, true, true));
    Setup unit = s;
    unit.scale = 1;
    unit.offset = 0;
    const Image ref = render_scene(scene(unit, false, false));
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const glm::vec3 a = lit.at(x, y), b = free.at(x, y);
            if (b.r > kLitCosine && !(a == b)) {
                ++f.acne;
                f.darkest_lit = std::max(f.darkest_lit, b.r);
            }
            if (!is_background(mirror.at(x, y))) ++f.reflected;
            if (is_background(free.at(x, y)) != is_background(ref.at(x, y))) ++f.coverage;
        }
    return f;
}

void expect_robust(const Setup& s, int outline_pixels) {
    const Findings f = examine(s);
    EXPECT_EQ(f.acne, 0) << describe(s) << ": shadow acne on " << f.acne
                         << " lit pixels (brightest unshadowed value " << f.darkest_lit << ")";
    EXPECT_EQ(f.reflected, 0) << describe(s) << ": " << f.reflected
                              << " mirror pixels are not the background (self-intersection)";
    EXPECT_LE(f.coverage, outline_pixels)
        << describe(s) << ": coverage differs from scale 1 on " << f.coverage << " pixels";
}

// Prints what fails where: the figures docs/precision.md gives (run with --gtest_filter=*Scan).
TEST(Geometry, DISABLED_Scan) {
    for (View v : {View::Front, View::Grazing})
        for (Shape sh : {Shape::Sphere, Shape::Plane, Shape::Box})
            for (double off : {0.0, 1e6})
                for (double k :
                     {1e-4, 1e-3, 3e-3, 1e-2, 0.1, 1.0, 10.0, 100.0, 300.0, 1e3, 3e3, 1e4, 1e6}) {
                    const Findings f = examine({sh, k, off, v});
                    std::printf("%-40s acne %4d (max N.L %.3f) mirror %4d coverage %4d\n",
                                describe({sh, k, off, v}).c_str(), f.acne, f.darkest_lit,
                                f.reflected, f.coverage);
                }
}

// Inside the range where the fixed tolerances hold (docs/precision.md: 1e-3 to 100 scene
// units for front views, 1e-2 to 10 at grazing angles; the DISABLED_Scan above measures the
// edges: at 300 and beyond mirrors self-intersect and shadows acne, because a hit point's
// float error, about 1e-7 of its distance from the camera, passes the 1e-3 shadow and 1e-4
// hit tolerances; below 1e-3 a light closer than 2e-3 is lost to its own tolerances).
TEST(Geometry, EveryShapeFrom1e3To100) {
    for (Shape sh : {Shape::Sphere, Shape::Plane, Shape::Box})
        for (double k : {1e-3, 1e-2, 1.0, 100.0})
            expect_robust({sh, k, 0}, 8);
}
TEST(Geometry, FarFromTheOriginAsAtIt) {
    // Render space puts the camera at the origin (renderer/rebase.h): 1e6 away changes nothing.
    for (Shape sh : {Shape::Sphere, Shape::Plane, Shape::Box})
        for (double k : {1e-3, 1.0, 100.0}) {
            const Findings at = examine({sh, k, 0}), far = examine({sh, k, 1e6});
            EXPECT_EQ(far.acne, at.acne) << describe({sh, k, 1e6});
            EXPECT_EQ(far.reflected, at.reflected) << describe({sh, k, 1e6});
            EXPECT_EQ(far.coverage, at.coverage) << describe({sh, k, 1e6});
            expect_robust({sh, k, 1e6}, 8);
        }
}
TEST(Geometry, GrazingAnglesFrom1e2To10) {
    for (Shape sh : {Shape::Sphere, Shape::Plane, Shape::Box})
        for (double k : {1e-2, 1.0, 10.0})
            expect_robust({sh, k, 0, View::Grazing}, 16);
}

// ---- The float hit point's error, measured against the exact surface in double ----

// A shape placed in render space with its exact (double) signed distance, for the error study.
struct Exact {
    std::string type;
    Transform place;
    // signed distance of p from the surface, render space, in double
    std::function<double(const glm::dvec3&)> distance;
};

Exact exact_shape(Shape shape, double k, const glm::dvec3& c) {
    switch (shape) {
        case Shape::Sphere:
            return {"sphere", Transform(Placement().scale(k).translate(c).steps()),
                    [=](const glm::dvec3& p) { return glm::length(p - c) - k; }};
        case Shape::Plane:  // y = c.y - k
            return {"plane", Transform(Placement().translate(c - glm::dvec3(0, k, 0)).steps()),
                    [=](const glm::dvec3& p) { return p.y - (c.y - k); }};
        case Shape::Box:
        default:
            return {"box", Transform(Placement().scale(k).translate(c).steps()),
                    [=](const glm::dvec3& p) {
                        const glm::dvec3 q = glm::abs(p - c) - glm::dvec3(k);
                        return glm::length(glm::max(q, glm::dvec3(0.0))) +
                               std::min(std::max(q.x, std::max(q.y, q.z)), 0.0);
                    }};
    }
}

TEST(Geometry, DISABLED_HitError) {
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (Shape sh : {Shape::Sphere, Shape::Plane, Shape::Box}) {
        double worst = 0, worst_abs_rel_t = 0;
        for (double k : {1e-4, 1e-2, 1.0, 1e2, 1e4, 1e6}) {
            for (double dist : {4.0, 1.02, 40.0, 1000.0}) {
                const glm::dvec3 c = glm::dvec3(0.3, 1.5, 4.0) * (-k * dist / 4.3);
                const Exact ex = exact_shape(sh, k, c);
                const ShapePlugin* p = Registry::global().find<ShapePlugin>(ex.type);
                const auto s = p->create(validate_params(p->info().schema, {}, "t: "), ex.place,
                                         RenderFrame{});
                const Geometry geo(std::vector<const specula::Shape*>{s.get()});
                const double scale = geo.error_scale(0);
                for (int i = 0; i < 100000; ++i) {
                    // camera rays from the origin at random points of the object's region,
                    // then one secondary ray from the hit in a random direction
                    glm::dvec3 target = c + k * glm::dvec3(u(rng), u(rng), u(rng)) * 1.2;
                    if (i % 2) {  // near the outline seen from the camera
                        const glm::dvec3 v = glm::normalize(c);
                        glm::dvec3 w =
                            glm::normalize(glm::cross(v, glm::dvec3(u(rng), u(rng), u(rng))));
                        target = c + k * w * (1.0 + 1e-3 * u(rng));
                    }
                    glm::vec3 o(0.0f), d = glm::vec3(glm::normalize(target));
                    for (int bounce = 0; bounce < 2; ++bounce) {
                        Hit h;
                        if (!geo.intersect(o, d, 0.0f, INFINITY, h)) break;
                        const glm::vec3 P = h.o + h.t * h.d;
                        const double e = std::abs(ex.distance(glm::dvec3(P)));
                        const double om =
                            std::max(std::abs(o.x), std::max(std::abs(o.y), std::abs(o.z)));
                        worst = std::max(worst, e / (om + h.t + scale));
                        // next: from P, a random direction (half the time into the surface)
                        glm::dvec3 r(u(rng), u(rng), u(rng));
                        o = P;
                        d = glm::vec3(glm::normalize(r));
                    }
                }
            }
        }
        std::printf("%d worst |dist| / (|o| + t + scale) = %.3g (x eps %.2f)\n", int(sh), worst,
                    worst / 5.96e-8);
    }
}

}  // namespace
}  // namespace specula
