// SPDX-License-Identifier: Apache-2.0
#include "renderer/plan.h"

namespace specula {

RenderPlan make_plan(const Scene& scene, const Registry& reg, bool specialize) {
    RenderPlan plan;
    plan.specialized = specialize;
    bool any_shadow_light = false;
    for (const PluginUse& l : scene.lights) {
        if (const LightPlugin* p = reg.find_light(l.type)) plan.needs |= p->info().needs;
        // Every built-in light has a "shadows" flag; an external light without one is assumed
        // to cast shadows, which is the safe choice.
        auto it = l.params.values().find("shadows");
        const bool casts = it == l.params.values().end() ||
                           !std::holds_alternative<bool>(it->second) || std::get<bool>(it->second);
        any_shadow_light = any_shadow_light || casts;
    }
    Need term_needs = Need::None;
    for (const MaterialDesc& m : scene.materials)
        for (const PluginUse& t : m.terms)
            if (const TermPlugin* p = reg.find_term(t.type)) term_needs |= p->info().needs;
    plan.needs |= term_needs;

    if (!specialize) {
        plan.log.push_back("plan: all stages (specialisation off)");
        return plan;
    }
    plan.ambient = has(term_needs, Need::AmbientLight);
    plan.direct = has(term_needs, Need::DirectLight) && !scene.lights.empty();
    plan.shadows = plan.direct && any_shadow_light;
    if (plan.shadows) plan.needs |= Need::ShadowRays;
    plan.reflection = has(term_needs, Need::ReflectionRays);
    plan.refraction = has(term_needs, Need::RefractionRays);
    // Without a transparent material any blocker is opaque, and Embree's any-hit test is enough.
    plan.transparent_shadows = plan.shadows && plan.refraction;
    plan.atmosphere = !scene.atmosphere.empty();
    plan.log.push_back(std::string("ambient terms: ") + (plan.ambient ? "evaluated" : "skipped"));
    plan.log.push_back(std::string("light loop: ") + (plan.direct ? "evaluated" : "skipped"));
    plan.log.push_back(std::string("shadow rays: ") + (plan.shadows ? "traced" : "skipped") +
                       (plan.transparent_shadows ? ", through transparent blockers" : ""));
    plan.log.push_back(std::string("reflected rays: ") + (plan.reflection ? "traced" : "skipped"));
    plan.log.push_back(std::string("transmitted rays: ") +
                       (plan.refraction ? "traced" : "skipped"));
    plan.log.push_back(std::string("atmosphere: ") + (plan.atmosphere ? "applied" : "skipped"));
    return plan;
}

}  // namespace specula
