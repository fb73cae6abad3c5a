// SPDX-License-Identifier: Apache-2.0
// The tracer's secondary rays: the mirror ray, the refracted (or continued, or totally
// reflected, or dispersed) one, the gates they pass (trace level, bailout, the sample's budget,
// the path weight), their differentials, and what a ray that leaves the scene sees.
#include <cmath>
#include <utility>

#include <glm/geometric.hpp>

#include "renderer/dispersion.h"
#include "renderer/optics.h"
#include "renderer/tracer.h"

namespace specula {

namespace {

// POV-Ray's split (docs/povray-semantics.md 6.1): band i of n refracts by its own index, into a
// ray that carries the band (`beyond`, the interiors across, with its wavelength), and
// `traced(index, interiors)` gives its colour; that is weighed by the band's hue, and the sum
// divided by n.
template <class Traced>
glm::vec3 dispersed(const SurfaceDispersion& disp, float eta, Interior beyond, Traced traced) {
    glm::vec3 sum(0.0f);
    for (int i = 0; i < disp.bands; ++i) {
        const SpectralBand band = spectral_band(i, disp.bands);
        beyond.wavelength = band.wavelength;
        sum += traced(band_ior(eta, disp.ratio, band.wavelength), beyond) * band_hue(band);
    }
    return sum / float(disp.bands);
}

}  // namespace

// A reflected or refracted ray: black beyond max_trace_level or below adc_bailout, as
// POV-Ray's (docs/povray-semantics.md 5).
Tracer::ColourRef Tracer::secondary(const Departure& from, const glm::vec3& d, int level,
                                    float weight, const Interior& inside,
                                    const RayDifferential* rd) {
    if (level > m_scene.max_trace_level || !admitted(weight, true)) return {};
    return trace(from, d, level, weight, inside, rd);
}

// The gate of every secondary ray after its trace level: above adc_bailout (docs/povray-semantics.md 5) and
// within the sample's budget; a ray to be `traced` into the scene must also stay under the
// path weight cap (what it spawns could amplify further; an environment read spawns nothing).
// Counts the secondary ray it lets through.
bool Tracer::admitted(float weight, bool traced) {
    if (weight < m_scene.adc_bailout) return false;
    if (traced && !(weight <= kMaxPathWeight)) {
        ++m_count.cut;
        return false;
    }
    if (!spend()) return false;
    ++m_count.secondary;
    return true;
}

// One secondary ray out of the sample's budget; false (and counted) once it is used up.
bool Tracer::spend() {
    if (m_count.budget == 0) {
        ++m_count.cut;
        return false;
    }
    --m_count.budget;
    return true;
}

// A mirror ray (reflection, or total internal reflection). Traced; with an environment map in
// classic mode it reads the map at once, no object in its way (POV-Ray: `no_reflection` on
// every object, which its reflection rays, TIR's included, skip), within the same trace limits
// as a traced ray.
Tracer::ColourRef Tracer::mirrored(const Departure& from, const glm::vec3& d, int level,
                                   float weight, const Interior& inside,
                                   const RayDifferential* rd) {
    if (!m_scene.environment) return secondary(from, d, level, weight, inside, rd);
    if (m_scene.environment->classic()) {
        if (level > m_scene.max_trace_level || !admitted(weight, false)) return {};
        return {fog(from.o, d, kMissDistance, escaped(d, rd, true), inside)};
    }
    ++m_reflected;
    const ColourRef c = secondary(from, d, level, weight, inside, rd);
    --m_reflected;
    return c;
}

// The viewer-facing normal's change across the footprint: the shape's outward one, turned.
glm::vec3 Tracer::facing_dn(const SurfacePoint& sp, const glm::vec3& dP, bool front) const {
    const glm::vec3 dn = m_geometry.shape(sp.object).normal_derivative(sp, dP);
    return front ? dn : -dn;
}

// The differentials of a ray leaving the hit: its origin moves with the footprint, and
// `bend` (dD, dN) -> the new direction's change, for each pixel axis.
template <class Bend>
RayDifferential Tracer::leaving(const SurfacePoint& sp, bool front, const RayDifferential& in,
                                Bend bend) const {
    return {sp.dpdx, sp.dpdy, bend(in.dDdx, facing_dn(sp, sp.dpdx, front)),
            bend(in.dDdy, facing_dn(sp, sp.dpdy, front))};
}

// Of the mirror ray (and of a totally reflected one).
RayDifferential Tracer::reflected(const SurfacePoint& sp, const glm::vec3& d, bool front,
                                  const RayDifferential& in) const {
    return leaving(sp, front, in, [&](const glm::vec3& dD, const glm::vec3& dN) {
        return reflect_differential(d, sp.N, dD, dN);
    });
}

// Light through the surface of shaded hit s (docs/povray-semantics.md 6): straight on when
// neither the index nor the dispersion changes, else Heckbert's refraction about the normal
// turned to the incoming ray (a perturbed one may face away; POV-Ray's ComputeRefraction turns
// it), or, under total internal reflection (`total`), the mirror ray, whose colour is not
// filtered. Where white light disperses it splits into bands (6.1). `eta`: n_here / n_beyond.
// Fills next.through (and next.filtered, next.filter).
// Whether the ray reflects totally where a solid of the scene disperses: a ray that splits
// into bands never does as a whole, and one band refracts by its own index.
bool Tracer::totally_reflects_dispersed(const Shade& s, float eta, const Interior& inside) const {
    const SurfaceDispersion disp = dispersion_across(m_scene, inside, s.hit.object, s.entering);
    return bends(eta, disp) && !splits(disp, inside) &&
           totally_reflects(s.hit.d, facing(s.hit.d, s.sp->N), refracting_eta(eta, disp, inside));
}

// The transmitted ray's three ways, shared by the plain path and the one that knows of bands.
// Straight on, where the index does not change: a "continued" ray, which does not use up a
// trace level but passes the same gate as any other (POV-Ray tests a ray's level before it
// knows the ray continues, so light through the surface of a hit at the last level is cut);
// only the origin moves (no normal derivative needed).
[[gnu::always_inline]] inline void Tracer::continued(const Shade& s, float w,
                                                     const Interior& beyond, int level,
                                                     const RayDifferential* rd, Secondaries& next) {
    const SurfacePoint& sp = *s.sp;
    const glm::vec3& d = s.hit.d;
    if (level >= m_scene.max_trace_level || !admitted(w, true)) return;
    const RayDifferential on =
        rd ? RayDifferential{sp.dpdx, sp.dpdy, rd->dDdx, rd->dDdy} : RayDifferential{};
    next.filtered = true;
    next.filter = sp.transmission;
    next.through = trace(leave(sp, d), d, level, w, beyond, rd ? &on : nullptr);
}

// The film's factor for the mirror ray along R (Tracer::mirror_tint).
glm::vec3 Tracer::irid_tint(const CompiledMaterial& m, const SurfacePoint& sp, const glm::vec3& R) {
    return m.irid.factor(double(sp.inputs[m.irid.slot]), sp.N, R, sp.V);
}

// Reflected inside (total internal reflection): about the bumped normal as a mirror's, and
// tinted as the top layer's mirror is (POV-Ray reflects it with the top finish).
[[gnu::always_inline]] inline Tracer::ColourRef Tracer::reflected_inside(const Shade& s, float w,
                                                                         int level,
                                                                         const Interior& inside,
                                                                         const RayDifferential* rd,
                                                                         glm::vec3& tint) {
    const SurfacePoint& sp = *s.sp;
    const glm::vec3& d = s.hit.d;
    const RayDifferential r = rd ? reflected(sp, d, s.front, *rd) : RayDifferential{};
    const CompiledMaterial& top = s.m->top();  // the layer that shaded sp.N
    const bool bumped = top.bump != nullptr;
    const glm::vec3 R = mirror_dir(d, sp.N, bumped, bumped ? s.raw_normal : sp.N);
    tint = mirror_tint(top, sp, R);
    return mirrored(leave(sp, R), R, level + 1, w, inside, rd ? &r : nullptr);
}

// What comes through under total internal reflection: the ray reflected inside, unfiltered
// but for an iridescent film's tint.
[[gnu::always_inline]] inline void Tracer::totally_reflected(const Shade& s, float w, int level,
                                                             const Interior& inside,
                                                             const RayDifferential* rd,
                                                             Secondaries& next) {
    glm::vec3 tint;
    next.through = reflected_inside(s, w, level, inside, rd, tint);
    if (s.m->top().irid.on()) [[unlikely]] {
        next.filtered = true;
        next.filter = tint;
    }
}

// Refracted by the index ratio e into `to`, about Nl, the normal turned against the ray
// (against which the shape's normal derivative turns too).
[[gnu::always_inline]] inline Tracer::ColourRef Tracer::refracted(const Shade& s,
                                                                  const glm::vec3& Nl, float e,
                                                                  float w, int level,
                                                                  const Interior& to,
                                                                  const RayDifferential* rd) {
    const SurfacePoint& sp = *s.sp;
    const glm::vec3& d = s.hit.d;
    const float turn = Nl == sp.N ? 1.0f : -1.0f;
    glm::vec3 T;
    refract_dir(d, Nl, e, T);
    const RayDifferential r = rd ? leaving(sp, s.front, *rd,
                                           [&](const glm::vec3& dD, const glm::vec3& dN) {
                                               return refract_differential(d, Nl, e, dD, turn * dN);
                                           })
                                 : RayDifferential{};
    return secondary(leave(sp, T), T, level + 1, w, to, rd ? &r : nullptr);
}

void Tracer::transmitted(const Shade& s, float eta, bool total, int level, float weight,
                         const Interior& inside, const RayDifferential* rd, Secondaries& next) {
    // A scene with a dispersing solid takes the path that knows of bands.
    if (m_plan.dispersion) [[unlikely]]
        return transmitted_bands(s, eta, total, level, weight, inside, rd, next);
    const SurfacePoint& sp = *s.sp;
    next.through = ColourRef{};  // what a ray the gates stop brings: nothing, unfiltered
    const float w = weight * max3(glm::abs(sp.transmission));
    const Interior beyond = inside.crossed(s.hit.object, s.m->ior, s.entering);
    if (std::abs(eta - 1.0f) < kSameIor) return continued(s, w, beyond, level, rd, next);
    if (total) {  // unfiltered, but for an iridescent film's tint
        totally_reflected(s, w, level, inside, rd, next);
        return;
    }
    next.filtered = true;
    next.filter = sp.transmission;
    next.through = refracted(s, facing(s.hit.d, sp.N), eta, w, level, beyond, rd);
}

// transmitted() where a solid of the scene disperses (renderer/dispersion.h): a white ray
// splits into bands at a surface of unequal dispersion, a band refracts by its own index.
void Tracer::transmitted_bands(const Shade& s, float eta, bool total, int level, float weight,
                               const Interior& inside, const RayDifferential* rd,
                               Secondaries& next) {
    const SurfacePoint& sp = *s.sp;
    const glm::vec3& d = s.hit.d;
    next.through = ColourRef{};  // what a ray the gates stop brings: nothing, unfiltered
    const float w = weight * max3(glm::abs(sp.transmission));
    const Interior beyond = inside.crossed(s.hit.object, s.m->ior, s.entering);
    const SurfaceDispersion disp = dispersion_across(m_scene, inside, s.hit.object, s.entering);
    if (!bends(eta, disp)) return continued(s, w, beyond, level, rd, next);
    // A band beyond the critical angle reflects the white ray it was split from.
    if (total) {  // unfiltered, but for an iridescent film's tint
        totally_reflected(s, w, level, inside, rd, next);
        return;
    }
    const glm::vec3 Nl = facing(d, sp.N);
    next.filtered = true;
    next.filter = sp.transmission;
    if (splits(disp, inside)) {
        // The bands' colours are summed here, so each is traced and shaded at once, depth
        // first, the order a deferred tree records rays in: the same gates decide alike.
        const bool defer = std::exchange(m_defer, false);
        next.through = {dispersed(disp, eta, beyond, [&](float e, const Interior& band) {
            if (!totally_reflects(d, Nl, e)) return value(refracted(s, Nl, e, w, level, band, rd));
            glm::vec3 tint;
            const glm::vec3 c = value(reflected_inside(s, w, level, inside, rd, tint));
            return c * tint;
        })};
        m_defer = defer;
        return;
    }
    next.through = refracted(s, Nl, refracting_eta(eta, disp, inside), w, level, beyond, rd);
}

}  // namespace specula
