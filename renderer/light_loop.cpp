// SPDX-License-Identifier: Apache-2.0
// The tracer's light loop: the local illumination model (materials/model/local_model.h) over a
// batch of hits, with each light's visibility from its shadow rays, traced in packets and
// followed through transparent blockers; and the same model in double, the reference.
#include <algorithm>
#include <cmath>
#include <span>

#include <glm/geometric.hpp>

#include "renderer/bump_mapping.h"
#include "renderer/light_split.h"
#include "renderer/mesh_shading.h"
#include "renderer/tracer.h"

namespace specula {

// The local colour of a batch of hits, added to result[i] (materials/model/local_model.h: in the
// order one hit alone takes, so every hit's sum is the same to the bit), the shadow rays of
// each light going out together. mat[i] nullptr: not shaded here.
void Tracer::local(const SurfacePoint* sp, const CompiledMaterial* const* mat, glm::vec3* result,
                   int n) {
    if (m_plan.double_shading) return local_reference(sp, mat, result, n);
    fit_light_scratch(n);
    const auto shadowed = [&](const Light& light, const SurfacePoint* at, LightSample* ls,
                              char* lit, int count) {
        if (m_plan.shadows && light.casts_shadows()) shadow(light, at, ls, lit, count);
    };
    shade_local(sp, mat, n, m_scene.lights, m_scene.ambient_light, result, m_samples.data(),
                m_lit.data(), shadowed, {m_plan.ambient, m_plan.direct});
}

void Tracer::fit_light_scratch(int n) {
    if (int(m_samples.size()) >= n) return;
    m_samples.resize(std::size_t(n));
    m_lit.resize(std::size_t(n));
}

// local() with every term and light in double (ShadingPrecision::Double, the reference): the
// same hits widened, the same model, each light's visibility the float hit's (which traced
// the shadow rays: a light that float finds behind the surface or fully blocked adds nothing),
// each hit's sum in double, rounded once.
void Tracer::local_reference(const SurfacePoint* sp, const CompiledMaterial* const* mat,
                             glm::vec3* result, int n) {
    fit_light_scratch(n);
    if (int(m_ref_points.size()) < n) {
        m_ref_points.resize(std::size_t(n));
        m_ref_records.resize(std::size_t(n) * kMaxRecord);
        m_ref_sum.resize(std::size_t(n));
        m_ref_samples.resize(std::size_t(n));
        m_ref_lit.resize(std::size_t(n));
        m_visible.resize(std::size_t(n));
    }
    for (int i = 0; i < n; ++i) {
        const std::size_t u = std::size_t(i);
        m_ref_sum[u] = glm::dvec3(0.0);
        if (mat[i])
            m_ref_points[u] = widened(sp[i], mat[i]->record.size(), &m_ref_records[u * kMaxRecord]);
    }
    const auto as_float = [&](const Light& light, const SurfacePointD*, LightSampleD* ls, char* lit,
                              int count) {
        // The double samples carry the light's number (light_cases has set them).
        light_cases(light, ls[0].light, sp, mat, count, m_samples.data(), m_lit.data());
        std::fill_n(m_visible.begin(), count, glm::vec3(1.0f));
        if (m_plan.shadows && light.casts_shadows())
            shadow<true>(light, sp, m_samples.data(), m_lit.data(), count, m_visible.data());
        for (int i = 0; i < count; ++i) {
            const std::size_t u = std::size_t(i);
            if (!m_lit[u]) lit[i] = kUnlit;
            if (lit[i]) ls[i].Il *= glm::dvec3(m_visible[u]);
        }
    };
    shade_local(m_ref_points.data(), mat, n, m_scene.lights, glm::dvec3(m_scene.ambient_light),
                m_ref_sum.data(), m_ref_samples.data(), m_ref_lit.data(), as_float,
                {m_plan.ambient, m_plan.direct});
    for (int i = 0; i < n; ++i)
        result[i] += glm::vec3(m_ref_sum[std::size_t(i)]);
}

// Writes the shadow rays of every hit lit (lit[i]) from ray 0 on and returns how many: ray q
// of a hit is the light's ray ray_of(q), of its weight share(w).
template <class RayOf, class Share>
int Tracer::fill_shadow_rays(const Light& light, const SurfacePoint* sp, const LightSample* ls,
                             const char* lit, int n, int count, RayOf ray_of, Share share) {
    int rays = 0;
    for (int i = 0; i < n; ++i) {
        if (!lit[i]) continue;
        const SurfacePoint& at = sp[i];
        // Above this |Ng.dir| the ray is POV-Ray's (RayTolerances::leave's first case), found
        // once per hit rather than per ray.
        const float cut = at.P_error / m_tol.shadow;
        for (int q = 0; q < count; ++q, ++rays) {
            const ShadowRay r = light.shadow_ray(at.P, ls[i], ray_of(q));
            const float tmax = m_tol.shadow_end(r.distance, at.P_error);
            if (std::abs(glm::dot(at.Ng, r.dir)) > cut) [[likely]]
                m_shadow.set(rays, at.P, r.dir, m_tol.shadow, tmax);
            else
                set_leaving(rays, at, r.dir, tmax);
            m_weight[std::size_t(rays)] = share(r.weight);
            m_distance[std::size_t(rays)] = r.distance;
        }
    }
    return rays;
}

// The rays of one block of a shared light's grid, each weighing for the `share` blocks; out
// of line, so that the plain loop of every other light stays as short as it was.
int Tracer::fill_block_rays(const Light& light, const SurfacePoint* sp, const LightSample* ls,
                            const char* lit, int n, const std::vector<int>& block, float share) {
    return fill_shadow_rays(
        light, sp, ls, lit, n, int(block.size()), [&](int q) { return block[std::size_t(q)]; },
        [share](float w) { return w * share; });
}

// The shadow rays of `light` from every hit it lights (lit[i]), traced together: each such
// hit's light ls[i] is scaled by what gets through, and lit[i] cleared where nothing does.
// With `Seen`, also what gets through per hit, into seen[i] (the double reference's shadow
// factor); a template, so that the float path's code stays as it is.
template <bool Seen>
void Tracer::shadow(const Light& light, const SurfacePoint* sp, LightSample* ls, char* lit, int n,
                    glm::vec3* seen) {
    // A pixel's samples share an area light's grid: this one traces its block, each ray
    // weighing for the blocks it stands for. One block: every ray, weights as they are.
    const int all = light.shadow_ray_count();
    const LightBlock block = m_splits.block(light, all, m_sample_base, m_sample);
    const int count = block.rays ? int(block.rays->size()) : all;
    if (m_plan.specialized && count > 1 &&
        shadow_proven<Seen>(light, block, count, sp, ls, lit, n, seen))
        return;
    // Sized for every hit lit, filled by index, then cut to the rays written.
    m_shadow.resize(n * count);
    m_weight.resize(std::size_t(n * count));
    m_distance.resize(std::size_t(n * count));
    const int rays =
        block.rays
            ? fill_block_rays(light, sp, ls, lit, n, *block.rays, float(block.blocks))
            : fill_shadow_rays(
                  light, sp, ls, lit, n, count, [](int q) { return q; }, [](float w) { return w; });
    m_shadow.resize(rays);
    if (m_shadow.size() == 0) return;
    // An exact skip: only the planes are asked when no bounded shape can meet any ray of the
    // batch (a tile whose frustum towards a point light holds no object's box).
    const bool bounded = !m_plan.specialized || m_geometry.may_block(m_shadow);
    if (!bounded) m_count.skipped += std::uint64_t(m_shadow.size());
    // Every ray first asks whether anything is in its way, in packets. Through transparent
    // blockers that search keeps what each ray crosses of them; only a ray that met an opaque
    // object, or more than it keeps, is searched again for its crossings.
    m_count.shadow += std::uint64_t(m_shadow.size());
    if (m_plan.transparent_shadows && bounded)
        m_geometry.occluded_crossings(m_shadow, m_blocked, nullptr, m_scene.shadow_opaque.data(),
                                      m_kept);
    else
        m_geometry.occluded(m_shadow, m_blocked, bounded);
    take_rays<Seen>(sp, ls, lit, lit, n, count, bounded, seen);
}

// For each hit `traced`, what gets through its rays (`count` each, in order, traced in
// m_blocked): ls[i] scaled by it, lit[i] cleared where it is nothing.
template <bool Seen>
inline void Tracer::take_rays(const SurfacePoint* sp, LightSample* ls, char* lit,
                              const char* traced, int n, int count, bool bounded, glm::vec3* seen) {
    int ray = 0;
    for (int i = 0; i < n; ++i) {
        if (!traced[i]) continue;
        glm::vec3 visible(0.0f);
        for (int k = 0; k < count; ++k, ++ray) {
            const std::size_t j = std::size_t(ray);
            const glm::vec3 through = !m_blocked[j] ? glm::vec3(1.0f)
                                      : m_plan.transparent_shadows
                                          ? let_through(ray, sp[i].P_error, bounded)
                                          : glm::vec3(0.0f);
            visible += m_weight[j] * through;
        }
        if (!(max3(visible) > 0.0f))
            lit[i] = false;
        else
            ls[i].Il *= visible;
        if constexpr (Seen) seen[i] = visible;
    }
}

// shadow() for a light with a hull (an area light), with exact skips per hit before any ray
// is written (prove_hits): nothing in the way of a hit whose pyramid towards the hull meets no
// shape (a floor point in full light), nothing through for one whose pyramid passes through a
// ball inside an opaque object (a floor point in a sphere's umbra), the planes only for one
// whose pyramid meets nothing else. False, having done nothing, for a light with no hull. Out
// of line, so that every other light's path keeps its short loop.
template <bool Seen>
bool Tracer::shadow_proven(const Light& light, const LightBlock& block, int count,
                           const SurfacePoint* sp, LightSample* ls, char* lit, int n,
                           glm::vec3* seen) {
    const int proven = prove_hits(light, sp, lit, n, count);
    if (proven < 0) return false;
    m_shadow.resize(n * count);
    m_weight.resize(std::size_t(n * count));
    m_distance.resize(std::size_t(n * count));
    const char* traced = m_traced.data();
    const int rays =
        block.rays ? fill_block_rays(light, sp, ls, traced, n, *block.rays, float(block.blocks))
                   : fill_shadow_rays(
                         light, sp, ls, traced, n, count, [](int q) { return q; },
                         [](float w) { return w; });
    m_shadow.resize(rays);
    m_count.shadow += std::uint64_t(m_shadow.size());
    if (m_plan.transparent_shadows)
        m_geometry.occluded_crossings(m_shadow, m_blocked, &planes_only(n, count),
                                      m_scene.shadow_opaque.data(), m_kept);
    else
        m_geometry.occluded(m_shadow, m_blocked, planes_only(n, count));
    settle_proven<Seen>(light, block, ls, lit, n, count, seen);
    take_rays<Seen>(sp, ls, lit, traced, n, count, true, seen);
    return true;
}

// The hits prove_hits settled without rays: one in full light receives its rays' weights
// summed in their order, as the loop over traced rays sums them; one blocked, nothing; one
// whose rays cross only its own surface, their weights times what it lets through. Out of
// line, so that every other light's path keeps its short loop.
template <bool Seen>
void Tracer::settle_proven(const Light& light, const LightBlock& block, LightSample* ls, char* lit,
                           int n, int count, glm::vec3* seen) {
    float full = 0.0f;
    for (int q = 0; q < count; ++q) {
        const int k = block.rays ? (*block.rays)[std::size_t(q)] : q;
        const float w = float(light.shadow_ray_weight(k));
        full += block.rays ? w * float(block.blocks) : w;
    }
    const auto settle = [&](int i, const glm::vec3& visible) {
        if (!(max3(visible) > 0.0f))
            lit[i] = false;
        else
            ls[i].Il *= visible;
        if constexpr (Seen) seen[i] = visible;
    };
    for (int i = 0; i < n; ++i) {
        const HitProof proof = HitProof(m_proof[std::size_t(i)]);
        if (!lit[i] || (proof != kClear && proof != kBlocked)) continue;
        settle(i, glm::vec3(proof == kClear ? full : 0.0f));
    }
    // A pass of their own, so that the common loop above stays as short as it was.
    if (!m_through_own) return;
    for (int i = 0; i < n; ++i)
        if (lit[i] && m_proof[std::size_t(i)] == kThroughOwn)
            settle(i, through_own(light, block, m_through[std::size_t(i)]));
}

// What a hit proven kThroughOwn receives: each ray's weight times what its own surface lets
// through, summed in the rays' order, as the loop over traced rays sums them.
glm::vec3 Tracer::through_own(const Light& light, const LightBlock& block,
                              const glm::vec3& through) const {
    glm::vec3 visible(0.0f);
    const int count = block.rays ? int(block.rays->size()) : light.shadow_ray_count();
    for (int q = 0; q < count; ++q) {
        const int k = block.rays ? (*block.rays)[std::size_t(q)] : q;
        const float w = float(light.shadow_ray_weight(k));
        visible += (block.rays ? w * float(block.blocks) : w) * through;
    }
    return visible;
}

// Whether every ray of `p`, from hit `at`, crosses only its own surface, once, and what that
// lets through (the caller has transparent shadows on): a see-through sphere of constant
// inputs, with no layers, caustics, fading or facets (what the crossing's search would take:
// Tracer::cross), whose far side the rays leave by (Geometry::crosses_own_once), with no
// other shape or plane in their way.
bool Tracer::crosses_own(const SurfacePoint& at, const LeavingSurface& from, const Pyramid& p,
                         glm::vec3& through) const {
    if (m_plan.facets && m_scene.faceted(at.object)) return false;
    const CompiledMaterial& m = material(at);
    if (!m.transmits || !m.bindings.empty() || m.shadow_extras || m.fade.on_shadows()) return false;
    if (!m_geometry.crosses_own_once(from, p) || m_geometry.may_block_from(p, at.object) ||
        m_geometry.planes_may_block_from(p, at.object))
        return false;
    SurfacePoint sp;
    static_cast<SurfaceInteraction&>(sp) = static_cast<const SurfaceInteraction&>(at);
    float record[kMaxRecord];
    prepare_surface(m, sp, record, 1.0f);
    through = sp.transmission;
    return true;
}

// Sets m_proof[i] for each lit hit from what Geometry proves of the pyramid from its point
// over the light's hull, and m_traced[i] for those whose rays must still be written (lit,
// and neither clear nor blocked). Only a hit whose every ray leaves from its point is proven
// (RayTolerances::leave's first three cases). Returns 1 when any hit is proven, 0 when none,
// -1 when the light has no hull to prove it from.
int Tracer::prove_hits(const Light& light, const SurfacePoint* sp, const char* lit, int n,
                       int count) {
    glm::vec3 hull[4];
    const int corners = light.shadow_ray_hull(hull);
    if (corners == 0) return -1;
    m_proof.assign(std::size_t(n), kUnproven);
    m_traced.assign(lit, lit + n);
    if (int(m_through.size()) < n) m_through.resize(std::size_t(n));
    m_through_own = false;
    // Through transparent blockers only an opaque object's ball proves a ray blocked.
    const char* opaque = m_plan.transparent_shadows ? m_scene.shadow_opaque.data() : nullptr;
    bool any = false;
    for (int i = 0; i < n; ++i) {
        if (!lit[i]) continue;
        const SurfacePoint& at = sp[i];
        // The hull's least height over the tangent plane: no ray is shorter, and over the
        // farthest corner it bounds the sine of every ray's elevation.
        const Pyramid pyramid(at.P, hull, corners);
        if (!pyramid.valid) continue;
        const double rise = pyramid.least_height(glm::dvec3(at.Ng));
        const double reach = pyramid.reach;
        // Every ray POV-Ray's own, from the point at the shadow tolerance (leave's first
        // case); or every ray still from the point, its nearest hit at most kSkipReach
        // tolerances away: rising steeply enough (leave's second case), or from a point whose
        // error is within the scene's scale (its next two).
        const double cut = double(at.P_error) / double(m_tol.shadow);
        const double sine = rise > 0.0 ? rise / reach : 0.0;
        const bool common = sine > cut * 1.001 + 1e-6;
        if (!common && !(sine > cut / kSkipReach * 1.001 + 1e-6) &&
            !(kSkipReach * at.P_error < m_tol.shadow))
            continue;
        const LeavingSurface from{at.object, at.Ng, at.P_error, m_tol.shadow};
        const int own = m_geometry.leaves_for_good(from, pyramid) ? at.object : -1;
        HitProof proof = kUnproven;
        if (!m_geometry.may_block_from(pyramid, own)) {
            proof = m_geometry.planes_may_block_from(pyramid, own) ? kPlanesOnly : kClear;
        } else if (rise > 0.0) {
            // Every ray ends within this share of its length (RayTolerances::shadow_end at
            // the shortest ray, no shorter than the rise), less float's rounding.
            const double far = std::min(1.0 - double(m_tol.shadow) / rise,
                                        1.0 - double(kHitError) - double(at.P_error) / rise) -
                               1e-6;
            const float near = common ? m_tol.shadow : kSkipReach * m_tol.shadow;
            if (m_geometry.blocked_from(pyramid, near, far, opaque)) proof = kBlocked;
        } else if (rise < 0.0 && m_plan.transparent_shadows &&
                   crosses_own(at, from, pyramid, m_through[std::size_t(i)])) {
            proof = kThroughOwn;
            m_through_own = true;
        }
        if (proof == kUnproven) continue;
        m_proof[std::size_t(i)] = proof;
        any = true;
        (proof == kBlocked ? m_count.blocked : m_count.skipped) += std::uint64_t(count);
        if (proof == kPlanesOnly) continue;  // its rays are written, and counted then
        m_traced[std::size_t(i)] = 0;
        m_count.shadow += std::uint64_t(count);
    }
    return any ? 1 : 0;
}

// Per ray written, whether its hit was proven to meet the planes only.
const std::vector<char>& Tracer::planes_only(int n, int count) {
    m_planes_only.clear();
    for (int i = 0; i < n; ++i)
        if (m_traced[std::size_t(i)])
            m_planes_only.insert(m_planes_only.end(), std::size_t(count),
                                 char(m_proof[std::size_t(i)] == kPlanesOnly));
    return m_planes_only;
}

// A shadow ray that may meet its own surface beyond the tolerance: out of line, as it is rare
// (grazing light, or far from the camera), so that the common path stays short.
void Tracer::set_leaving(int ray, const SurfacePoint& at, const glm::vec3& dir, float tmax) {
    const Departure from = RayTolerances::leave(at.P, at.Ng, at.P_error, dir, m_tol.shadow);
    m_shadow.set(ray, from.o, dir, from.tmin, tmax);
}

// POV-Ray's fake caustics at a transparent blocker of interior `m`: 1 + |N.D|^(45 caustics),
// N the normal the surface (or layer) `shading` shades with: turned to the ray, smoothed,
// bumped, as at a camera hit.
float Tracer::caustic_gain(const CompiledMaterial& m, const CompiledMaterial& shading,
                           SurfacePoint& sp, const glm::vec3& dir) const {
    sp.N = glm::dot(sp.Ng, dir) < 0.0f ? sp.Ng : -sp.Ng;
    if (m_plan.shading_normals) turn_shading_normal(sp, dir);
    if (shading.bump && m_plan.patterns)
        sp.N = bumped_normal(*shading.bump, sp, m_scene.object_from_render[std::size_t(sp.object)]);
    return 1.0f + std::pow(std::abs(glm::dot(sp.N, dir)), m.caustics);
}

// What a blocker with layers or caustics lets through: the product over all its layers (one
// for a plain material; POV-Ray's shadow test has no cut-off) of what each transmits, times
// each layer's caustic gain.
glm::vec3 Tracer::layers_let_through(const CompiledMaterial& m, const SurfacePoint& at,
                                     const glm::vec3& dir) const {
    glm::vec3 through(1.0f);
    float record[kMaxRecord];
    const CompiledMaterial* plain[] = {&m};
    const std::span<const CompiledMaterial* const> stack =
        m.layers.empty() ? std::span<const CompiledMaterial* const>(plain)
                         : std::span<const CompiledMaterial* const>(m.layers);
    for (const CompiledMaterial* layer : stack) {
        SurfacePoint sp;
        static_cast<SurfaceInteraction&>(sp) = static_cast<const SurfaceInteraction&>(at);
        prepare_surface(*layer, sp, record, 1.0f);
        through *= sp.transmission;
        if (m.caustics > 0.0f) through *= caustic_gain(m, *layer, sp, dir);
    }
    return through;
}

// What crossing `hit` lets through, multiplied into `through`; false where it lets nothing
// through. `run`: how far the ray ran since the last crossing (inside the solid it leaves
// here, when it does). sp: the crossing's surface.
bool Tracer::cross(const Hit& hit, const glm::vec3& dir, float run, SurfacePoint& sp,
                   glm::vec3& through) const {
    // Facets may make an opaque object's point transparent, or the reverse.
    const bool faceted = m_plan.facets && m_scene.faceted(hit.object);
    if (!faceted &&
        !m_scene.materials[std::size_t(m_scene.object_material[std::size_t(hit.object)])].transmits)
        return false;
    // The blocker's own inputs at the crossing: its colour and filter may follow patterns.
    // However small filter + transmit are, they pass their share: POV-Ray's bailout test
    // there reads channels that never fall below it (docs/povray-semantics.md 4).
    float record[kMaxRecord];
    decode(hit, sp);
    const CompiledMaterial& m = material(sp);
    if (!m.transmits) return false;
    if (!m.shadow_extras) [[likely]] {
        prepare_surface(m, sp, record, 1.0f);
        through *= sp.transmission;
    } else {
        through *= layers_let_through(m, sp, dir);
    }
    // Leaving a fading solid: the segment ran inside it (POV-Ray: for fade_power > 0 only).
    if (m.fade.on_shadows() && glm::dot(dir, sp.Ng) > 0.0f) [[unlikely]]
        through *= fade_factor(m.fade, run);
    return true;
}

// How much light gets from the light to P along `dir`. Shadow rays start at the hit point
// itself, as POV-Ray's; the tolerance at both ends keeps the surface and the light's own
// position from counting as blockers. Transparent blockers filter the light at every surface
// crossing and the search goes on from there, unrefracted (docs/povray-semantics.md 4).
// `bounded` false: no bounded shape can be in the way (Geometry::may_block), only planes.
// `from` is the shadow ray's start and `err` its error bound (renderer/offsets.h); each
// crossing's search goes on from that crossing with its own.
// One search finds every crossing (Geometry::crossings); they are taken in order, each as a
// search from the last would take it: past that crossing's tolerance and short of the
// light's. Where that search would not be the same ray (it leaves off the point) or would
// look past where this one stopped, the rest is searched step by step.
glm::vec3 Tracer::transmittance(Departure from, const glm::vec3& dir, float distance, float err,
                                bool bounded) {
    if (!m_geometry.crossings(from.o, dir, from.tmin, m_tol.shadow_end(distance, err),
                              m_scene.shadow_opaque.data(), bounded, m_crossings))
        return transmittance_stepwise(from, dir, distance, err, bounded);
    return walk_crossings(from, dir, distance, err, bounded);
}

// What gets through to shadow ray `ray` of the batch, which its packet search found blocked
// or crossing (Geometry::occluded_crossings); `err`: its point's error bound.
glm::vec3 Tracer::let_through(int ray, float err, bool bounded) {
    const std::size_t j = std::size_t(ray);
    if (m_blocked[j] != CrossingBatch::kCrossed)
        return transmittance({m_shadow.o[j], m_shadow.tmin[j]}, m_shadow.d[j], m_distance[j], err,
                             bounded);
    // From the crossings the packet kept: every surface the ray meets, none opaque.
    const auto first = m_kept.hits.begin() + std::ptrdiff_t(j * CrossingBatch::kPerRay);
    m_crossings.hits.assign(first, first + m_kept.count[j]);
    for (Hit& h : m_crossings.hits) {
        h.o = m_shadow.o[j];
        h.d = m_shadow.d[j];
    }
    m_crossings.stopped = false;
    return walk_crossings({m_shadow.o[j], m_shadow.tmin[j]}, m_shadow.d[j], m_distance[j], err,
                          bounded);
}

// What gets through m_crossings (one search's, transmittance): see above.
glm::vec3 Tracer::walk_crossings(Departure from, const glm::vec3& dir, float distance, float err,
                                 bool bounded) {
    Crossings& c = m_crossings;
    // Few crossings, nearly sorted: insertion.
    for (std::size_t k = 1; k < c.hits.size(); ++k)
        for (std::size_t j = k; j > 0 && c.hits[j].t < c.hits[j - 1].t; --j)
            std::swap(c.hits[j], c.hits[j - 1]);
    if (c.stopped) c.hits.push_back(c.stop);
    glm::vec3 through(1.0f);
    float at = 0.0f;  // where the search from the last crossing starts, along the ray
    int crossed = 0;
    for (std::size_t k = 0; k < c.hits.size(); ++k) {
        const Hit& hit = c.hits[k];
        const float run = hit.t - at;
        if (!(run > from.tmin)) {
            // Within the last crossing's tolerance: that search would not see it. When it is
            // the opaque hit this search stopped at, what lies past it is still unsearched.
            if (c.stopped && k + 1 == c.hits.size())
                return through * transmittance_stepwise(from, dir, distance, err, bounded);
            continue;
        }
        if (!(run < m_tol.shadow_end(distance, err))) break;
        SurfacePoint sp;
        if (!cross(hit, dir, run, sp, through)) return glm::vec3(0.0f);
        if (++crossed == Crossings::kMax) return glm::vec3(0.0f);  // as the stepwise search
        from = RayTolerances::leave(sp.P, sp.Ng, sp.P_error, dir, m_tol.shadow);
        err = sp.P_error;
        distance -= run;
        at = hit.t;
        if (from.o != sp.P)
            return through * transmittance_stepwise(from, dir, distance, err, bounded);
    }
    return through;
}

// The same search one crossing at a time, each from the last (POV-Ray's own way).
glm::vec3 Tracer::transmittance_stepwise(Departure from, const glm::vec3& dir, float distance,
                                         float err, bool bounded) {
    glm::vec3 through(1.0f);
    for (int crossings = 0; crossings < Crossings::kMax; ++crossings) {
        Hit hit;
        if (!m_geometry.intersect(from.o, dir, from.tmin, m_tol.shadow_end(distance, err), hit,
                                  bounded))
            return through;
        SurfacePoint sp;
        if (!cross(hit, dir, hit.t, sp, through)) return glm::vec3(0.0f);
        from = RayTolerances::leave(sp.P, sp.Ng, sp.P_error, dir, m_tol.shadow);
        err = sp.P_error;
        distance -= hit.t;
    }
    return glm::vec3(0.0f);  // a pathological stack of surfaces: treat as opaque
}

}  // namespace specula
