// SPDX-License-Identifier: Apache-2.0
// The values that crashed Embree or rendered NaN/Inf with exit 0 are refused, each
// with the range it must lie in; everything accepted renders finite
// (tests/renderer/extreme_render_test.cpp).
#include <string>

#include <gtest/gtest.h>

#include "support/load_error.h"

namespace specula {
namespace {

using testing::load_error;

// A valid scene with `hole` spliced in at the top level ("camera" and "lights" replaceable).
std::string scene(const std::string& camera, const std::string& lights, const std::string& material,
                  const std::string& extra = "") {
    return R"({"image": {"width": 16, "height": 12}, "camera": )" + camera + R"(, "lights": )" +
           lights + R"(, "materials": {"m": {"color": [0.8, 0.3, 0.2], )" + material +
           R"(}}, "objects": [{"type": "sphere", "center": [0, 0.5, 0], "radius": 0.5,
           "material": "m"}])" +
           extra + "}";
}
const std::string kCamera = R"({"location": [0, 1, 5], "look_at": [0, 0.5, 0], "angle": 50})";
const std::string kLight = R"([{"type": "point", "position": [3, 5, 4]}])";
const std::string kMaterial = R"("lambert": {"kd": 0.7})";

void refused(const std::string& text, const std::string& expected) {
    const std::string m = load_error(text);
    EXPECT_NE(m.find(expected), std::string::npos) << m;
}

TEST(NumericRange, CameraValuesThatMadeEmbreeAbort) {
    refused(scene(R"({"location": [0, 1, 5], "look_at": [0, 0.5, 0], "angle": 1e-307})", kLight,
                  kMaterial),
            "/camera/angle: expected a number in (0, 180) degrees, 0 or of magnitude >= 1e-15");
    refused(scene(R"({"location": [0, 1, 5], "look_at": [0, 0.5, 0], "angle": 1e-5})", kLight,
                  kMaterial),
            "/camera/angle: expected at least 0.000218");
    refused(scene(R"({"location": [0, 1, 5], "look_at": [0, 0.5, 0], "right": [1e308, 0, 0]})",
                  kLight, kMaterial),
            "/camera/right: expected a non-zero vector [x, y, z] of finite numbers, within +-1e15");
    refused(scene(R"({"location": [0, 1, 5], "look_at": [0, 0.5, 0], "up": [0, 1e308, 0]})", kLight,
                  kMaterial),
            "/camera/up: expected a non-zero vector [x, y, z] of finite numbers, within +-1e15");
    refused(
        scene(kCamera, R"([{"type": "area", "position": [3, 5, 4], "axis1": [1e308, 0, 0]}])",
              kMaterial),
        "/lights/0/axis1: expected a non-zero vector [x, y, z] of finite numbers, within +-1e15");
}

TEST(NumericRange, LookAtMustBeExpressibleInPovRay) {
    // POV-Ray stops on |look_at - location|^2 < 1e-10.
    refused(scene(R"({"location": [0, 1, 5], "look_at": [0, 1, 4.999999]})", kLight, kMaterial),
            "/camera/look_at: expected a point at least 1e-5 from location");
    refused(
        scene(R"({"location": [0, 1, 5], "look_at": [0, 1, 4.999999999999]})", kLight, kMaterial),
        "at least 1e-5");
}

TEST(NumericRange, HugeFiniteInputsThatRenderedNaN) {
    refused(scene(kCamera, kLight, kMaterial,
                  R"(, "atmosphere": [{"type": "fog", "color": [1e308, 1e308, 1e308]}])"),
            "/atmosphere/0/color: expected an RGB colour [r, g, b] of finite numbers >= 0, with "
            "components <= 1e6");
    refused(scene(kCamera, kLight, kMaterial,
                  R"(, "atmosphere": [{"type": "ground_fog", "up": [0, 1e-320, 0]}])"),
            "/atmosphere/0/up: expected a non-zero vector [x, y, z] of finite numbers, of length "
            ">= 1e-15");
    refused(
        scene(kCamera, R"([{"type": "point", "position": [3, 5, 4], "color": [1e300, 1, 1]}])",
              kMaterial),
        "/lights/0/color: expected an RGB colour [r, g, b] of finite numbers >= 0, with components "
        "<= 1e6");
    refused(scene(kCamera, R"([{"type": "point", "position": [3, 5, 4], "atten_a0": 5e-324}])",
                  kMaterial),
            "/lights/0/atten_a0: expected a number >= 0, 0 or of magnitude >= 1e-15");
    refused(scene(kCamera, kLight, R"("ambient": {"ka": 1e200})"),
            "/materials/m/ambient/ka: expected an RGB colour [r, g, b] of numbers in [0, 1000] or "
            "one number for a grey, got 1e+200");
    refused(scene(kCamera, kLight, R"("lambert": {"kd": 1e300})"),
            "/materials/m/lambert/kd: expected a number in [0, 1000]");
    refused(scene(kCamera, kLight, R"("phong": {"ks": 1e308})"),
            "/materials/m/phong/ks: expected a number in [0, 1000]");
    refused(scene(kCamera, kLight, R"("mirror": {"kr": [1e200, 0, 0]})"),
            "/materials/m/mirror/kr: expected an RGB colour [r, g, b] of numbers in [0, 1]");
    refused(scene(kCamera, kLight, R"("mirror": {"kr": [1.5, 0, 0]})"), "numbers in [0, 1]");
    refused(R"({"ambient_light": [1e7, 0, 0]})",
            "/ambient_light: expected an RGB colour [r, g, b] of finite numbers >= 0, with "
            "components <= 1e6");
}

TEST(NumericRange, EdgesOfTheRangesAreAccepted) {
    const std::string text =
        scene(R"({"location": [0, 1, 5], "look_at": [0, 1, 4.99998], "angle": 0.00022})",
              R"([{"type": "point", "position": [3, 5, 4], "color": [1e6, 1e6, 1e6],
                   "atten_a0": 1e-15},
                  {"type": "area", "position": [3, 5, 4], "axis1": [1e15, 0, 0],
                   "axis2": [0, 0, 1e-15]}])",
              R"("ambient": {"ka": 1000}, "lambert": {"kd": 1000}, "phong": {"ks": 1000},
                 "mirror": {"kr": [1, 1, 1]})",
              R"(, "atmosphere": [{"type": "fog", "color": [1e6, 1e6, 1e6]},
                  {"type": "ground_fog", "up": [0, 1e-15, 0]}])");
    EXPECT_NO_THROW(load_scene_text(text, "t.json"));
}

}  // namespace
}  // namespace specula
