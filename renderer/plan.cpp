// SPDX-License-Identifier: Apache-2.0
#include "renderer/plan.h"

#include <algorithm>

#include "materials/mapping/bump.h"
#include "materials/mapping/pattern.h"
#include "materials/model/environment.h"

namespace specula {

RenderPlan make_plan(const Scene& scene, const Registry& reg, bool specialize) {
    RenderPlan plan;
    plan.specialized = specialize;
    Need light_needs = Need::None;
    for (const PluginUse& l : scene.lights)
        if (const PluginInfo* info = reg.find_info(PluginKind::Light, l.type))
            light_needs |= info->instance_needs(l.params);
    Need term_needs = Need::None;
    for (const MaterialDesc& m : scene.materials)
        term_needs |= material_needs(m, reg);
    // A footprint-filtered environment map needs the differentials of the rays that escape.
    if (scene.environment)
        for (const PluginUse& u : scene.environment->images)
            if (const PluginInfo* info = reg.find_info(PluginKind::Pattern, u.type))
                if (has(info->instance_needs(u.params), Need::Derivatives))
                    term_needs |= Need::Derivatives;
    Need shape_needs = Need::None;
    for (const ObjectDesc& o : scene.objects)
        if (const PluginInfo* info = reg.find_info(PluginKind::Shape, o.shape.type))
            shape_needs |= info->instance_needs(o.shape.params);
    plan.needs = light_needs | term_needs | shape_needs;

    if (!specialize) {
        plan.log.push_back("plan: all stages (specialisation off)");
        return plan;
    }
    // Emitted light is summed where the ambient light is, independent of the lights.
    plan.ambient = has(term_needs, Need::AmbientLight) || has(term_needs, Need::Emission);
    plan.direct = has(term_needs, Need::DirectLight) && has(light_needs, Need::DirectLight);
    plan.shadows = plan.direct && has(light_needs, Need::ShadowRays);
    plan.reflection = has(term_needs, Need::ReflectionRays);
    plan.refraction = has(term_needs, Need::RefractionRays);
    // Dispersion acts only on refracted rays, and only where some solid's differs from 1.
    plan.dispersion = plan.refraction && std::any_of(scene.materials.begin(), scene.materials.end(),
                                                     [](const MaterialDesc& m) {
                                                         return m.dispersion != kDefaultDispersion;
                                                     });
    // Without a transparent material any blocker is opaque, and Embree's any-hit test is enough.
    plan.transparent_shadows = plan.shadows && plan.refraction;
    plan.atmosphere = !scene.atmosphere.empty();
    plan.patterns = has(term_needs, Need::Patterns);
    plan.object_point = has(term_needs, Need::ObjectPoint);
    plan.tangents = has(term_needs, Need::TangentFrame);
    plan.uv = has(term_needs, Need::UV) || plan.tangents;
    plan.derivatives = has(term_needs, Need::Derivatives);
    plan.shading_normals = has(shape_needs, Need::ShadingNormals);
    plan.vertex_shading = has(shape_needs, Need::VertexShading);
    // Facets choose the material by the object-space point, before any input is read.
    plan.facets = std::any_of(scene.objects.begin(), scene.objects.end(),
                              [](const ObjectDesc& o) { return !o.facets.empty(); });
    plan.object_point = plan.object_point || plan.facets;
    plan.layered = std::any_of(scene.materials.begin(), scene.materials.end(),
                               [](const MaterialDesc& m) { return !m.layers.empty(); });
    const auto line = [&](const char* what, bool on, const char* yes, const char* no) {
        plan.log.push_back(std::string(what) + ": " + (on ? yes : no));
    };
    line("ambient and emitted light", plan.ambient, "evaluated", "skipped");
    line("light loop", plan.direct, "evaluated", "skipped");
    plan.log.push_back(std::string("shadow rays: ") + (plan.shadows ? "traced" : "skipped") +
                       (plan.transparent_shadows ? ", through transparent blockers" : ""));
    line("reflected rays", plan.reflection, "traced", "skipped");
    line("transmitted rays", plan.refraction, "traced", "skipped");
    line("dispersion", plan.dispersion, "refracted rays split into bands", "none");
    line("atmosphere", plan.atmosphere, "applied", "skipped");
    line("patterns", plan.patterns, "evaluated per hit", "none (constant inputs)");
    line("object-space point", plan.object_point, "computed", "skipped");
    line("surface uv", plan.uv, "computed", "skipped");
    line("tangents dP/du, dP/dv", plan.tangents, "computed", "skipped");
    line("ray differentials dP/dx, dP/dy", plan.derivatives, "carried", "skipped");
    line("interpolated mesh normals", plan.shading_normals, "turned per hit", "none");
    line("Gouraud vertex intensities", plan.vertex_shading, "interpolated", "none");
    line("facets", plan.facets, "looked up per hit", "none");
    line("layered materials", plan.layered, "lower layers shaded per hit", "none");
    if (scene.environment)
        plan.log.push_back(std::string("environment map: ") + to_string(scene.environment->layout) +
                           ", " + to_string(scene.environment->mode) +
                           (scene.environment->background ? ", also the background" : ""));
    return plan;
}

}  // namespace specula
