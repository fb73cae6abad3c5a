// SPDX-License-Identifier: Apache-2.0
// Scenes at the edges of what the loader accepts render a finite, non-negative image in
// bounded time; what the float kernels cannot intersect is refused with the reason.
#include <chrono>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "imaging/error.h"
#include "renderer/render.h"
#include "sceneio/scene_json.h"

namespace specula {
namespace {

// Every value finite and >= 0; returns the largest.
float check_finite(const Image& img) {
    float most = 0;
    for (float v : img.rgb) {
        EXPECT_TRUE(std::isfinite(v) && v >= 0) << v;
        if (!(std::isfinite(v) && v >= 0)) break;
        most = std::max(most, v);
    }
    return most;
}

Image render_text(const std::string& text, RenderStats* stats = nullptr) {
    RenderOptions o;
    o.threads = 1;
    return render(load_scene_text(text, "t.json"), o, stats);
}

TEST(ExtremeRender, EveryRangeAtItsEdgeIsFinite) {
    // The largest colours, coefficients and attenuation together, a light on the surface
    // (d = 0 with a0 = 0: the classic factor's floor), the narrowest angle for 16 pixels, a
    // look_at 1e-5 away, both fogs at their edges.
    const std::string text = R"({"image": {"width": 16, "height": 12},
      "camera": {"location": [0, 1, 5], "look_at": [0, 0.9999, 4.99999], "angle": 60},
      "ambient_light": [1e6, 1e6, 1e6], "background": [1e6, 1e6, 1e6],
      "lights": [
        {"type": "point", "position": [3, 5, 4], "color": [1e6, 1e6, 1e6], "atten_a0": 1e-15},
        {"type": "point", "position": [0, 1, 0], "color": [1e6, 1e6, 1e6], "atten_a0": 0,
         "atten_a2": 1},
        {"type": "area", "position": [3, 5, 4], "axis1": [1e15, 0, 0], "axis2": [0, 0, 1e-15],
         "color": [1e6, 1e6, 1e6], "samples1": 8, "samples2": 8}],
      "materials": {"m": {"color": [1e6, 1e6, 1e6], "ambient": {"ka": 1000},
        "lambert": {"kd": 1000}, "phong": {"ks": 1000, "ns": 1e15},
        "blinn_phong": {"ks": 1000, "ns": 1e-15}, "mirror": {"kr": [1, 1, 1]}}},
      "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"},
                  {"type": "plane", "normal": [0, 1, 0], "offset": -1, "material": "m"}],
      "atmosphere": [{"type": "fog", "distance": 1e-15, "color": [1e6, 1e6, 1e6]},
                     {"type": "ground_fog", "distance": 1e15, "up": [0, 1e-15, 0],
                      "altitude": 1e-15, "color": [1e6, 1e6, 1e6]}]})";
    check_finite(render_text(text));
}

TEST(ExtremeRender, NarrowestAngleAndFarCamera) {
    check_finite(render_text(R"({"image": {"width": 16, "height": 12},
      "camera": {"location": [1e15, 1e15, 1e15], "look_at": [1e15, 1e15, 0], "angle": 0.00022},
      "lights": [{"type": "point", "position": [1e15, 1e15, 1e15]}],
      "materials": {"m": {"lambert": {"kd": 0.7}}},
      "objects": [{"type": "sphere", "center": [1e15, 1e15, -1e15], "radius": 1e15,
                   "material": "m"},
                  {"type": "sphere", "center": [0, 0, 0], "radius": 1e-15, "material": "m"}]})"));
}

TEST(ExtremeRender, FullReflectAndTransmitAtLevel256IsBounded) {
    // A mirror sphere around a glass one that reflects and transmits everything: 2^255 rays
    // per pixel without the per-sample budget (level 40 took 6 s at 16x12).
    const std::string text = R"({"image": {"width": 16, "height": 12},
      "camera": {"location": [0, 1, 5], "look_at": [0, 0, 0]},
      "max_trace_level": 256, "adc_bailout": 0,
      "lights": [{"type": "point", "position": [3, 5, 4]}],
      "materials": {"mir": {"lambert": {"kd": 0.2}, "mirror": {"kr": [1, 1, 1]}},
        "g": {"ior": 1.5, "lambert": {"kd": 0.2}, "mirror": {"kr": [1, 1, 1]},
              "transparent": {"transmit": 1}}},
      "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 10, "material": "mir"},
                  {"type": "sphere", "center": [0, 0, 0], "radius": 3, "material": "g"}]})";
    const auto t0 = std::chrono::steady_clock::now();
    RenderStats stats;
    check_finite(render_text(text, &stats));
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(s, 10.0);
    EXPECT_GT(stats.cut_rays, 0u);
    EXPECT_LE(stats.secondary_rays, 192u * 1024u);
}

TEST(ExtremeRender, AmplifyingGlassIsCutNotInfinite) {
    // A transparent colour of 1e6 with full filter multiplies a path's weight by 1e6 at every
    // crossing; cut at 1e6 instead of overflowing.
    const std::string text = R"({"image": {"width": 16, "height": 12},
      "camera": {"location": [0, 0, 5], "look_at": [0, 0, 0]}, "max_trace_level": 256,
      "background": [1e6, 1e6, 1e6],
      "materials": {"g": {"color": [1e6, 1e6, 1e6], "transparent": {"filter": 1, "transmit": 0}}},
      "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "g"},
                  {"type": "sphere", "center": [0, 0, 0], "radius": 2, "material": "g"},
                  {"type": "sphere", "center": [0, 0, 0], "radius": 3, "material": "g"}]})";
    RenderStats stats;
    check_finite(render_text(text, &stats));
    EXPECT_GT(stats.cut_rays, 0u);
}

TEST(ExtremeRender, TrianglesBeyondFloatAreRefused) {
    // A mirror box of +-1e13 made Embree abort (products of three coordinates overflow).
    const std::string box = R"({"image": {"width": 16, "height": 12},
      "camera": {"location": [0, 0, 5], "look_at": [0, 0, 0]},
      "materials": {"m": {"mirror": {"kr": [1, 1, 1]}}},
      "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"},
                  {"type": "box", "min": [-E, -E, -E], "max": [E, E, E], "material": "m"}]})";
    auto with = [&](const std::string& e) {
        std::string t = box;
        for (std::size_t p; (p = t.find('E')) != std::string::npos;)
            t.replace(p, 1, e);
        return t;
    };
    try {
        render_text(with("1e13"));
        ADD_FAILURE() << "rendered";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("t.json: /objects/1: a triangle corner lies"),
                  std::string::npos)
            << e.what();
    }
    check_finite(render_text(with("1e11")));
}

}  // namespace
}  // namespace specula
