// SPDX-License-Identifier: Apache-2.0
// The C++ authoring API: a scene and its materials in a few readable lines, checked by the same
// schemas as JSON scenes.
//
//   Scene s = SceneBuilder()
//                 .image(320, 240)
//                 .camera(looking_at({0, 1, 5}, {0, 0, 0}, 45))
//                 .point_light({5, 5, 5}, {1, 1, 1})
//                 .material("red", Material::phong().color({0.8, 0.1, 0.1}).ks(0.5).ns(40))
//                 .sphere({0, 0, 0}, 1, "red")
//                 .build();
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "materials/model/environment.h"
#include "materials/model/registry.h"
#include "materials/model/scene.h"
#include "materials/params/binding.h"

namespace specula {

/// A material under construction: a colour and a list of terms with raw parameters.
class Material {
  public:
    static Material lambert();      // ambient + lambert
    static Material phong();        // ambient + lambert + phong
    static Material blinn_phong();  // ambient + lambert + blinn_phong
    static Material none();         // no terms yet: add them with term()

    Material& color(const glm::dvec3& c);
    /// C following a pattern: Material::phong().color(bind("checker").colors({a, b})).
    Material& color(const PatternRef& p);
    /// Index of refraction of the solid, for refraction and Fresnel (default 1).
    Material& ior(double n);
    /// POV-Ray's interior fade of the solid (materials/model/scene.h MaterialDesc).
    Material& fade(double distance, double power, const glm::dvec3& color = {0, 0, 0});
    /// POV-Ray's fake caustics of the solid (materials/model/scene.h MaterialDesc).
    Material& caustics(double c);
    /// POV-Ray's dispersion of the solid and the bands it splits light into
    /// (materials/model/scene.h MaterialDesc).
    Material& dispersion(double d, int samples = kDefaultDispersionSamples);
    /// POV-Ray's iridescent film of the finish (materials/model/irid.h).
    Material& irid(double amount, double thickness, double turbulence = 0);
    /// A layered material: the named materials laid on the surface, the first at the bottom
    /// (POV-Ray's order; materials/model/layers.h). It has no colour or terms of its own.
    Material& layers(std::vector<std::string> names);
    /// Adds a term by plugin name (built-in or external): term("phong", {{"ks", 0.9}, {"ns", 300}}).
    Material& term(const std::string& type, Params params = {});
    /// Sets `param` on the one term whose schema declares it; checked when the scene is built
    /// (InputError if no term or several declare it).
    Material& set(const std::string& param, Arg value);
    /// Binds number or colour `param` of the term that declares it to a pattern.
    Material& set(const std::string& param, const PatternRef& p);
    Material& ka(double v) { return set("ka", v); }
    Material& kd(double v) { return set("kd", v); }
    Material& ks(double v) { return set("ks", v); }
    Material& ns(double v) { return set("ns", v); }

    /// Validates every term against the registry; `where` prefixes error messages.
    MaterialDesc resolve(const std::string& name, const Registry& reg,
                         const std::string& where) const;

  private:
    using Value = std::variant<ParamValue, BindingRequest>;
    Value m_color = ParamValue(glm::dvec3(1, 1, 1));
    /// The material's own keys set so far (its interior: ior, fade, caustics, dispersion; its
    /// film: irid), by their names in the material schema.
    std::map<std::string, ParamValue> m_own;
    std::vector<std::string> m_layers;
    std::vector<std::pair<std::string, std::map<std::string, ParamValue>>> m_terms;
    std::vector<std::pair<std::string, Value>> m_sets;  // applied in order by resolve()
};

/// An environment map, as the JSON scene's "environment" key (docs/scene-format.md): the image
/// pattern's file, colour space and filter, read by direction (materials/model/environment.h).
struct EnvironmentSpec {
    EnvironmentLayout layout = EnvironmentLayout::sphere;
    /// One image (a sphere's lat-long, a cylinder's, a cube's 4x3 cross) or, for a cube, six
    /// face images in kCubeFaceKeys order: +x, +y, -z, -x, -y, +z.
    std::vector<std::string> files;
    std::string colorspace = "auto";
    std::string filter = "nearest";
    EnvironmentMode mode = EnvironmentMode::traced;
    bool background = true;  // camera rays see the map too (POV-Ray's sky_sphere)
    Placement placement;     // rotations make sense: directions are carried, not points
};

class SceneBuilder {
  public:
    explicit SceneBuilder(const Registry& reg = Registry::global()) : m_reg(&reg) {}

    SceneBuilder& image(int width, int height);
    SceneBuilder& camera(const CameraDesc& cam);
    SceneBuilder& ambient_light(const glm::dvec3& ia);
    SceneBuilder& background(const glm::dvec3& c);
    /// The environment map that rays leaving the scene read; validated by build().
    SceneBuilder& environment(const EnvironmentSpec& env);
    SceneBuilder& light(const std::string& type, Params params);
    /// An atmospheric effect plugin, e.g. "fog".
    SceneBuilder& atmosphere(const std::string& type, Params params);
    /// POV-Ray's max_trace_level and adc_bailout (defaults 5 and 1/255).
    SceneBuilder& trace_limits(int max_trace_level, double adc_bailout);
    /// POV-Ray's irid_wavelength and global noise_generator, what iridescent films read
    /// (defaults 0.70, 0.52, 0.48 and 2).
    SceneBuilder& irid_settings(const glm::dvec3& wavelength, int noise_generator = 2);
    SceneBuilder& point_light(const glm::dvec3& position, const glm::dvec3& color,
                              bool shadows = true);
    SceneBuilder& directional_light(const glm::dvec3& direction, const glm::dvec3& color,
                                    bool shadows = true);
    SceneBuilder& material(const std::string& name, const Material& m);
    /// An object of any shape plugin, with its parameters.
    SceneBuilder& object(const std::string& shape, Params params, const std::string& material);
    SceneBuilder& sphere(const glm::dvec3& center, double radius, const std::string& material);
    SceneBuilder& plane(const glm::dvec3& normal, double offset, const std::string& material);
    SceneBuilder& box(const glm::dvec3& min, const glm::dvec3& max, const std::string& material);
    /// Places the object added last (its steps act in the order written, as POV-Ray's).
    SceneBuilder& place(const Placement& p);

    /// Resolves names and validates everything; InputError on the first problem.
    Scene build() const;

  private:
    const Registry* m_reg;
    Scene m_scene;
    std::vector<std::pair<std::string, Material>> m_materials;
    std::vector<std::pair<std::string, std::map<std::string, ParamValue>>> m_lights, m_effects;
    struct PendingObject {
        std::string shape;
        std::map<std::string, ParamValue> params;
        std::string material;
        std::vector<TransformStep> placement;
    };
    std::vector<PendingObject> m_objects;
    std::optional<EnvironmentSpec> m_environment;
};

/// The environment map `spec` describes, its images resolved through the `image` pattern's
/// schema (one set of messages for JSON and C++); InputError naming `where` on bad input.
EnvironmentPtr resolve_environment(const Registry& reg, const EnvironmentSpec& spec,
                                   const std::string& where);

/// One image of an environment of `layout` as an `image` pattern use: `image` holds the
/// pattern's own parameters (file, colour space, filter); the mapping follows from the layout
/// (a cube's six faces are planar and `once`, a cross planar, a sphere spherical, a cylinder
/// cylindrical). The JSON loader and resolve_environment share it.
PluginUse environment_image(const Registry& reg, EnvironmentLayout layout, bool face,
                            std::map<std::string, ParamValue> image, const std::string& where);

/// Validates one term or light use against its plugin's schema. `where` is the location prefix
/// for messages ("scene.json: /materials/red/phong/"); unknown types list the known ones.
PluginUse resolve_use(const Registry& reg, PluginKind kind, const std::string& type,
                      const std::map<std::string, ParamValue>& params, const std::string& where);

/// The placement of an object: InputError naming `where` if the steps compose to a singular
/// (flattening) transformation.
Transform resolve_placement(const std::vector<TransformStep>& steps, const std::string& where);

}  // namespace specula
