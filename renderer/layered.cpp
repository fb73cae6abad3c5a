// SPDX-License-Identifier: Apache-2.0
// The tracer's layered materials (materials/model/layers.h), POV-Ray's layered textures: the
// lower layers of a hit set up under its top layer, each shaded by the light loop and added
// to the hit's local colour through what the layers above let through, and each layer's own
// mirror ray. A plain material never comes here.
#include <algorithm>
#include <cmath>

#include "materials/model/layers.h"
#include "renderer/bump_mapping.h"
#include "renderer/optics.h"
#include "renderer/tracer.h"

namespace specula {

// The layers under the top (already set up in s.sp), top down, while what the layers above
// let through still exceeds adc_bailout (greyscale, as POV-Ray's loop ends): each a surface
// point of the hit's geometry with the layer's own normal (its bump map on the normal before
// any bump) and inputs. Afterwards s.sp's transmission is the whole stack's, each layer's
// conserve_energy applied in turn, for the transmitted ray.
void Tracer::add_layers(Shade& s, Layers& into, int owner) const {
    const CompiledMaterial& m = *s.m;
    SurfacePoint& top = *s.sp;
    if (m.top().conserves_energy) conserve_energy(m.top(), top);
    glm::vec3 filter = top.transmission;
    s.layers = &into;
    s.layer_first = into.n;
    s.layer_count = 0;
    for (std::size_t j = 1; j < m.layers.size(); ++j) {
        const float trans = std::min(1.0f, std::abs(grey(filter)));
        if (!(trans > m_scene.adc_bailout)) break;
        const CompiledMaterial& layer = *m.layers[j];
        const int k = into.n++;
        into.fit(into.n);
        const std::size_t u = std::size_t(k);
        SurfacePoint& sp = into.sp[u];
        static_cast<SurfaceInteraction&>(sp) = static_cast<const SurfaceInteraction&>(top);
        static_cast<ShadingValues<float>&>(sp) = ShadingValues<float>{};
        sp.N = s.raw_normal;
        if (layer.bump && m_plan.patterns)
            sp.N =
                bumped_normal(*layer.bump, sp, m_scene.object_from_render[std::size_t(sp.object)]);
        float* record = &into.records[u * kMaxRecord];
        prepare_surface(layer, sp, record, top.eta);
        if (layer.conserves_energy) conserve_energy(layer, sp);
        into.bound[u] = sp.inputs == record;
        into.mat[u] = &layer;
        into.weight[u] = filter;
        into.trans[u] = trans;
        into.owner[u] = owner;
        into.result[u] = glm::vec3(0.0f);
        filter *= sp.transmission;
        ++s.layer_count;
    }
    top.transmission = filter;
}

// The lower layers' local colours, by the light loop, added to their owners' in `result` in
// the layers' order, each times what the layers above it let through.
void Tracer::shade_layers(Layers& layers, glm::vec3* result) {
    if (layers.n == 0) [[likely]]
        return;
    for (int k = 0; k < layers.n; ++k)
        layers.at(k);
    local(layers.sp.data(), layers.mat.data(), layers.result.data(), layers.n);
    for (std::size_t k = 0; k < std::size_t(layers.n); ++k)
        result[layers.owner[k]] += layers.weight[k] * layers.result[k];
}

// The mirror rays of a layered hit's lower layers, each from its own normal, weighed by what
// the layers above let through (POV-Ray's ComputeLightedTexture): all found first, since
// tracing may reuse the scratch their surface points live in, then traced, then recorded
// together in m_mirrors after every deeper hit has recorded its own. Under total internal
// reflection a layer whose normal is the top's adds none (its light is the reflected ray's).
void Tracer::lower_mirrors(const Shade& s, bool total, int level, float weight,
                           const Interior& inside, const RayDifferential* rd, Secondaries& next) {
    MirrorRay lower[kMaxLayers];
    int n = 0;
    const glm::vec3& d = s.hit.d;
    for (int k = 0; k < s.layer_count; ++k) {
        const int e = s.layer_first + k;
        const CompiledMaterial& layer = *s.layers->mat[std::size_t(e)];
        if (!layer.reflects) continue;
        const SurfacePoint& sp = s.layers->at(e);
        if (total && sp.N == s.sp->N) continue;
        glm::vec3 r(0.0f);
        for (const auto& t : layer.terms)
            r += t->reflectivity(sp);
        if (!(max3(r) > 0.0f)) continue;
        const float w = layer.weighs_reflection ? max3(reflection_weight(layer, sp)) : max3(r);
        MirrorRay& q = lower[n++];
        q.mirror = r;
        q.power = layer.reflection_power;
        q.weight = weight * s.layers->trans[std::size_t(e)] * w;
        q.dir = mirror_dir(d, sp.N, layer.bump != nullptr, s.raw_normal);
        q.tint = mirror_tint(layer, sp, q.dir);
        q.from = leave(sp, q.dir);
        if (rd) q.rd = reflected(sp, d, s.front, *rd);
    }
    if (!n) return;
    LayerMirror traced[kMaxLayers];
    for (int k = 0; k < n; ++k) {
        const MirrorRay& q = lower[k];
        traced[k] = {q.mirror, q.tint, q.power,
                     mirrored(q.from, q.dir, level + 1, q.weight, inside, rd ? &q.rd : nullptr)};
    }
    next.extra = int(m_mirrors.size());
    next.extras = n;
    m_mirrors.insert(m_mirrors.end(), traced, traced + n);
}

}  // namespace specula
