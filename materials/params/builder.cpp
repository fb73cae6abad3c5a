// SPDX-License-Identifier: Apache-2.0
#include "materials/params/builder.h"

#include <glm/geometric.hpp>

#include "imaging/error.h"
#include "materials/model/scene_schema.h"

namespace specula {

namespace {

// Ranges first (validate_params), then the plugin's own cross-parameter check. Only a
// material's inputs (its colour, its terms' numbers and colours) are evaluated per hit, so only
// terms take patterns.
PluginUse checked(const PluginInfo& info, const std::string& type,
                  const std::map<std::string, ParamValue>& params, const std::string& where) {
    if (info.kind != PluginKind::Term)
        for (const auto& [name, v] : params)
            if (std::holds_alternative<BindingPtr>(v))
                throw InputError(where + "/" + name + ": a " + to_string(info.kind) +
                                 "'s parameters cannot follow a pattern (only a material's "
                                 "colour and its terms' numbers and colours can)");
    PluginUse use{type, validate_params(info.schema, params, where + "/")};
    if (info.check)
        if (const std::string why = info.check(use.params); !why.empty())
            throw InputError(where + "/" + why);
    return use;
}

}  // namespace

PluginUse resolve_use(const Registry& reg, PluginKind kind, const std::string& type,
                      const std::map<std::string, ParamValue>& params, const std::string& where) {
    const PluginInfo* info = reg.find_info(kind, type);
    if (!info)
        // Lights and effects name their plugin in a "type" key; a term is its own key.
        throw InputError(where + (kind == PluginKind::Term ? "" : "/type") + ": unknown " +
                         to_string(kind) + " plugin '" + type + "' (known: " + reg.names(kind) +
                         ")");
    return checked(*info, type, params, where);
}

Transform resolve_placement(const std::vector<TransformStep>& steps, const std::string& where) {
    try {
        return Transform(steps);
    } catch (const std::invalid_argument& e) {
        throw InputError(where + ": " + e.what());
    }
}

Material Material::lambert() {
    return none().term("ambient").term("lambert");
}
Material Material::phong() {
    return lambert().term("phong");
}
Material Material::blinn_phong() {
    return lambert().term("blinn_phong");
}
Material Material::none() {
    return Material();
}

Material& Material::color(const glm::dvec3& c) {
    m_color = ParamValue(c);
    return *this;
}

Material& Material::color(const PatternRef& p) {
    m_color = p.request();
    return *this;
}

Material& Material::ior(double n) {
    m_own["ior"] = n;
    return *this;
}

Material& Material::fade(double distance, double power, const glm::dvec3& color) {
    m_own["fade_distance"] = distance;
    m_own["fade_power"] = power;
    m_own["fade_color"] = color;
    return *this;
}

Material& Material::layers(std::vector<std::string> names) {
    m_layers = std::move(names);
    return *this;
}

Material& Material::caustics(double c) {
    m_own["caustics"] = c;
    return *this;
}

Material& Material::irid(double amount, double thickness, double turbulence) {
    m_own["irid"] = amount;
    m_own["irid_thickness"] = thickness;
    m_own["irid_turbulence"] = turbulence;
    return *this;
}
Material& Material::dispersion(double d, int samples) {
    m_own["dispersion"] = d;
    m_own["dispersion_samples"] = double(samples);
    return *this;
}

Material& Material::term(const std::string& type, Params params) {
    m_terms.emplace_back(type, std::move(params.values()));
    return *this;
}

Material& Material::set(const std::string& param, Arg value) {
    // Resolved in resolve(), against the registry the scene is built with (which may hold
    // external terms), so a misplaced name is reported with the material's name.
    m_sets.emplace_back(param, std::move(value.value));
    return *this;
}

Material& Material::set(const std::string& param, const PatternRef& p) {
    m_sets.emplace_back(param, p.request());
    return *this;
}

MaterialDesc Material::resolve(const std::string& name, const Registry& reg,
                               const std::string& where) const {
    MaterialDesc m;
    m.name = name;
    const ParamSpec& color_spec = *material_schema().find("color");
    const BindingRequest* bound = std::get_if<BindingRequest>(&m_color);
    // The keys not given take the schema's defaults, as in a JSON scene.
    std::map<std::string, ParamValue> given = m_own;
    given["color"] = bound ? ParamValue(resolve_binding(reg, color_spec, *bound, where + "/color"))
                           : std::get<ParamValue>(m_color);
    set_material_values(m, validate_params(material_schema(), given, where + "/"));
    auto terms = m_terms;
    for (const auto& [param, value] : m_sets) {
        std::map<std::string, ParamValue>* target = nullptr;
        const ParamSpec* spec = nullptr;
        std::string owner;
        for (auto& [type, params] : terms) {
            const TermPlugin* p = reg.find<TermPlugin>(type);
            if (!p || !p->info().schema.find(param)) continue;
            if (target)
                throw InputError(where + ": parameter '" + param +
                                 "' is declared by several terms; use term() to set it");
            target = &params;
            spec = p->info().schema.find(param);
            owner = type;
        }
        if (!target)
            throw InputError(where + ": no term of this material has a parameter '" + param + "'");
        if (const BindingRequest* b = std::get_if<BindingRequest>(&value))
            (*target)[param] = resolve_binding(reg, *spec, *b, where + "/" + owner + "/" + param);
        else
            (*target)[param] = std::get<ParamValue>(value);
    }
    for (const auto& [type, params] : terms)
        m.terms.push_back(resolve_use(reg, PluginKind::Term, type, params, where + "/" + type));
    m.layers = m_layers;
    return m;
}

SceneBuilder& SceneBuilder::image(int w, int h) {
    m_scene.width = w;
    m_scene.height = h;
    return *this;
}
SceneBuilder& SceneBuilder::camera(const CameraDesc& c) {
    m_scene.camera = c;
    return *this;
}
SceneBuilder& SceneBuilder::ambient_light(const glm::dvec3& ia) {
    m_scene.ambient_light = ia;
    return *this;
}
SceneBuilder& SceneBuilder::background(const glm::dvec3& c) {
    m_scene.background = c;
    return *this;
}
SceneBuilder& SceneBuilder::light(const std::string& type, Params params) {
    m_lights.emplace_back(type, std::move(params.values()));
    return *this;
}
SceneBuilder& SceneBuilder::atmosphere(const std::string& type, Params params) {
    m_effects.emplace_back(type, std::move(params.values()));
    return *this;
}
SceneBuilder& SceneBuilder::trace_limits(int max_trace_level, double adc_bailout) {
    m_scene.max_trace_level = max_trace_level;
    m_scene.adc_bailout = adc_bailout;
    return *this;
}
SceneBuilder& SceneBuilder::irid_settings(const glm::dvec3& wavelength, int noise_generator) {
    m_scene.irid_wavelength = wavelength;
    m_scene.noise_generator = noise_generator;
    return *this;
}
SceneBuilder& SceneBuilder::point_light(const glm::dvec3& position, const glm::dvec3& color,
                                        bool shadows) {
    return light("point", {{"position", position}, {"color", color}, {"shadows", shadows}});
}
SceneBuilder& SceneBuilder::directional_light(const glm::dvec3& direction, const glm::dvec3& color,
                                              bool shadows) {
    return light("directional", {{"direction", direction}, {"color", color}, {"shadows", shadows}});
}
SceneBuilder& SceneBuilder::material(const std::string& name, const Material& m) {
    m_materials.emplace_back(name, m);
    return *this;
}
SceneBuilder& SceneBuilder::object(const std::string& shape, Params params,
                                   const std::string& material) {
    m_objects.push_back({shape, std::move(params.values()), material, {}});
    return *this;
}
SceneBuilder& SceneBuilder::sphere(const glm::dvec3& c, double r, const std::string& mat) {
    return object("sphere", {{"center", c}, {"radius", r}}, mat);
}
SceneBuilder& SceneBuilder::plane(const glm::dvec3& n, double offset, const std::string& mat) {
    return object("plane", {{"normal", n}, {"offset", offset}}, mat);
}
SceneBuilder& SceneBuilder::box(const glm::dvec3& lo, const glm::dvec3& hi,
                                const std::string& mat) {
    return object("box", {{"min", lo}, {"max", hi}}, mat);
}
SceneBuilder& SceneBuilder::place(const Placement& p) {
    if (m_objects.empty()) throw InputError("SceneBuilder: place() before any object");
    auto& steps = m_objects.back().placement;
    steps.insert(steps.end(), p.steps().begin(), p.steps().end());
    return *this;
}

SceneBuilder& SceneBuilder::environment(const EnvironmentSpec& env) {
    m_environment = env;
    return *this;
}

EnvironmentPtr resolve_environment(const Registry& reg, const EnvironmentSpec& spec,
                                   const std::string& where) {
    auto env = std::make_shared<EnvironmentDesc>();
    env->layout = spec.layout;
    env->mode = spec.mode;
    env->background = spec.background;
    env->where = where;
    env->transform = resolve_placement(spec.placement.steps(), where + "/transform");
    const bool faces = spec.layout == EnvironmentLayout::cube && spec.files.size() == 6;
    if (!faces && spec.files.size() != 1)
        throw InputError(where + "/files: expected one image" +
                         (spec.layout == EnvironmentLayout::cube
                              ? std::string(" (a 4x3 cross) or six (the faces)")
                              : std::string()) +
                         ", got " + std::to_string(spec.files.size()));
    for (std::size_t i = 0; i < spec.files.size(); ++i) {
        const std::string at =
            where + (faces ? std::string("/faces/") + kCubeFaceKeys[i] : std::string("/file"));
        env->images.push_back(environment_image(
            reg, spec.layout, faces,
            {{"file", spec.files[i]}, {"colorspace", spec.colorspace}, {"filter", spec.filter}},
            at));
    }
    return env;
}

PluginUse environment_image(const Registry& reg, EnvironmentLayout layout, bool face,
                            std::map<std::string, ParamValue> image, const std::string& where) {
    image["map_type"] = std::string(layout == EnvironmentLayout::sphere     ? "spherical"
                                    : layout == EnvironmentLayout::cylinder ? "cylindrical"
                                                                            : "planar");
    image["once"] = face;
    return resolve_use(reg, PluginKind::Pattern, "image", std::move(image), where);
}

Scene SceneBuilder::build() const {
    Scene s = m_scene;
    s.source = "SceneBuilder";
    for (const auto& [name, m] : m_materials) {
        if (s.find_material(name) >= 0)
            throw InputError("SceneBuilder: material '" + name + "' defined twice");
        s.materials.push_back(m.resolve(name, *m_reg, "SceneBuilder: /materials/" + name));
    }
    for (std::size_t i = 0; i < m_lights.size(); ++i)
        s.lights.push_back(resolve_use(*m_reg, PluginKind::Light, m_lights[i].first,
                                       m_lights[i].second,
                                       "SceneBuilder: light " + std::to_string(i)));
    for (std::size_t i = 0; i < m_effects.size(); ++i)
        s.atmosphere.push_back(resolve_use(*m_reg, PluginKind::Effect, m_effects[i].first,
                                           m_effects[i].second,
                                           "SceneBuilder: atmosphere " + std::to_string(i)));
    for (std::size_t i = 0; i < m_objects.size(); ++i) {
        const PendingObject& p = m_objects[i];
        const std::string where = "SceneBuilder: object " + std::to_string(i);
        ObjectDesc o;
        o.shape = resolve_use(*m_reg, PluginKind::Shape, p.shape, p.params, where);
        o.transform = resolve_placement(p.placement, where + "/transform");
        o.material = s.find_material(p.material);
        if (o.material < 0)
            throw InputError(where + ": refers to unknown material '" + p.material + "'");
        s.objects.push_back(std::move(o));
    }
    if (m_environment)
        s.environment = resolve_environment(*m_reg, *m_environment, "SceneBuilder: environment");
    check_scene(s);
    return s;
}

}  // namespace specula
