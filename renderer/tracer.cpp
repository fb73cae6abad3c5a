// SPDX-License-Identifier: Apache-2.0
// The tracer's hits: each one's surface set up to the light loop, the batch of camera hits,
// the ray tree of their secondary hits (recorded per depth, shaded per depth, folded back up)
// and the composition of a hit's colour.
#include "renderer/tracer.h"

#include <algorithm>

#include <glm/exponential.hpp>
#include <glm/geometric.hpp>

#include "renderer/bump_mapping.h"
#include "renderer/mesh_shading.h"
#include "renderer/optics.h"
#include "renderer/pattern_inputs.h"

namespace specula {

// The steps every hit takes, used in this file alone: inlined where it calls them, as one
// function would be (a member of a class with external linkage is otherwise inlined only
// when small).
#define SPECULA_PER_HIT [[gnu::always_inline]] inline

// `rd`: the ray's differentials when the plan carries them, else nullptr. `from`: the ray's
// origin and nearest hit (RayTolerances::leave). With m_defer set (inside trace_camera), a hit
// is recorded for its level's batch instead of shaded.
Tracer::ColourRef Tracer::trace(const Departure& from, const glm::vec3& d, int level, float weight,
                                const Interior& inside, const RayDifferential* rd) {
    Hit hit;
    const glm::vec3& o = from.o;
    const bool found =
        m_geometry.intersect(o, d, from.tmin, std::numeric_limits<float>::infinity(), hit);
    if (!found) return {missed(o, d, inside, rd)};
    if (m_defer) return deferred(hit, level, weight, inside, rd);
    SurfacePoint sp;
    float record[kMaxRecord];
    Shade s;
    s.sp = &sp;
    s.record = record;
    if (const CompiledMaterial* lit = set_up(hit, inside, rd, s, s.result)) {
        if (m_plan.layered) [[unlikely]] {
            m_trace_layers.n = 0;
            if (s.m->top_layer) add_layers(s, m_trace_layers, 0);
        }
        local(&sp, &lit, &s.result, 1);
        if (m_plan.layered) [[unlikely]]
            shade_layers(m_trace_layers, &s.result);
    }
    return {finish(s, level, weight, inside, rd)};
}

void Tracer::trace_camera(const RayBatch& rays, const std::vector<RayDifferential>& rd,
                          const Interior& inside, glm::vec3* colour) {
    const int n = rays.size();
    m_geometry.intersect(rays, m_hits);
    if (int(m_shades.size()) < n) {
        m_shades.resize(std::size_t(n));
        m_points.resize(std::size_t(n));
        m_materials.resize(std::size_t(n));
        m_local.resize(std::size_t(n));
        m_ray_of.resize(std::size_t(n));
        m_records.resize(std::size_t(n) * kMaxRecord);
    }
    const auto differential = [&](int i) { return rd.empty() ? nullptr : &rd[std::size_t(i)]; };
    // Every hit's surface packed at the front of m_points in ray order, so that neighbouring
    // hits of one material form runs for the terms' batch hooks.
    int lit = 0;
    m_camera_layers.n = 0;
    m_mirrors.clear();
    for (int i = 0; i < n; ++i) {
        if (!m_hits.found[std::size_t(i)]) continue;
        Shade& s = m_shades[std::size_t(i)];
        const std::size_t j = std::size_t(lit++);
        s.sp = &m_points[j];
        s.record = &m_records[j * kMaxRecord];
        m_ray_of[j] = i;
        m_materials[j] = set_up(m_hits.hit[std::size_t(i)], inside, differential(i), s, m_local[j]);
    }
    if (m_plan.layered) [[unlikely]]
        for (int j = 0; j < lit; ++j) {
            Shade& s = m_shades[std::size_t(m_ray_of[std::size_t(j)])];
            if (m_materials[std::size_t(j)] && s.m->top_layer) add_layers(s, m_camera_layers, j);
        }
    local(m_points.data(), m_materials.data(), m_local.data(), lit);
    if (m_plan.layered) [[unlikely]]
        shade_layers(m_camera_layers, m_local.data());
    for (int j = 0; j < lit; ++j)
        m_shades[std::size_t(m_ray_of[std::size_t(j)])].result = m_local[std::size_t(j)];
    if (!m_plan.specialized || !(m_plan.reflection || m_plan.refraction)) {
        // The reference: each pixel's reflected and refracted rays traced and shaded one by
        // one, depth first (and the whole of a scene that has none).
        for (int i = 0; i < n; ++i) {
            m_count.budget = kSecondaryBudget;  // each camera sample's own
            colour[i] = m_hits.found[std::size_t(i)]
                            ? finish(m_shades[std::size_t(i)], 1, 1.0f, inside, differential(i))
                            : missed(rays.o[std::size_t(i)], rays.d[std::size_t(i)], inside,
                                     differential(i));
        }
        return;
    }
    // The secondary rays go out in the same order (depth first, pixel by pixel), so every
    // gate (trace level, bailout, the sample's budget) decides as above. Their hits are only
    // recorded, one batch per depth of the tile's ray tree; each batch is then shaded together
    // (its shadow rays in packets), and the tree folded bottom-up with the recursion's own
    // expressions: the image is the same to the bit.
    if (int(m_camera_next.size()) < n) m_camera_next.resize(std::size_t(n));
    m_defer = true;
    for (int i = 0; i < n; ++i) {
        m_count.budget = kSecondaryBudget;
        m_depth = 0;
        if (m_hits.found[std::size_t(i)])
            children(m_shades[std::size_t(i)], 1, 1.0f, inside, differential(i),
                     m_camera_next[std::size_t(i)]);
        else
            colour[i] =
                missed(rays.o[std::size_t(i)], rays.d[std::size_t(i)], inside, differential(i));
    }
    m_defer = false;
    shade_deferred();
    const bool fogged = in_atmosphere(inside);
    for (int i = 0; i < n; ++i)
        if (m_hits.found[std::size_t(i)])
            colour[i] = compose(m_shades[std::size_t(i)], m_camera_next[std::size_t(i)], fogged);
}

glm::vec3 Tracer::value(const ColourRef& r) const {
    return r.depth ? m_levels[std::size_t(r.depth)]->colour[std::size_t(r.index)] : r.known;
}

// A secondary hit recorded at the next depth, its own rays followed at once (depth first).
Tracer::ColourRef Tracer::deferred(const Hit& hit, int level, float weight, const Interior& inside,
                                   const RayDifferential* rd) {
    const int depth = m_depth + 1;
    Level& L = level_at(depth);
    const int j = L.n++;
    L.fit(L.n);  // only this depth grows here: the nodes being finished are shallower
    const std::size_t u = std::size_t(j);
    Shade& s = L.nodes[u].s;
    s.sp = &L.sp[u];
    s.record = &L.records[u * kMaxRecord];
    L.mat[u] = set_up(hit, inside, rd, s, L.result[u]);
    if (m_plan.layered && L.mat[u] && s.m->top_layer) [[unlikely]]
        add_layers(s, L.layers, j);
    L.bound[u] = s.sp->inputs == s.record;
    L.nodes[u].fogged = in_atmosphere(inside);
    m_depth = depth;
    children(s, level, weight, inside, rd, L.nodes[u].next);  // deeper levels grow only
    m_depth = depth - 1;
    return {glm::vec3(0.0f), depth, j};
}

// Shades every recorded depth as one batch, then folds the colours from the deepest up.
void Tracer::shade_deferred() {
    int top = 0;
    for (std::size_t depth = 1; depth < m_levels.size() && m_levels[depth]->n; ++depth) {
        Level& L = *m_levels[depth];
        // The arrays may have moved since a node was recorded: point it at its own again.
        for (std::size_t j = 0; j < std::size_t(L.n); ++j) {
            Shade& s = L.nodes[j].s;
            s.sp = &L.sp[j];
            s.record = &L.records[j * kMaxRecord];
            if (L.bound[j]) L.sp[j].inputs = s.record;
        }
        local(L.sp.data(), L.mat.data(), L.result.data(), L.n);
        if (m_plan.layered) [[unlikely]]
            shade_layers(L.layers, L.result.data());
        top = int(depth);
    }
    for (int depth = top; depth >= 1; --depth) {
        Level& L = *m_levels[std::size_t(depth)];
        for (std::size_t j = 0; j < std::size_t(L.n); ++j) {
            Node& node = L.nodes[j];
            node.s.result = L.result[j];
            L.colour[j] = compose(node.s, node.next, node.fogged);
        }
    }
    for (int depth = 1; depth <= top; ++depth)
        m_levels[std::size_t(depth)]->n = m_levels[std::size_t(depth)]->layers.n = 0;
}

SPECULA_PER_HIT glm::vec3 Tracer::missed(const glm::vec3& o, const glm::vec3& d,
                                         const Interior& inside, const RayDifferential* rd) const {
    return fog(o, d, kMissDistance, escaped(d, rd, m_reflected > 0), inside);
}

// The hit set up to the light loop (begin), and the start of its local colour in `local`: a
// Gouraud mesh's interpolated vertex intensities, which the light loop passes by (nullptr is
// returned), or zero, with the material the light loop shades it by.
// A layered hit's lower layers are added after (add_layers), where the plan has them.
SPECULA_PER_HIT const CompiledMaterial* Tracer::set_up(const Hit& hit, const Interior& inside,
                                                       const RayDifferential* rd, Shade& s,
                                                       glm::vec3& local) const {
    begin(hit, inside, rd, s);
    if (m_plan.vertex_shading && m_scene.vertex_shaded(hit.object)) {
        local = gouraud_at(m_scene.vertex_colors[std::size_t(hit.object)], hit.prim, hit.bary);
        return nullptr;
    }
    local = glm::vec3(0.0f);
    return &s.m->top();
}

// The surface at `hit` and the material's inputs there, up to the light loop.
SPECULA_PER_HIT void Tracer::begin(const Hit& hit, const Interior& inside,
                                   const RayDifferential* rd, Shade& s) const {
    s.hit = hit;
    s.result = glm::vec3(0.0f);
    const glm::vec3& d = hit.d;
    SurfacePoint& sp = *s.sp;
    sp = SurfacePoint{};
    // Entering or leaving follows the ray's interiors, not the normal: a plane whose normal
    // points away from the camera has the camera inside it (docs/povray-semantics.md 6).
    s.entering = !inside.contains(hit.object);
    decode(hit, sp);
    const CompiledMaterial& m = material(sp);
    const CompiledMaterial& top = m.top();
    s.m = &m;
    sp.V = -d;
    // Back faces shade like front faces: the normal turns towards the viewer (docs/povray-semantics.md 2.1).
    s.front = glm::dot(sp.Ng, d) < 0.0f;
    sp.N = s.front ? sp.Ng : -sp.Ng;
    if (m_plan.shading_normals) turn_shading_normal(sp, d);
    // The bump map perturbs that normal, which every term, the mirror and the refracted ray
    // then use (docs/povray-semantics.md 2.1, 5); shadow rays start from the same point regardless. A
    // perturbed normal that turns away from the viewer is kept as it is, as POV-Ray keeps it.
    s.raw_normal = sp.N;
    if (top.bump && m_plan.patterns)
        sp.N = bumped_normal(*top.bump, sp, m_scene.object_from_render[std::size_t(sp.object)]);
    // The footprint first: filtered patterns read it.
    if (rd) {
        sp.dpdx = transfer(rd->dOdx, rd->dDdx, d, hit.t, sp.Ng);
        sp.dpdy = transfer(rd->dOdy, rd->dDdy, d, hit.t, sp.Ng);
    }
    s.n_here = inside.here();
    s.n_beyond = inside.beyond(hit.object, m.ior, s.entering);
    prepare_surface(top, sp, s.record, s.n_beyond / s.n_here);
}

// After the light loop: the mirror, the refracted ray and fog, added to s.result.
SPECULA_PER_HIT glm::vec3 Tracer::finish(Shade& s, int level, float weight, const Interior& inside,
                                         const RayDifferential* rd) {
    // A scene with neither: compose's sum, with nothing to add.
    if (!(m_plan.reflection || m_plan.refraction))
        return fog(s.hit.o, s.hit.d, s.hit.t, s.result, inside);
    // The lower layers' mirrors this hit records, read by its compose and then dropped.
    const std::size_t mark = m_mirrors.size();
    Secondaries next;
    children(s, level, weight, inside, rd, next);
    const glm::vec3 c = compose(s, next, in_atmosphere(inside));
    m_mirrors.resize(mark);
    return c;
}

// The local colour, then the mirror's and what comes through, then fog: the sum's order.
SPECULA_PER_HIT glm::vec3 Tracer::compose(const Shade& s, const Secondaries& next,
                                          bool fogged) const {
    glm::vec3 result = s.result;
    if (next.reflects) {
        const glm::vec3 mirrored = value(next.reflected) * next.tint;
        const float power = s.m->top().reflection_power;
        result += next.mirror * (power == 1.0f ? mirrored : glm::pow(mirrored, glm::vec3(power)));
    }
    for (int k = 0; k < next.extras; ++k)
        [[unlikely]] {
            const LayerMirror& e = m_mirrors[std::size_t(next.extra + k)];
            const glm::vec3 mirrored = value(e.reflected) * e.tint;
            result +=
                e.mirror * (e.power == 1.0f ? mirrored : glm::pow(mirrored, glm::vec3(e.power)));
        }
    if (next.transmits)
        result += next.filtered ? next.filter * value(next.through) : value(next.through);
    return fogged ? fog_effect(s.hit.o, s.hit.d, s.hit.t, result) : result;
}

// The mirror ray and the refracted one of a shaded hit, traced (or recorded) in that order;
// a layered hit's lower layers each have a mirror ray of their own after the top's.
void Tracer::children(Shade& s, int level, float weight, const Interior& inside,
                      const RayDifferential* rd, Secondaries& next) {
    const CompiledMaterial& m = *s.m;
    const CompiledMaterial& top = m.top();
    SurfacePoint& sp = *s.sp;
    const glm::vec3& d = s.hit.d;
    next.reflects = next.transmits = next.filtered = false;
    next.extras = 0;
    // POV-Ray's conserve_energy: what the surface reflects is taken from what it lets
    // through, before that is weighed against adc_bailout (a layered stack's, layer by layer,
    // in add_layers).
    if (m.conserves_energy) [[unlikely]]
        conserve_energy(m, sp);
    const bool transmits = m_plan.refraction && m.transmits &&
                           std::min(1.0f, std::abs(grey(sp.transmission))) > m_scene.adc_bailout;
    const float eta = s.n_here / s.n_beyond;
    // Total internal reflection is known before the surface's own reflection, because it
    // replaces it: POV-Ray traces the totally reflected ray and then skips the reflection of
    // every layer whose normal is the top layer's, so a Fresnel mirror (1 under total
    // reflection) is not added a second time (trace.cpp: ComputeLightedTexture). A ray that
    // splits into bands is never reflected as a whole, and one band refracts by its own index
    // (renderer/dispersion.h).
    const bool total =
        transmits && (m_plan.dispersion ? totally_reflects_dispersed(s, eta, inside)
                                        : std::abs(eta - 1.0f) >= kSameIor &&
                                              totally_reflects(d, facing(d, sp.N), eta));
    // A layered hit's lower layers first: tracing the top's ray may reuse the scratch their
    // surface points live in.
    if (m_plan.reflection && m.top_layer && s.layer_count) [[unlikely]]
        lower_mirrors(s, total, level, weight, inside, rd, next);
    if (m_plan.reflection && top.reflects && !total) {
        const glm::vec3 r = mirror_reflectivity(top, sp);
        if (max3(r) > 0.0f) {
            const float w = mirror_weight(top, sp, r);
            const RayDifferential dr = rd ? reflected(sp, d, s.front, *rd) : RayDifferential{};
            next.reflects = true;
            next.mirror = r;
            const glm::vec3 R = mirror_dir(d, sp.N, top.bump != nullptr, s.raw_normal);
            next.tint = mirror_tint(top, sp, R);
            next.reflected =
                mirrored(leave(sp, R), R, level + 1, weight * w, inside, rd ? &dr : nullptr);
        }
    }
    if (transmits) {
        next.transmits = true;
        transmitted(s, eta, total, level, weight, inside, rd, next);
        // POV-Ray's interior fade: where the ray leaves a fading solid, what comes through
        // (refracted or totally reflected) keeps fade_factor of the length it ran inside.
        // After the ray's weight: POV-Ray weighs it by the filter alone.
        if (!s.entering && m.fade.on()) [[unlikely]] {
            const glm::vec3 f = fade_factor(m.fade, s.hit.t);
            next.filter = next.filtered ? next.filter * f : f;
            next.filtered = true;
        }
    }
}

}  // namespace specula
