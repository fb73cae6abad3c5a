// SPDX-License-Identifier: Apache-2.0
// What a POV-Ray identifier can hold once read: a float, a vector or colour (up to five
// components), a string, or one of the material blocks (finish, pigment, normal, texture,
// interior, material, colour map), each with POV-Ray's defaults for what it leaves out, so
// that `finish { F_Base phong 0.3 }` starts from a copy of F_Base as in POV-Ray.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "importer/pov_lexer.h"

namespace specula::pov {

/// A vector of 1..5 components; a colour is a vector marked as one (r, g, b, filter, transmit).
struct Vec {
    int size = 3;
    std::array<double, 5> v{};
    bool colour = false;
};

/// A number as a Vec of one component.
inline Vec scalar(double x) {
    Vec v;
    v.size = 1;
    v.v[0] = x;
    return v;
}

/// One transformation step as written, in POV-Ray's (left-handed) axes, or, in a pattern's
/// steps, a `warp { turbulence }`.
struct Step {
    enum class Kind { Translate, Rotate, Scale, Matrix, Warp } kind = Kind::Translate;
    /// translate/rotate/scale: m[0..2]; matrix: the 12 values; warp: the turbulence in
    /// m[0..2], then its octaves, omega and lambda.
    std::array<double, 12> m{};
};

struct ReflectionBlock {
    std::array<double, 3> min{0, 0, 0}, max{0, 0, 0};
    bool fresnel = false;
    double falloff = 1, exponent = 1, metallic = 0;
};

/// A finish with POV-Ray 3.7's defaults.
struct Finish {
    std::array<double, 3> ambient{0.1, 0.1, 0.1};
    std::array<double, 3> emission{0, 0, 0};
    double diffuse = 0.6, diffuse_back = 0, brilliance = 1, crand = 0;
    bool diffuse_albedo = false, phong_albedo = false, specular_albedo = false;
    double phong = 0, phong_size = 40, specular = 0, roughness = 0.05, metallic = 0;
    ReflectionBlock reflection;
    bool conserve_energy = false;
    double irid = 0, irid_thickness = 0, irid_turbulence = 0;
    Position at;  // where the block starts, for messages about what it holds
};

/// A colour map entry: POV-Ray's value (stored in single precision) and colour.
struct MapEntry {
    double value = 0;
    std::array<double, 5> colour{};
};

struct Pigment;

/// A pattern's name and the keywords that modify it, as values.
struct Pattern {
    std::string name;                    // "" for a solid colour
    std::map<std::string, Vec> numbers;  // turbulence, octaves, omega, frequency, direction...
    std::string wave;                    // "" (the pattern's own), "ramp", "triangle", "poly"...
    std::vector<MapEntry> map;           // the colour map, or the list pattern's colours
    /// A pigment_map's (or a list pattern's) pigments, one per map entry (whose colour is
    /// then unused); empty for colours.
    std::vector<std::shared_ptr<const Pigment>> pigments;
    bool list = false;  // a list pattern's colours (checker A, B)
    bool uv = false;    // uv_mapping: the surface's (u, v, 0), not the point
    std::map<std::string, std::string> strings;  // an image's file, colorspace, filter...
    std::vector<Step> transform;
    Position at;
};

struct Pigment {
    std::array<double, 5> colour{0, 0, 0, 0, 0};  // a solid pigment (POV-Ray's default: black)
    std::optional<Pattern> pattern;
    Position at;
};

/// A slope_map entry: the pattern value (single precision, as POV-Ray keeps it), the height
/// and its slope.
struct SlopeEntry {
    double value = 0, height = 0, slope = 0;
};

struct Normal {
    Pattern pattern;
    double bump_size = 0.5;
    std::vector<SlopeEntry> slope_map;
    /// A normal_map's (or a list pattern's) normals with their values; empty: none.
    std::vector<std::pair<double, std::shared_ptr<const Normal>>> normal_map;
    Position at;
};

struct Interior {
    double ior = 1, caustics = 0, fade_distance = 0, fade_power = 0, dispersion = 1;
    std::array<double, 3> fade_colour{0, 0, 0};
    int dispersion_samples = 7;
    Position at;
};

struct Texture;

/// One texture layer: its pigment, normal and finish (absent: POV-Ray's defaults), or a
/// patterned texture: a pattern choosing between textures (checker's two, a texture_map's
/// [value, texture] entries, whose value is ignored for list patterns).
struct TextureLayer {
    std::optional<Pigment> pigment;
    std::optional<Normal> normal;
    std::optional<Finish> finish;
    std::optional<Pattern> pattern;
    std::vector<std::pair<double, std::shared_ptr<const Texture>>> entries;
    std::vector<Step> transform;
    Position at;
};

/// A texture: its layers, bottom first (POV-Ray's `texture { } texture { }`).
struct Texture {
    std::vector<TextureLayer> layers;
};

struct Material {
    std::optional<Texture> texture;
    std::optional<Interior> interior;
    Position at;
};

/// A macro: its parameters and the slice of its file holding the body.
struct Macro {
    std::vector<std::string> params;
    std::shared_ptr<const Source> source;
    std::size_t begin = 0, end = 0;
    int line = 1, column = 1;
    Position at;
};

using ColourMap = std::vector<MapEntry>;

using Vec3 = std::array<double, 3>;

/// A mesh2's arrays as written, in POV-Ray's axes; the index arrays are 0-based.
struct Mesh2 {
    std::vector<Vec3> vertices, normals;
    std::vector<std::array<double, 2>> uvs;
    std::vector<std::array<long long, 3>> faces, normal_indices, uv_indices;
};

/// An object: a sphere, plane, box or mesh2, or a union of objects, in POV-Ray's axes. Each texture
/// layer remembers how many of the object's steps came before it: those move the object but
/// not that layer (`sphere { 0, 1 translate x pigment { P } }` leaves P in place).
struct Object {
    enum class Kind { Sphere, Plane, Box, Mesh, Union } kind = Kind::Sphere;
    Vec3 a{0, 0, 0}, b{0, 0, 0};  // centre; normal; corners
    double r = 0;                 // radius; the plane's distance along its unit normal
    std::optional<Texture> texture;
    std::vector<std::size_t> layer_steps;  // per layer of `texture`: steps before it
    std::optional<Interior> interior;
    std::vector<Step> transform;
    std::vector<Object> children;       // a union's
    std::shared_ptr<const Mesh2> mesh;  // a mesh2's, shared by the copies `object { }` makes
    Position at;
};

/// A declared `transform { ... }`: its steps, composed as written.
struct Transformation {
    std::vector<Step> steps;
};

using Value =
    std::variant<double, Vec, std::string, Finish, Pigment, Normal, Texture, Interior, Material,
                 ColourMap, std::shared_ptr<const Macro>, Object, Transformation>;

/// A perspective camera as written, with POV-Ray's defaults.
struct Camera {
    Vec3 location{0, 0, 0}, direction{0, 0, 1}, right{1.33, 0, 0}, up{0, 1, 0}, sky{0, 1, 0};
    std::optional<Vec3> look_at;
    std::optional<double> angle;
    std::vector<Step> transform;
    Position at;
};

/// A light source as written, with POV-Ray's defaults.
struct Light {
    enum class Kind { Point, Spot } kind = Kind::Point;
    Vec3 position{0, 0, 0}, colour{1, 1, 1}, point_at{0, 0, 1};
    double radius = 30, falloff = 45, tightness = 0;  // degrees, as written
    bool parallel = false, shadowless = false, jitter = false;
    bool area = false;
    Vec3 axis1{0, 0, 0}, axis2{0, 0, 0};
    int size1 = 1, size2 = 1;
    double fade_distance = 0, fade_power = 0;
    std::vector<Step> transform;
    Position at;
};

/// A fog: type 1 (constant) or 2 (ground fog), with POV-Ray's defaults.
struct Fog {
    int type = 1;
    double distance = 0, offset = 0, alt = 0;
    std::array<double, 5> colour{0, 0, 0, 0, 0};
    Vec3 up{0, 1, 0};
    Position at;
};

/// A sky_sphere: its image pigment and the sky's own steps.
struct SkySphere {
    Pigment pigment;
    std::vector<Step> transform;
    Position at;
};

/// What a scene file holds beside its declarations, in the order written.
struct SceneItems {
    std::optional<SkySphere> sky_sphere;
    std::optional<Camera> camera;
    std::vector<Light> lights;
    std::vector<Object> objects;
    std::vector<Fog> fogs;
    std::optional<Vec3> background;
    Vec3 ambient_light{1, 1, 1};
    std::optional<Vec3> irid_wavelength;
    int max_trace_level = 5, noise_generator = 2;
    double adc_bailout = 1.0 / 255;
    bool any() const { return camera || !lights.empty() || !objects.empty(); }
};

/// "a float", "a finish"... for messages.
const char* describe(const Value& v);

}  // namespace specula::pov
