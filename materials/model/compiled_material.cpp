// SPDX-License-Identifier: Apache-2.0
#include "materials/model/compiled_material.h"

#include "materials/model/layers.h"

#include "imaging/error.h"
#include "materials/mapping/pov_pattern.h"
#include "materials/model/needs.h"
#include "materials/model/plugin.h"
#include "materials/model/registry.h"
#include "materials/model/scene.h"
#include "materials/model/scene_schema.h"

namespace specula {
namespace {

// A binding's pattern read after its turbulence warps. Only a binding with warps gets one,
// so the reads of every other binding pay nothing for them.
class WarpedPattern final : public Pattern {
  public:
    WarpedPattern(std::unique_ptr<Pattern> inner, CompiledWarps warps)
        : m_inner(std::move(inner)), m_warps(std::move(warps)) {}
    PatternColor color(const PatternPoint& p, const SurfaceInteraction& si) const override {
        PatternPoint w = p;
        m_warps.apply(w);
        return m_inner->color(w, si);
    }
    double value(const glm::dvec3& q, const SurfaceInteraction& si) const override {
        return m_inner->value(m_warps.apply(q), si);
    }

  private:
    std::unique_ptr<Pattern> m_inner;
    CompiledWarps m_warps;
};

CompiledBinding compile_binding(const PatternBinding& b, std::size_t slot, const Registry& reg,
                                const Scene& scene, PatternContext ctx) {
    CompiledBinding c;
    c.slot = std::uint16_t(slot);
    c.colour = b.yields == ParamType::Color;
    c.pattern = reg.require<PatternPlugin>(b.pattern.type, scene.source).create(b.pattern.params);
    c.pattern->prepare(ctx);
    c.direct = b.style == MapStyle::Direct;
    if (CompiledWarps w = compile_warps(b, ctx, c.from_object); !w.empty())
        c.pattern = std::make_unique<WarpedPattern>(std::move(c.pattern), std::move(w));
    c.mapping = b.mapping;
    c.style = b.style;
    c.map = b.map;
    if (nested(b))
        for (const MapEntry& e : b.map)
            c.subs.push_back(e.sub ? std::make_unique<CompiledBinding>(
                                         compile_binding(*e.sub, slot, reg, scene, ctx))
                                   : nullptr);
    return c;
}

}  // namespace

CompiledWarps compile_warps(const PatternBinding& b, const PatternContext& ctx,
                            glm::dmat4& from_object) {
    CompiledWarps w;
    from_object = b.placement.inverse();
    if (b.warps.empty()) return w;
    // The steps between two warps, composed; the last group acts first on the point.
    const std::vector<std::vector<TransformStep>> groups = placement_groups(b);
    from_object = Transform(groups.back()).inverse();
    for (std::size_t k = b.warps.size(); k-- > 0;)
        w.stages.push_back(
            {b.warps[k].amount, b.warps[k].turbulence, Transform(groups[k]).inverse()});
    w.noise =
        &require_pov_noise(ctx.pov_noise, ctx.where + ": a turbulence warp reads POV-Ray's noise");
    return w;
}

glm::dvec3 CompiledWarps::apply(const glm::dvec3& q) const {
    glm::dvec3 out = q;
    for (const Stage& s : stages) {
        const glm::dvec3 d = noise->dturbulence({out.x, out.y, -out.z}, s.turbulence) * s.amount;
        out = glm::dvec3(s.then * glm::dvec4(out.x + d.x, out.y + d.y, out.z - d.z, 1.0));
    }
    return out;
}

void CompiledWarps::apply(PatternPoint& pp) const {
    pp.q = apply(pp.q);
    for (const Stage& s : stages) {
        const glm::dmat3 linear(s.then);
        pp.dqdx = linear * pp.dqdx;
        pp.dqdy = linear * pp.dqdy;
    }
}

namespace {

std::unique_ptr<CompiledBump> compile_bump(const BumpDesc& bd, const Registry& reg,
                                           const Scene& scene, PatternContext ctx) {
    auto b = std::make_unique<CompiledBump>();
    b->pattern = reg.require<PatternPlugin>(bd.height.pattern.type, scene.source)
                     .create(bd.height.pattern.params);
    b->pattern->prepare(ctx);
    b->frame = bd.height.placement.inverse();
    b->warps = compile_warps(bd.height, ctx, b->from_object);
    b->mapping = bd.height.mapping;
    b->raster = b->pattern->raster();
    b->method = bd.method;
    b->size = bd.size;
    b->step = bd.step;
    b->slope_map = bd.slope_map;
    b->style = bd.height.style;
    for (const NormalEntry& e : bd.normal_map) {
        b->entry_values.push_back({e.value, glm::dvec3(0.0), nullptr});
        b->entries.push_back(compile_bump(*e.normal, reg, scene, ctx));
    }
    if (bd.method == BumpMethod::PovRay) {
        b->form = b->pattern->pov_normal();
        b->size = double(float(bd.size));
        b->step = double(float(bd.step));
        for (SlopeEntry& e : b->slope_map)
            e.value = double(float(e.value));
    }
    return b;
}

Irid compile_irid(const MaterialDesc& m, const Scene& scene, PovNoiseSource* pov_noise,
                  const std::string& at) {
    Irid irid;
    irid.amount = float(m.irid);
    irid.thickness = float(m.irid_thickness);
    irid.turbulence = float(m.irid_turbulence);
    irid.wavelength = glm::vec3(scene.irid_wavelength);
    irid.noise_generator = scene.noise_generator;
    if (irid.turbulent())
        irid.noise =
            &require_pov_noise(pov_noise, scene.source + ": " + at +
                                              "/irid_turbulence: the film's turbulence reads "
                                              "POV-Ray's noise");
    return irid;
}

}  // namespace

CompiledMaterial CompiledMaterial::compile(const MaterialDesc& m, const Registry& reg,
                                           const Scene& scene, TextureSource* textures,
                                           PovNoiseSource* pov_noise, const glm::dvec3& origin) {
    CompiledMaterial cm;
    cm.ior = float(m.ior);
    cm.fade = {float(m.fade_distance), float(m.fade_power), glm::vec3(m.fade_color)};
    cm.caustics = float(kCausticsScale * m.caustics);
    cm.shadow_extras = cm.caustics > 0.0f || !m.layers.empty();
    cm.dispersion = float(m.dispersion);
    cm.dispersion_samples = m.dispersion_samples;
    if (!m.layers.empty()) return cm;  // shaded by its layers alone (link_layers)
    const Need needs = material_needs(m, reg);
    cm.reflects = has(needs, Need::ReflectionRays);
    cm.transmits = has(needs, Need::RefractionRays);
    // The colour's record (its three floats at slot 0), then each term's after it; every
    // bound input becomes a binding at its slot.
    // `at`: the JSON path of the inputs' owner, for the messages of patterns that read files.
    const auto append = [&](const ParamSet& params, const std::string& at) {
        for (const auto& [name, slot] : params.slots())
            if (const PatternBinding* b = params.binding(name))
                cm.bindings.push_back(
                    compile_binding(*b, cm.record.size() + slot, reg, scene,
                                    {textures, scene.source + ": " + at + "/" + name, pov_noise}));
        cm.record.insert(cm.record.end(), params.record().begin(), params.record().end());
    };
    const std::string at = "/materials/" + m.name;
    // The colour is the record's first input; the ior belongs to the interior, not the record.
    static const ParamSchema colour_only{*material_schema().find("color")};
    append(validate_params(colour_only, {{"color", m.color}}, scene.source + ": "), at);
    const std::string* power_owner = nullptr;  // the term that sets reflection_power
    for (const PluginUse& t : m.terms) {
        ParamSet params = t.params;
        params.set_base(int(cm.record.size()));
        append(params, at + "/" + t.type);
        cm.terms.push_back(reg.require<TermPlugin>(t.type, scene.source).create(params));
        const ShadingTerm& term = *cm.terms.back();
        if (term.prepares()) cm.preparing.push_back(&term);
        cm.weighs_reflection = cm.weighs_reflection || term.weighs_reflection();
        cm.lit_from_behind = cm.lit_from_behind || term.lit_from_behind();
        cm.conserves_energy = cm.conserves_energy || (cm.reflects && term.conserves_energy());
        if (term.reflection_power() != 1.0f) {
            if (power_owner)
                throw InputError(scene.source + ": " + at + ": terms '" + *power_owner + "' and '" +
                                 t.type +
                                 "' both raise the mirrored colour to a power; one mirror ray "
                                 "serves the material, so at most one term may");
            power_owner = &t.type;
            cm.reflection_power = term.reflection_power();
        }
    }
    if (m.irid > 0) {
        // The film's thickness is the record's last input; a turbulent one follows the point.
        cm.irid = compile_irid(m, scene, pov_noise, at);
        cm.irid.slot = std::uint16_t(cm.record.size());
        cm.record.push_back(cm.irid.thickness);
        if (cm.irid.turbulent()) {
            auto world = std::make_shared<std::vector<glm::dmat4>>();
            for (const ObjectDesc& o : scene.objects) {
                glm::dmat4 w = o.transform.matrix();
                w[3] += glm::dvec4(origin, 0.0);
                world->push_back(w);
            }
            CompiledBinding film;
            film.slot = cm.irid.slot;
            film.colour = false;
            film.pattern = make_irid_film(cm.irid, std::move(world));
            film.direct = true;
            film.style = MapStyle::Direct;
            cm.bindings.push_back(std::move(film));
        }
    }
    if (m.normal)
        cm.bump = compile_bump(*m.normal, reg, scene,
                               {textures, scene.source + ": " + at + "/normal", pov_noise});
    if (cm.record.size() > kMaxRecord)
        throw InputError(scene.source + ": material '" + m.name + "' has " +
                         std::to_string(cm.record.size()) + " number and colour inputs; at most " +
                         std::to_string(kMaxRecord) + " fit the renderer's per-hit record");
    return cm;
}

void CompiledMaterial::link_layers(std::vector<CompiledMaterial>& all, const Scene& scene) {
    for (std::size_t i = 0; i < all.size(); ++i) {
        CompiledMaterial& cm = all[i];
        cm.shading = &cm;
        if (scene.materials[i].layers.empty()) continue;
        cm.transmits = true;
        for (int j : layer_stack(scene, int(i))) {
            const CompiledMaterial& layer = all[std::size_t(j)];
            cm.layers.push_back(&layer);
            cm.reflects = cm.reflects || layer.reflects;
            // Light passes through the stack only if every layer lets some through.
            cm.transmits = cm.transmits && layer.transmits;
        }
        cm.top_layer = cm.shading = cm.layers.front();
    }
}

CompiledMaterial CompiledMaterial::of_terms(std::vector<std::unique_ptr<ShadingTerm>> terms) {
    CompiledMaterial cm;
    cm.terms = std::move(terms);
    for (const auto& t : cm.terms) {
        if (t->prepares()) cm.preparing.push_back(t.get());
        cm.lit_from_behind = cm.lit_from_behind || t->lit_from_behind();
    }
    return cm;
}

}  // namespace specula
