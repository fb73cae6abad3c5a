// SPDX-License-Identifier: Apache-2.0
// Geometric robustness of hits and secondary rays: spheres, planes and boxes at 1e-4, 1, 1e4
// and 1e6 scale, 1e6 from the origin, and seen and lit at grazing angles. Each scene is the
// same scene scaled, so a convex object alone must show (docs/precision.md):
// - no shadow acne: with shadows on, every pixel the light reaches is as bright as with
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

#include "materials/model/registry.h"
#include "renderer/geometry.h"
#include "renderer/offsets.h"
#include "renderer/render.h"
#include "sceneio/scene_json.h"

namespace specula {
namespace {

constexpr int kW = 64, kH = 48;
const glm::vec3 kBackground(0.25f, 0.5f, 0.75f);
// Every pixel the light reaches at all is checked: with the offsets of renderer/offsets.h a
// shadow ray leaving at any angle, however grazing, cannot meet its own surface.
constexpr float kLitCosine = 0.0f;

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
enum class View { Front, Grazing, Skimming };

struct Setup {
    Shape shape;
    double scale;   // the scene's size: sphere radius, box half-side, plane depth below 0
    double offset;  // everything moved by (offset, offset, offset) from the origin
    View view = View::Front;
};

std::string describe(const Setup& s) {
    const char* shapes[] = {"sphere", "plane", "box"};
    return std::string(shapes[int(s.shape)]) + " scale " + num(s.scale) + " offset " +
           num(s.offset) + (s.view == View::Grazing ? " grazing" : "") +
           (s.view == View::Skimming ? " skimming" : "");
}

// The scene of `s` with material "lit" (Lambert, kd 1) or "mirror" (kr 1 only).
std::string scene(const Setup& s, bool mirror, bool shadows) {
    const double k = s.scale, o = s.offset;
    auto at = [&](double x, double y, double z) { return vec(o + k * x, o + k * y, o + k * z); };
    std::string camera, light;
    if (s.view == View::Front) {
        camera = "\"location\": " + at(0.3, 1.5, 4) + ", \"look_at\": " + at(0, 0, 0);
        light = at(3, 5, 4);
    } else if (s.view == View::Grazing) {
        // The camera 1/100 above the plane y = -1 (the sphere's and box's bottom), looking
        // along it; the light low over it as well, so that both rays graze.
        camera = "\"location\": " + at(0, -0.99, 6) + ", \"look_at\": " + at(0, -1, -6);
        light = at(2, -0.9, -20);
    } else {
        // Closer still: the camera 1e-4 of the scale above the plane, the light 1e-3.
        camera = "\"location\": " + at(0, -0.9999, 6) + ", \"look_at\": " + at(0, -1, -6);
        light = at(2, -0.999, -20);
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
    for (View v : {View::Front, View::Grazing, View::Skimming})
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

constexpr double kEveryScale[] = {1e-4, 1e-2, 1.0, 1e2, 1e4, 1e6};

// Every shape, lit and as a mirror, from 1e-4 to 1e6 scene units (docs/precision.md: the
// tolerances follow the scene's extent below unit size and float's error above).
TEST(Geometry, EveryShapeAtEveryScale) {
    for (Shape sh : {Shape::Sphere, Shape::Plane, Shape::Box})
        for (double k : kEveryScale)
            expect_robust({sh, k, 0}, 8);
}
TEST(Geometry, FarFromTheOriginAsAtIt) {
    // Render space puts the camera at the origin (renderer/rebase.h): 1e6 away changes nothing.
    for (Shape sh : {Shape::Sphere, Shape::Plane, Shape::Box})
        for (double k : {1e-4, 1.0, 1e4, 1e6}) {
            const Findings at = examine({sh, k, 0}), far = examine({sh, k, 1e6});
            EXPECT_EQ(far.acne, at.acne) << describe({sh, k, 1e6});
            EXPECT_EQ(far.reflected, at.reflected) << describe({sh, k, 1e6});
            EXPECT_EQ(far.coverage, at.coverage) << describe({sh, k, 1e6});
            expect_robust({sh, k, 1e6}, 8);
        }
}
TEST(Geometry, GrazingAtEveryScale) {
    for (Shape sh : {Shape::Sphere, Shape::Plane, Shape::Box})
        for (double k : kEveryScale)
            expect_robust({sh, k, 0, View::Grazing}, 16);
}
// The camera 1e-4 of the scale above the plane holds from unit scale up. Below it the camera
// comes nearer the plane than POV-Ray's hit tolerance 1e-4 (the scene's extent, set by the
// light 20 scale units away, stays above 1, so the tolerance stays POV-Ray's), and the
// nearest plane hits are lost as in POV-Ray: the documented limit (docs/precision.md).
TEST(Geometry, SkimmingFromUnitScaleUp) {
    for (Shape sh : {Shape::Sphere, Shape::Plane, Shape::Box})
        for (double k : {1.0, 1e2, 1e4, 1e6})
            expect_robust({sh, k, 0, View::Skimming}, 16);
    // The edge: at scale 0.1 the camera is 1e-5 above the plane, and hits nearer than 1e-4
    // are not taken.
    EXPECT_GT(examine({Shape::Plane, 0.1, 0, View::Skimming}).coverage, 16);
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

// The bound renderer/offsets.h takes for a hit point's distance from its surface, kHitError
// (|o| + t + the object's error scale), holds with its margin: camera rays from the origin at
// random points of a sphere, a plane and a box (half of them near the outline) and one
// secondary ray from each hit in a random direction, at every scale and at 1.02 to 1000
// scale units from the camera; the distance is measured in double from the exact surface.
TEST(Geometry, HitErrorIsWithinItsBound) {
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (Shape sh : {Shape::Sphere, Shape::Plane, Shape::Box}) {
        double worst = 0;
        for (double k : {1e-4, 1e-2, 1.0, 1e2, 1e4, 1e6}) {
            for (double dist : {4.0, 1.02, 40.0, 1000.0}) {
                const glm::dvec3 c = glm::dvec3(0.3, 1.5, 4.0) * (-k * dist / 4.3);
                const Exact ex = exact_shape(sh, k, c);
                const ShapePlugin* p = Registry::global().find<ShapePlugin>(ex.type);
                const auto s = p->create(validate_params(p->info().schema, {}, "t: "), ex.place,
                                         RenderFrame{});
                const Geometry geo(std::vector<const specula::Shape*>{s.get()});
                const double scale = geo.error_scale(0);
                for (int i = 0; i < 10000; ++i) {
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
        // Measured (100000 rays per setting): sphere 2.8e-7, plane 5.6e-8, box 1.6e-7, at
        // most 4.7 float epsilons; kHitError is 3.6 times the largest.
        EXPECT_LT(3.0 * worst, kHitError)
            << "shape " << int(sh) << ": worst relative error " << worst;
        std::printf("shape %d: worst |distance| / (|o| + t + scale) = %.3g (%.2f float epsilons)\n",
                    int(sh), worst, worst / 5.96e-8);
    }
}

}  // namespace
}  // namespace specula
