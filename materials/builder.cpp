// SPDX-License-Identifier: Apache-2.0
#include "materials/builder.h"

#include <glm/geometric.hpp>

#include "materials/error.h"

namespace specula {

namespace {

// Ranges first (validate_params), then the plugin's own cross-parameter check.
PluginUse checked(const PluginInfo& info, const std::string& type,
                  const std::map<std::string, ParamValue>& params, const std::string& where) {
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

PluginUse resolve_term(const Registry& reg, const std::string& type,
                       const std::map<std::string, ParamValue>& params, const std::string& where) {
    return resolve_use(reg, PluginKind::Term, type, params, where);
}

PluginUse resolve_light(const Registry& reg, const std::string& type,
                        const std::map<std::string, ParamValue>& params, const std::string& where) {
    return resolve_use(reg, PluginKind::Light, type, params, where);
}

PluginUse resolve_effect(const Registry& reg, const std::string& type,
                         const std::map<std::string, ParamValue>& params,
                         const std::string& where) {
    return resolve_use(reg, PluginKind::Effect, type, params, where);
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
    m_color = c;
    return *this;
}

Material& Material::ior(double n) {
    m_ior = n;
    return *this;
}

Material& Material::term(const std::string& type, std::map<std::string, ParamValue> params) {
    m_terms.emplace_back(type, std::move(params));
    return *this;
}

Material& Material::set(const std::string& param, ParamValue value) {
    // Resolved in resolve(), against the registry the scene is built with (which may hold
    // external terms), so a misplaced name is reported with the material's name.
    m_sets.emplace_back(param, std::move(value));
    return *this;
}

MaterialDesc Material::resolve(const std::string& name, const Registry& reg,
                               const std::string& where) const {
    MaterialDesc m;
    m.name = name;
    m.color = m_color;
    m.ior = m_ior;
    auto terms = m_terms;
    for (const auto& [param, value] : m_sets) {
        std::map<std::string, ParamValue>* target = nullptr;
        for (auto& [type, params] : terms) {
            const TermPlugin* p = reg.find_term(type);
            if (!p || !p->info().schema.find(param)) continue;
            if (target)
                throw InputError(where + ": parameter '" + param +
                                 "' is declared by several terms; use term() to set it");
            target = &params;
        }
        if (!target)
            throw InputError(where + ": no term of this material has a parameter '" + param + "'");
        (*target)[param] = value;
    }
    for (const auto& [type, params] : terms)
        m.terms.push_back(resolve_term(reg, type, params, where + "/" + type));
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
SceneBuilder& SceneBuilder::light(const std::string& type,
                                  std::map<std::string, ParamValue> params) {
    m_lights.emplace_back(type, std::move(params));
    return *this;
}
SceneBuilder& SceneBuilder::atmosphere(const std::string& type,
                                       std::map<std::string, ParamValue> params) {
    m_effects.emplace_back(type, std::move(params));
    return *this;
}
SceneBuilder& SceneBuilder::trace_limits(int max_trace_level, double adc_bailout) {
    m_scene.max_trace_level = max_trace_level;
    m_scene.adc_bailout = adc_bailout;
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
SceneBuilder& SceneBuilder::sphere(const glm::dvec3& c, double r, const std::string& mat) {
    m_objects.emplace_back(Sphere{c, r}, mat);
    return *this;
}
SceneBuilder& SceneBuilder::plane(const glm::dvec3& n, double offset, const std::string& mat) {
    m_objects.emplace_back(Plane{n, offset}, mat);
    return *this;
}
SceneBuilder& SceneBuilder::box(const glm::dvec3& lo, const glm::dvec3& hi,
                                const std::string& mat) {
    m_objects.emplace_back(Box{lo, hi}, mat);
    return *this;
}

Scene SceneBuilder::build() const {
    Scene s = m_scene;
    s.source = "SceneBuilder";
    for (const auto& [name, m] : m_materials) {
        if (s.find_material(name) >= 0)
            throw InputError("SceneBuilder: material '" + name + "' defined twice");
        s.materials.push_back(m.resolve(name, *m_reg, "SceneBuilder: material '" + name + "'"));
    }
    for (std::size_t i = 0; i < m_lights.size(); ++i)
        s.lights.push_back(resolve_light(*m_reg, m_lights[i].first, m_lights[i].second,
                                         "SceneBuilder: light " + std::to_string(i)));
    for (std::size_t i = 0; i < m_effects.size(); ++i)
        s.atmosphere.push_back(resolve_effect(*m_reg, m_effects[i].first, m_effects[i].second,
                                              "SceneBuilder: atmosphere " + std::to_string(i)));
    for (const auto& [shape, mat] : m_objects) {
        ObjectDesc o{shape, s.find_material(mat)};
        if (o.material < 0)
            throw InputError("SceneBuilder: object refers to unknown material '" + mat + "'");
        if (Plane* p = std::get_if<Plane>(&o.shape); p && glm::length(p->normal) > 0) {
            // Unit normal, so that `offset` is a distance in both renderers.
            const double len = glm::length(p->normal);
            p->normal /= len;
            p->offset /= len;
        }
        s.objects.push_back(o);
    }
    check_scene(s);
    return s;
}

}  // namespace specula
