// SPDX-License-Identifier: Apache-2.0
// The scene model: plain, immutable-after-load data shared by the native renderer and the
// POV-Ray translator. Coordinates are right-handed, y up; the camera looks along -z by default
// (translator/conventions.h converts to POV-Ray's left-handed frame).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "materials/model/dispersion.h"
#include "materials/model/transform.h"
#include "materials/params/params.h"

namespace specula {

/// A perspective camera with POV-Ray's semantics (docs/povray-semantics.md 1.1): the frame is rebuilt from
/// look_at and sky, and only the lengths (and handedness) of right and up survive.
struct CameraDesc {
    glm::dvec3 location{0, 0, 0};
    glm::dvec3 look_at{0, 0, -1};
    glm::dvec3 sky{0, 1, 0};
    double angle = 60.0;              // full horizontal field of view along `right`, degrees
    std::optional<glm::dvec3> right;  // default: width/height along x
    std::optional<glm::dvec3> up;     // default: unit y
};

/// A camera at `location` looking at `look_at` with a horizontal field of view `angle`, the
/// other members at their defaults (designated initialisers would warn for the optional ones).
inline CameraDesc looking_at(const glm::dvec3& location, const glm::dvec3& look_at,
                             double angle = 60.0) {
    CameraDesc c;
    c.location = location;
    c.look_at = look_at;
    c.angle = angle;
    return c;
}

struct BumpDesc;         // materials/mapping/bump.h
struct EnvironmentDesc;  // materials/model/environment.h

/// POV-Ray's interior multiplies the caustics value it reads by 45, the exponent its shadow
/// rays use (docs/povray-semantics.md 6).
inline constexpr double kCausticsScale = 45.0;

struct MaterialDesc {
    std::string name;
    /// C, scene-linear Rec.709: a colour, or a pattern binding yielding one.
    ParamValue color = glm::dvec3(1, 1, 1);
    double ior = 1;  // index of refraction of the solid (1 = none)
    /// POV-Ray's interior fade: light leaving the solid after d inside is multiplied by
    /// fade_color + (1 - fade_color) / (1 + (d / fade_distance)^fade_power), or by
    /// exp(-(1 - fade_color) d / fade_distance) for fade_power >= 1000 (materials/model/fade.h);
    /// none while fade_distance is 0.
    double fade_distance = 0, fade_power = 0;
    glm::dvec3 fade_color{0, 0, 0};
    /// POV-Ray's fake caustics: a shadow ray crossing the surface along D lets through
    /// (1 + |N.D|^(kCausticsScale caustics)) times what the surface transmits, brightening
    /// the light that passes straight through; none while 0.
    double caustics = 0;
    /// POV-Ray's dispersion: where the relative dispersion across a surface differs from 1, a
    /// refracted ray of white light splits into dispersion_samples bands, each refracted by
    /// ior x dispersion^(-(wavelength - 555 nm) / 350 nm) and weighed by its hue
    /// (materials/model/dispersion.h); none while 1.
    double dispersion = kDefaultDispersion;
    int dispersion_samples = kDefaultDispersionSamples;
    /// POV-Ray's iridescence (materials/model/irid.h): the amount (none while 0), the film's
    /// thickness and the turbulence that varies it. A finish property: each layer of a layered
    /// material has its own.
    double irid = 0, irid_thickness = 0, irid_turbulence = 0;
    /// Whether the film is on and its thickness follows the point (POV-Ray's noise at the
    /// world-space point).
    bool turbulent_film() const { return irid > 0 && irid_turbulence != 0; }
    /// A layered material's layers by name, in POV-Ray's order: the first is the bottom, each
    /// next lies on top (materials/model/layers.h). A layered material has no colour, terms or
    /// normal of its own; empty for a plain material.
    std::vector<std::string> layers;
    std::vector<PluginUse> terms;  // summed: I = sum of each term's contribution
    /// A bump map perturbing the shading normal before every term, reflection and refraction
    /// (materials/mapping/bump.h); none when null.
    std::shared_ptr<const BumpDesc> normal;

    /// Whether any interior key differs from its default: the solid then has an interior of
    /// its own (POV-Ray's `interior { }` block).
    bool has_interior() const {
        return ior != 1 || fade_distance != 0 || caustics != 0 ||
               dispersion != kDefaultDispersion || dispersion_samples != kDefaultDispersionSamples;
    }
};

/// Surface-detail polygons of one material laid on an object (materials/mapping/facets.h): where one
/// holds the object's hit point, `material` shades it; the object alone decides visibility.
struct FacetSet {
    int material = 0;  // index into Scene::materials
    double depth = 0;  // half the thickness of the slab each polygon claims, object space
    std::vector<std::vector<glm::dvec3>> polygons;  // planar polygons, object space
};

/// An object: a shape plugin use, placed by a transformation (object space -> world).
struct ObjectDesc {
    PluginUse shape;
    Transform transform;
    int material = 0;  // index into Scene::materials
    /// Facets in order (the first holding a point shades it); none for most objects.
    std::vector<FacetSet> facets;
};

struct Scene {
    std::string source = "<scene>";  // file name for messages and report headers
    int width = 320, height = 240;
    CameraDesc camera;
    glm::dvec3 ambient_light{1, 1, 1};  // Ia
    glm::dvec3 background{0, 0, 0};     // colour of rays that hit nothing
    /// The environment map that rays leaving the scene read (materials/model/environment.h); none
    /// when null, and then nothing of it is ever evaluated.
    std::shared_ptr<const EnvironmentDesc> environment;
    std::vector<PluginUse> lights;
    std::vector<MaterialDesc> materials;
    std::vector<ObjectDesc> objects;
    std::vector<PluginUse> atmosphere;  // effect plugins (fog), applied in order
    /// POV-Ray's max_trace_level: the camera ray is level 1, so 5 allows 4 bounces.
    int max_trace_level = 5;
    /// POV-Ray's adc_bailout: reflected and transmitted rays of lesser weight are not traced.
    double adc_bailout = 1.0 / 255.0;
    /// POV-Ray's irid_wavelength: the wavelengths of red, green and blue an iridescent film
    /// interferes at, in the film thickness's unit (materials/model/irid.h).
    glm::dvec3 irid_wavelength{0.70, 0.52, 0.48};
    /// POV-Ray's global noise_generator: the noise an iridescent film's turbulence reads.
    int noise_generator = 2;

    int find_material(const std::string& name) const;  // -1 when absent
};

/// Coordinates beyond this cannot be resolved by the float renderer at all (float's spacing
/// there exceeds 1e8); check_scene refuses them rather than render garbage.
inline constexpr double kMaxCoordinate = 1e15;
/// The accepted indices of refraction: positive, and within float's comfortable range.
inline constexpr double kMinIor = 1e-3, kMaxIor = 1e3;
/// The nearest look_at to location: POV-Ray's own limit (squared distance >= EPSILON 1e-10).
inline constexpr double kMinViewDistance = 1e-5;
/// The least spacing of adjacent pixels' rays along the unit view direction: two float steps
/// at 1 (2^-22), so that they stay distinct rays.
inline constexpr double kMinPixelSpacing = 2.384185791015625e-07;

/// Names of materials must be safe everywhere they travel (SDL identifiers, file names, HTML):
/// 1-64 characters of [A-Za-z0-9_-], starting with a letter or '_'.
bool is_valid_name(const std::string& name);

/// Checks the scene's own keys against their schemas (materials/model/scene_schema.h), then what
/// no single key can: references, the camera's geometry, coordinates within range. Throws
/// InputError naming `scene.source` and the offending item.
void check_scene(const Scene& scene);

}  // namespace specula
