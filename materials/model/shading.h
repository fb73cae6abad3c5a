// SPDX-License-Identifier: Apache-2.0
// The native interfaces a reflection-model term and a light implement. Float on the hot path;
// implementations are immutable after construction, so any thread may call them.
#pragma once

#include <cstdint>

#include <glm/vec3.hpp>

#include "materials/model/interaction.h"
#include "materials/model/precision.h"
#include "materials/params/params.h"

namespace specula {

/// The material's inputs at a shaded point and what its terms' prepare() leaves for the others,
/// in precision T (materials/model/precision.h).
template <class T>
struct ShadingValues {
    using Scalar = T;
    /// The material's flat record at this point: every number and colour input of its terms,
    /// constants and pattern values alike (ParamSet::input gives the slots).
    const T* inputs = nullptr;
    Vec3T<T> base{T(0)};  // the surface colour C, scene-linear (its input, read once)
    /// n_beyond / n_here across this surface (1.5 entering glass from air, 1/1.5 leaving it),
    /// for Fresnel; 1 when the material has no ior.
    T eta = T(1);
    /// Share of the local light the surface shows: 1 - filter - transmit (POV-Ray 3.7's
    /// alpha, docs/povray-semantics.md 2.2). Ambient and diffuse terms scale by it; highlights do not.
    T opacity = T(1);
    /// What the surface lets through from behind: C * filter + transmit per channel.
    Vec3T<T> transmission{T(0)};

    T input(NumberInput i) const { return inputs[i.slot]; }
    Vec3T<T> input(ColorInput i) const {
        return {inputs[i.slot], inputs[i.slot + 1], inputs[i.slot + 2]};
    }
};

/// What a term sees at a shaded point on the hot path: the surface interaction (render space,
/// unit vectors) and the material's inputs there.
struct SurfacePoint : SurfaceInteraction, ShadingValues<float> {};

/// The same point for the double-precision reference: only what the terms read (the unit
/// vectors N and V, the point P) besides the inputs; patterns are not part of the reference,
/// their values arrive in `inputs` (a record of doubles).
struct SurfacePointD : ShadingValues<double> {
    glm::dvec3 P{0.0}, N{0.0}, V{0.0};
};

/// Light arriving at a point from one light, after attenuation and shadowing.
template <class T>
struct BasicLightSample {
    Vec3T<T> L{T(0)};        // unit vector towards the light
    T distance = T(0);       // to the light along L (+inf for directional lights)
    Vec3T<T> Il{T(0)};       // light colour reaching the point
    bool highlights = true;  // false for shadowless ("fill") lights, as in POV-Ray
    /// The light's index in the scene, set by the local model: what a term that draws a
    /// random number per light and point (POV-Ray's crand) draws it by.
    std::uint32_t light = 0;
};
using LightSample = BasicLightSample<float>;
using LightSampleD = BasicLightSample<double>;

/// One ray of a light's shadow test: only the shadow factor is sampled over an area light;
/// its direction, distance and attenuation come from the centre (docs/povray-semantics.md 3.1).
template <class T>
struct BasicShadowRay {
    Vec3T<T> dir{T(0)};  // unit, from the shaded point towards a point of the light
    T distance = T(0);   // to that point (+inf for directional lights)
    T weight = T(1);     // share of this ray in the shadow factor
};
using ShadowRay = BasicShadowRay<float>;
using ShadowRayD = BasicShadowRay<double>;

/// One additive term of the illumination model (ambient, Lambert, Phong...). Each hook exists
/// in float (the renderer's) and in double (the reference, docs/architecture.md "Precision"); a term
/// writes each formula once, as a template, and TermOf instantiates it for both.
class ShadingTerm {
  public:
    virtual ~ShadingTerm() = default;
    /// Light-independent part, e.g. ka * Ia * C.
    virtual glm::vec3 ambient(const SurfacePoint& sp, const glm::vec3& Ia) const {
        return glm::vec3(0.0f);
    }
    /// Part due to one light. Only called when N.L > kBacklightEpsilon.
    virtual glm::vec3 direct(const SurfacePoint& sp, const LightSample& ls) const {
        return glm::vec3(0.0f);
    }
    /// Part due to one light behind the surface (N.L <= kBacklightEpsilon, N facing the
    /// viewer): POV-Ray's backside diffuse illumination. Called only on the terms whose
    /// lit_from_behind() is true; a light behind the surface adds nothing to any other term.
    virtual glm::vec3 direct_behind(const SurfacePoint& sp, const LightSample& ls) const {
        return glm::vec3(0.0f);
    }
    virtual bool lit_from_behind() const { return false; }
    /// Runs before the other hooks: a term that makes the surface transparent sets
    /// sp.opacity and sp.transmission here.
    virtual void prepare(SurfacePoint& sp) const {}
    /// Whether prepare() does anything: the renderer calls it only on the terms that do, and
    /// spares every other term a virtual call per hit.
    virtual bool prepares() const { return true; }
    /// Mirror reflectivity per channel; the reflected ray is traced when it is non-zero.
    virtual glm::vec3 reflectivity(const SurfacePoint& sp) const { return glm::vec3(0.0f); }
    /// What the mirror ray's weight (against adc_bailout) takes from this term, when that is
    /// not its reflectivity (POV-Ray weighs a min/max reflection by the larger of the two);
    /// asked only of the terms whose weighs_reflection() is true.
    virtual glm::vec3 reflection_weight(const SurfacePoint& sp) const { return reflectivity(sp); }
    virtual bool weighs_reflection() const { return false; }
    /// The power the mirrored colour is raised to, per channel, before the reflectivity scales
    /// it: 1 / POV-Ray's reflection exponent.
    virtual float reflection_power() const { return 1.0f; }
    /// POV-Ray's conserve_energy: the light let through the surface loses the share it
    /// reflects, transmission x min(1, 1 - reflectivity) per channel.
    virtual bool conserves_energy() const { return false; }

    /// The same four hooks in double precision, for the reference.
    virtual glm::dvec3 ambient(const SurfacePointD& sp, const glm::dvec3& Ia) const {
        return glm::dvec3(0.0);
    }
    virtual glm::dvec3 direct(const SurfacePointD& sp, const LightSampleD& ls) const {
        return glm::dvec3(0.0);
    }
    virtual glm::dvec3 direct_behind(const SurfacePointD& sp, const LightSampleD& ls) const {
        return glm::dvec3(0.0);
    }
    virtual void prepare(SurfacePointD& sp) const {}
    virtual glm::dvec3 reflectivity(const SurfacePointD& sp) const { return glm::dvec3(0.0); }

    /// Batches, for a renderer that shades packets of hits: out[i] += the hook for point i.
    /// The defaults loop over the one-point hooks, so every term works batched; a term may
    /// override them with a vectorised form. Same results either way (tests/materials).
    virtual void ambient_batch(const SurfacePoint* sp, int n, const glm::vec3& Ia,
                               glm::vec3* out) const {
        for (int i = 0; i < n; ++i)
            out[i] += ambient(sp[i], Ia);
    }
    virtual void direct_batch(const SurfacePoint* sp, const LightSample* ls, int n,
                              glm::vec3* out) const {
        for (int i = 0; i < n; ++i)
            out[i] += direct(sp[i], ls[i]);
    }
};

/// The base of a term written once over the precision: `Impl` defines any of
///   template <class SP> Vec3T<typename SP::Scalar> ambient_at(const SP&, const Vec3T<...>& Ia)
///   template <class SP> Vec3T<typename SP::Scalar> direct_at(const SP&, const BasicLightSample<...>&)
///   template <class SP> Vec3T<typename SP::Scalar> behind_at(const SP&, const BasicLightSample<...>&)
///   template <class SP> void prepare_at(SP&)
///   template <class SP> Vec3T<typename SP::Scalar> reflectivity_at(const SP&)
///   template <class SP> Vec3T<typename SP::Scalar> reflection_weight_at(const SP&)
/// with SP = SurfacePoint or SurfacePointD, and TermOf overrides the matching float and double
/// hooks with them (a hook it does not define keeps the base's zero).
template <class Impl>
class TermOf : public ShadingTerm {
  public:
    glm::vec3 ambient(const SurfacePoint& sp, const glm::vec3& Ia) const final {
        return ambient_of(sp, Ia);
    }
    glm::vec3 direct(const SurfacePoint& sp, const LightSample& ls) const final {
        return direct_of(sp, ls);
    }
    glm::vec3 direct_behind(const SurfacePoint& sp, const LightSample& ls) const final {
        return behind_of(sp, ls);
    }
    void prepare(SurfacePoint& sp) const final { prepare_of(sp); }
    bool prepares() const final {
        return requires(const Impl& term, SurfacePoint& sp) {
            term.prepare_at(sp);
        };
    }
    glm::vec3 reflectivity(const SurfacePoint& sp) const final { return reflectivity_of(sp); }
    glm::vec3 reflection_weight(const SurfacePoint& sp) const final {
        if constexpr (requires { self().reflection_weight_at(sp); })
            return self().reflection_weight_at(sp);
        else
            return reflectivity_of(sp);
    }
    bool weighs_reflection() const final {
        return requires(const Impl& term, const SurfacePoint& sp) {
            term.reflection_weight_at(sp);
        };
    }
    glm::dvec3 ambient(const SurfacePointD& sp, const glm::dvec3& Ia) const final {
        return ambient_of(sp, Ia);
    }
    glm::dvec3 direct(const SurfacePointD& sp, const LightSampleD& ls) const final {
        return direct_of(sp, ls);
    }
    glm::dvec3 direct_behind(const SurfacePointD& sp, const LightSampleD& ls) const final {
        return behind_of(sp, ls);
    }
    void prepare(SurfacePointD& sp) const final { prepare_of(sp); }
    glm::dvec3 reflectivity(const SurfacePointD& sp) const final { return reflectivity_of(sp); }
    // The batches call the formula directly: one virtual call per batch, not per point.
    void ambient_batch(const SurfacePoint* sp, int n, const glm::vec3& Ia,
                       glm::vec3* out) const final {
        for (int i = 0; i < n; ++i)
            out[i] += ambient_of(sp[i], Ia);
    }
    void direct_batch(const SurfacePoint* sp, const LightSample* ls, int n,
                      glm::vec3* out) const final {
        for (int i = 0; i < n; ++i)
            out[i] += direct_of(sp[i], ls[i]);
    }

  private:
    const Impl& self() const { return static_cast<const Impl&>(*this); }
    template <class SP, class T = typename SP::Scalar>
    Vec3T<T> ambient_of(const SP& sp, const Vec3T<T>& Ia) const {
        if constexpr (requires { self().ambient_at(sp, Ia); })
            return self().ambient_at(sp, Ia);
        else
            return Vec3T<T>(T(0));
    }
    template <class SP, class T = typename SP::Scalar>
    Vec3T<T> direct_of(const SP& sp, const BasicLightSample<T>& ls) const {
        if constexpr (requires { self().direct_at(sp, ls); })
            return self().direct_at(sp, ls);
        else
            return Vec3T<T>(T(0));
    }
    template <class SP, class T = typename SP::Scalar>
    Vec3T<T> behind_of(const SP& sp, const BasicLightSample<T>& ls) const {
        if constexpr (requires { self().behind_at(sp, ls); })
            return self().behind_at(sp, ls);
        else
            return Vec3T<T>(T(0));
    }
    template <class SP>
    void prepare_of(SP& sp) const {
        if constexpr (requires { self().prepare_at(sp); }) self().prepare_at(sp);
    }
    template <class SP, class T = typename SP::Scalar>
    Vec3T<T> reflectivity_of(const SP& sp) const {
        if constexpr (requires { self().reflectivity_at(sp); })
            return self().reflectivity_at(sp);
        else
            return Vec3T<T>(T(0));
    }
};

/// What a medium does to a ray: the colour c it brings back becomes added + attenuation * c.
template <class T>
struct BasicFogEffect {
    Vec3T<T> attenuation{T(1)};
    Vec3T<T> added{T(0)};
};

/// A participating atmosphere (fog): changes the colour a ray brings back over its length.
class Atmosphere {
  public:
    virtual ~Atmosphere() = default;
    using Effect = BasicFogEffect<float>;
    using EffectD = BasicFogEffect<double>;
    /// What the medium does to a ray from `origin` (world space, double: fog may depend on
    /// absolute height) along unit `dir` whose first hit is at `distance` (kMissDistance for
    /// rays that escape). Several media combine as POV-Ray's fogs do: attenuations multiply,
    /// added light sums.
    virtual Effect effect(const glm::dvec3& origin, const glm::vec3& dir, float distance) const = 0;
    /// The same in double precision, for the reference.
    virtual EffectD effect(const glm::dvec3& origin, const glm::dvec3& dir,
                           double distance) const = 0;
};

/// The base of a medium written once over the precision: `Impl` defines
///   template <class T> BasicFogEffect<T> effect_at(const glm::dvec3&, const Vec3T<T>&, T)
template <class Impl>
class AtmosphereOf : public Atmosphere {
  public:
    Effect effect(const glm::dvec3& o, const glm::vec3& dir, float distance) const final {
        return static_cast<const Impl&>(*this).effect_at(o, dir, distance);
    }
    EffectD effect(const glm::dvec3& o, const glm::dvec3& dir, double distance) const final {
        return static_cast<const Impl&>(*this).effect_at(o, dir, distance);
    }
};

/// POV-Ray's fog mixing for a transmittance a (already floored by the fog's transmit):
/// (1 - a) * fog + a * ((1 - filter) + filter * fog) * c (docs/povray-semantics.md 7).
template <class T>
BasicFogEffect<T> fog_mix(T a, const Vec3T<T>& fog, T filter) {
    return {a * ((T(1) - filter) + filter * fog), (T(1) - a) * fog};
}

/// The depth at which an escaping ray meets the background, as POV-Ray's BOUND_HUGE
/// (docs/povray-semantics.md 7): fog covers the background too.
inline constexpr float kMissDistance = 2e10f;

/// A light source, bound to its parameters. Each hook exists in float and in double (the
/// reference); LightOf instantiates a light's templates for both.
class Light {
  public:
    virtual ~Light() = default;
    /// Direction, distance and colour of the light reaching P, before shadowing. Returns false
    /// when no light can reach P at all (so no shadow ray is needed).
    virtual bool illuminate(const glm::vec3& P, LightSample& out) const = 0;
    virtual bool illuminate(const glm::dvec3& P, LightSampleD& out) const = 0;
    /// Whether objects between P and the light block it.
    virtual bool casts_shadows() const = 0;
    /// Shadow rays per shaded point: 1 for point-like lights, N1 x N2 for area lights.
    virtual int shadow_ray_count() const { return 1; }
    /// Rays per row of that grid: ray k is row k / row, column k % row (the renderer shares a
    /// grid's rows and columns among a pixel's samples, renderer/light_split.h).
    virtual int shadow_ray_row() const { return shadow_ray_count(); }
    /// Writes up to four points whose convex hull holds every shadow ray's far end from any
    /// point (an area light's rectangle, grown by its jitter) and returns how many; 0, the
    /// default, when there is no such bound. The renderer proves from it that nothing lies
    /// between a point and the light, sparing the rays' search.
    virtual int shadow_ray_hull(glm::vec3* corners) const { return 0; }
    /// The weight of shadow ray k, the same at every point.
    virtual double shadow_ray_weight(int k) const { return 1.0 / shadow_ray_count(); }
    /// Shadow ray k towards the light from P, of weight shadow_ray_weight(k); the weights of
    /// all k sum to 1. The default is
    /// the single ray along the illumination direction (kept here, visible to the renderer,
    /// which inlines it for point-like lights).
    virtual ShadowRay shadow_ray(const glm::vec3& P, const LightSample& ls, int k) const {
        return {ls.L, ls.distance, 1.0f};
    }
    virtual ShadowRayD shadow_ray(const glm::dvec3& P, const LightSampleD& ls, int k) const {
        return {ls.L, ls.distance, 1.0};
    }
};

/// The base of a light written once over the precision: `Impl` defines
///   template <class T> bool illuminate_at(const Vec3T<T>& P, BasicLightSample<T>& out)
/// A light with several shadow rays (area) overrides both shadow_ray hooks with its own
/// template; the others keep Light's single ray along the illumination direction.
template <class Impl>
class LightOf : public Light {
  public:
    bool illuminate(const glm::vec3& P, LightSample& out) const final {
        return self().illuminate_at(P, out);
    }
    bool illuminate(const glm::dvec3& P, LightSampleD& out) const final {
        return self().illuminate_at(P, out);
    }

  private:
    const Impl& self() const { return static_cast<const Impl&>(*this); }
};

/// A light whose N.L is below this is skipped entirely: no diffuse and no highlight. POV-Ray
/// uses the same bound (docs/povray-semantics.md 2.2), which is what makes "light behind the surface" exact.
inline constexpr float kBacklightEpsilon = 1e-10f;

}  // namespace specula
