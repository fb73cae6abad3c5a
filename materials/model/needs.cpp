// SPDX-License-Identifier: Apache-2.0
#include "materials/model/needs.h"

#include "materials/mapping/bump.h"
#include "materials/mapping/pattern.h"
#include "materials/model/registry.h"
#include "materials/model/scene.h"

namespace specula {

std::string describe(Need n) {
    static const std::pair<Need, const char*> names[] = {{Need::AmbientLight, "ambient_light"},
                                                         {Need::DirectLight, "direct_light"},
                                                         {Need::Emission, "emission"},
                                                         {Need::ShadowRays, "shadow_rays"},
                                                         {Need::UV, "uv"},
                                                         {Need::TangentFrame, "tangent_frame"},
                                                         {Need::ReflectionRays, "reflection_rays"},
                                                         {Need::RefractionRays, "refraction_rays"},
                                                         {Need::ObjectPoint, "object_point"},
                                                         {Need::Patterns, "patterns"},
                                                         {Need::Derivatives, "derivatives"},
                                                         {Need::ShadingNormals, "shading_normals"},
                                                         {Need::VertexShading, "vertex_shading"}};
    std::string s;
    for (const auto& [bit, name] : names)
        if (has(n, bit)) s += (s.empty() ? "" : "|") + std::string(name);
    return s.empty() ? "none" : s;
}

Need binding_needs(const PatternBinding& b, const Registry& reg) {
    Need n = Need::Patterns | (b.mapping == Mapping::UV ? Need::UV : Need::ObjectPoint);
    if (const PluginInfo* info = reg.find_info(PluginKind::Pattern, b.pattern.type))
        n |= info->instance_needs(b.pattern.params);
    // A filtered uv-mapped pattern turns the footprint into (u, v) steps through dP/du, dP/dv.
    if (b.mapping == Mapping::UV && has(n, Need::Derivatives)) n |= Need::TangentFrame;
    for (const MapEntry& e : b.map)
        if (e.sub) n |= binding_needs(*e.sub, reg);
    return n;
}

// A bump reads its pattern at every hit, and a normal_map's entries theirs.
Need bump_needs(const BumpDesc& b, const Registry& reg) {
    Need n = binding_needs(b.height, reg);
    if (b.method == BumpMethod::Blinn) n |= Need::TangentFrame | Need::UV;
    for (const NormalEntry& e : b.normal_map)
        n |= bump_needs(*e.normal, reg);
    return n;
}

Need material_needs(const MaterialDesc& m, const Registry& reg) {
    Need n = Need::None;
    if (const BindingPtr* b = std::get_if<BindingPtr>(&m.color)) n |= binding_needs(**b, reg);
    for (const PluginUse& t : m.terms) {
        if (const PluginInfo* info = reg.find_info(PluginKind::Term, t.type))
            n |= info->instance_needs(t.params);
        for (const auto& [name, v] : t.params.values())
            if (const BindingPtr* b = std::get_if<BindingPtr>(&v)) n |= binding_needs(**b, reg);
    }
    // A bump map reads its pattern at every hit; Blinn's method differentiates along
    // dP/du, dP/dv (and uv-mapped heights read (u, v) besides).
    if (m.normal) n |= bump_needs(*m.normal, reg);
    // A turbulent iridescent film reads POV-Ray's turbulence at the hit's world-space point,
    // which the tracer finds from the object-space one.
    if (m.turbulent_film()) n |= Need::ObjectPoint;
    return n;
}

}  // namespace specula
