// SPDX-License-Identifier: Apache-2.0
#include "materials/model/scene_schema.h"

#include <limits>

#include "materials/mapping/bump.h"
#include "materials/model/environment.h"

namespace specula {

const ParamSchema& image_schema() {
    // 16384 keeps width x height x 3 floats far from any overflow and beyond any sane preview.
    static const ParamSchema s{
        integer("width", 320, 1, 16384, "image width in pixels"),
        integer("height", 240, 1, 16384, "image height in pixels"),
    };
    return s;
}

const ParamSchema& camera_schema() {
    static const ParamSchema s = [] {
        ParamSpec angle = with_units(
            number("angle", 60, 0, 180, "full horizontal field of view along right"), "degrees");
        angle.min_exclusive = angle.max_exclusive = true;
        return ParamSchema{
            point("location", {0, 0, 0}, "the eye"),
            point("look_at", {0, 0, -1}, "the point the view centres on"),
            vector("sky", {0, 1, 0}, "the up direction the frame is rebuilt around", true),
            angle,
            optional(vector("right", {1, 0, 0},
                            "only its length and handedness survive; derived: width/height "
                            "along x",
                            true)),
            optional(vector("up", {0, 1, 0},
                            "only its length and handedness survive; derived: unit y", true)),
        };
    }();
    return s;
}

const ParamSchema& settings_schema() {
    static const ParamSchema s = [] {
        ParamSpec bailout = number("adc_bailout", 1.0 / 255.0, 0, 1,
                                   "reflected and transmitted rays of lesser weight are not traced "
                                   "(POV-Ray's adc_bailout)");
        bailout.max_exclusive = true;
        return ParamSchema{
            color("ambient_light", {1, 1, 1}, "Ia, the ambient light every ambient term scales"),
            color("background", {0, 0, 0}, "the colour of rays that hit nothing"),
            integer("max_trace_level", 5, 1, 256,
                    "the camera ray is level 1, so 5 allows 4 bounces (POV-Ray's)"),
            bailout,
            color("irid_wavelength", {0.70, 0.52, 0.48},
                  "the wavelengths of red, green and blue an iridescent film interferes at, in "
                  "its thickness's unit (POV-Ray's irid_wavelength)"),
            integer("noise_generator", 2, 1, 3,
                    "the POV-Ray noise an iridescent film's turbulence reads: 1 the original, 2 "
                    "range-corrected, 3 Perlin's improved (POV-Ray's global noise_generator)"),
        };
    }();
    return s;
}

const ParamSchema& material_schema() {
    static const ParamSchema s = [] {
        ParamSpec dispersion = number("dispersion", kDefaultDispersion, 0, kMaxDispersion,
                                      "the index's spread over the spectrum: a refracted ray "
                                      "splits into bands of index ior x "
                                      "dispersion^(-(wavelength - 555 nm) / 350 nm) (1: none; "
                                      "POV-Ray's dispersion)");
        dispersion.min_exclusive = true;
        return ParamSchema{
            color("color", {1, 1, 1}, "surface colour C, scene-linear"),
            number("ior", 1, kMinIor, kMaxIor,
                   "index of refraction of the solid, for refraction and Fresnel (1: none)"),
            number("fade_distance", 0, 0, kMaxCoordinate,
                   "interior fade: the distance inside at which light is fade_color + (1 - "
                   "fade_color) / 2 (0: no fade; POV-Ray's fade_distance)"),
            number("fade_power", 0, 0, 1e6,
                   "interior fade's exponent; 1000 and above: exponential (POV-Ray's fade_power)"),
            unit_color("fade_color", {0, 0, 0},
                       "what the fade tends to far inside (POV-Ray's fade_color)"),
            number("caustics", 0, 0, kMaxCoefficient,
                   "fake caustics: light through the surface is multiplied by 1 + |N.D|^(45 "
                   "caustics) (0: none; POV-Ray's caustics)"),
            dispersion,
            integer("dispersion_samples", kDefaultDispersionSamples, kMinDispersionSamples,
                    kMaxDispersionSamples,
                    "how many bands a dispersing surface splits a ray into (POV-Ray's "
                    "dispersion_samples)"),
            number("irid", 0, 0, kMaxCoefficient,
                   "iridescence: each light's direct light and the mirrored colour are "
                   "multiplied by 1 + irid cos(2 pi d (|N.L| + |N.V|) / wavelength) per channel "
                   "(0: none; POV-Ray's irid amount)"),
            number("irid_thickness", 0, -kMaxCoordinate, kMaxCoordinate,
                   "the iridescent film's thickness d (POV-Ray's irid thickness)"),
            number("irid_turbulence", 0, -kMaxCoefficient, kMaxCoefficient,
                   "varies the film: d (1 + u (2 T(P) - 1)), T POV-Ray's 5-octave turbulence at "
                   "the world-space point (POV-Ray's irid turbulence)"),
        };
    }();
    return s;
}

const ParamSchema& bump_schema() {
    static const ParamSchema s = [] {
        ParamSpec step = number("step", 0.02, 0, 1e6,
                                "blinn: the finite-difference step; povray: POV-Ray's accuracy, "
                                "in pattern space");
        step.min_exclusive = true;
        return ParamSchema{
            number("bump_size", 0.5, -1e6, 1e6, "the height's scale (POV-Ray's bump_size)"),
            choice("method", "blinn", {"blinn", "povray"},
                   "blinn: Blinn's perturbation by finite differences; povray: POV-Ray's "
                   "bump_map and slope method, what the export matches"),
            step,
        };
    }();
    return s;
}

const ParamSchema& environment_schema() {
    static const ParamSchema s{
        required(choice("type", "", {"sphere", "cylinder", "cube"},
                        "the layout: a lat-long image, a cylinder's, a cube's cross or six "
                        "faces")),
        choice("mode", "traced", {"traced", "classic"},
               "traced: only rays that leave the scene read the map; classic: mirror rays "
               "read it at once"),
        flag("background", true, "camera rays see the map too (POV-Ray's sky_sphere)"),
    };
    return s;
}

std::vector<SceneKeyGroup> scene_key_groups() {
    return {
        {"/image", "The image size.", &image_schema()},
        {"/camera", "A perspective camera with POV-Ray's semantics.", &camera_schema()},
        {"/", "The scene's single values beside its arrays and objects.", &settings_schema()},
        {"/materials/<name>",
         "A material's own keys; every other key names a term plugin, and \"normal\" a bump map.",
         &material_schema()},
        {"/materials/<name>/normal",
         "A bump map: these keys beside \"pattern\", \"transform\", \"mapping\" and the "
         "pattern's own parameters.",
         &bump_schema()},
        {"/environment",
         "An environment map: these keys beside \"file\" (or a cube's \"faces\"), "
         "\"transform\" and the image pattern's \"colorspace\" and \"filter\".",
         &environment_schema()},
    };
}

std::map<std::string, ParamValue> values_of(const CameraDesc& c) {
    std::map<std::string, ParamValue> v{
        {"location", c.location}, {"look_at", c.look_at}, {"sky", c.sky}, {"angle", c.angle}};
    if (c.right) v["right"] = *c.right;
    if (c.up) v["up"] = *c.up;
    return v;
}

CameraDesc camera_of(const ParamSet& p) {
    CameraDesc c;
    c.location = p.vec("location");
    c.look_at = p.vec("look_at");
    c.sky = p.vec("sky");
    c.angle = p.number("angle");
    if (p.has("right")) c.right = p.vec("right");
    if (p.has("up")) c.up = p.vec("up");
    return c;
}

std::map<std::string, ParamValue> image_values(const Scene& s) {
    return {{"width", double(s.width)}, {"height", double(s.height)}};
}

std::map<std::string, ParamValue> settings_values(const Scene& s) {
    return {{"ambient_light", s.ambient_light},
            {"background", s.background},
            {"max_trace_level", double(s.max_trace_level)},
            {"adc_bailout", s.adc_bailout},
            {"irid_wavelength", s.irid_wavelength},
            {"noise_generator", double(s.noise_generator)}};
}

std::map<std::string, ParamValue> material_values(const MaterialDesc& m) {
    return {{"color", m.color},
            {"ior", m.ior},
            {"fade_distance", m.fade_distance},
            {"fade_power", m.fade_power},
            {"fade_color", m.fade_color},
            {"caustics", m.caustics},
            {"dispersion", m.dispersion},
            {"dispersion_samples", double(m.dispersion_samples)},
            {"irid", m.irid},
            {"irid_thickness", m.irid_thickness},
            {"irid_turbulence", m.irid_turbulence}};
}

void set_material_values(MaterialDesc& m, const ParamSet& p) {
    m.color = p.value("color");
    m.ior = p.number("ior");
    m.fade_distance = p.number("fade_distance");
    m.fade_power = p.number("fade_power");
    m.fade_color = p.vec("fade_color");
    m.caustics = p.number("caustics");
    m.dispersion = p.number("dispersion");
    m.dispersion_samples = int(p.number("dispersion_samples"));
    m.irid = p.number("irid");
    m.irid_thickness = p.number("irid_thickness");
    m.irid_turbulence = p.number("irid_turbulence");
}

}  // namespace specula
