// SPDX-License-Identifier: Apache-2.0
// The native interfaces a reflection-model term and a light implement. Float on the hot path;
// implementations are immutable after construction, so any thread may call them.
#pragma once

#include <glm/vec3.hpp>

#include "materials/interaction.h"
#include "materials/params.h"

namespace specula {

/// What a term sees at a shaded point: the surface interaction (render space, unit vectors)
/// and the material's inputs there.
struct SurfacePoint : SurfaceInteraction {
    /// The material's flat record at this point: every number and colour input of its terms,
    /// constants and pattern values alike (ParamSet::input gives the slots).
    const float* inputs = nullptr;
    glm::vec3 base{0.0f};  // the surface colour C, scene-linear (its input, read once)
    /// n_beyond / n_here across this surface (1.5 entering glass from air, 1/1.5 leaving it),
    /// for Fresnel; 1 when the material has no ior.
    float eta = 1.0f;
    /// Share of the local light the surface shows: 1 - filter - transmit (POV-Ray 3.7's
    /// alpha, POVRAY.md 2.2). Ambient and diffuse terms scale by it; highlights do not.
    float opacity = 1.0f;
    /// What the surface lets through from behind: C * filter + transmit per channel.
    glm::vec3 transmission{0.0f};

    float input(NumberInput i) const { return inputs[i.slot]; }
    glm::vec3 input(ColorInput i) const {
        return {inputs[i.slot], inputs[i.slot + 1], inputs[i.slot + 2]};
    }
};

/// Light arriving at a point from one light, after attenuation and shadowing.
struct LightSample {
    glm::vec3 L{0.0f};       // unit vector towards the light
    float distance = 0.0f;   // to the light along L (+inf for directional lights)
    glm::vec3 Il{0.0f};      // light colour reaching the point
    bool highlights = true;  // false for shadowless ("fill") lights, as in POV-Ray
};

/// One ray of a light's shadow test: only the shadow factor is sampled over an area light;
/// its direction, distance and attenuation come from the centre (POVRAY.md 3.1).
struct ShadowRay {
    glm::vec3 dir{0.0f};    // unit, from the shaded point towards a point of the light
    float distance = 0.0f;  // to that point (+inf for directional lights)
    float weight = 1.0f;    // share of this ray in the shadow factor
};

/// One additive term of the illumination model (ambient, Lambert, Phong...).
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
    /// Runs before the other hooks: a term that makes the surface transparent sets
    /// sp.opacity and sp.transmission here.
    virtual void prepare(SurfacePoint& sp) const {}
    /// Mirror reflectivity per channel; the reflected ray is traced when it is non-zero.
    virtual glm::vec3 reflectivity(const SurfacePoint& sp) const { return glm::vec3(0.0f); }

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

/// A participating atmosphere (fog): changes the colour a ray brings back over its length.
class Atmosphere {
  public:
    virtual ~Atmosphere() = default;
    /// What the medium does to a ray from `origin` (world space, double: fog may depend on
    /// absolute height) along unit `dir` whose first hit is at `distance` (kMissDistance for
    /// rays that escape): the colour c brought back becomes added + attenuation * c. Several
    /// media combine as POV-Ray's fogs do: attenuations multiply, added light sums.
    struct Effect {
        glm::vec3 attenuation{1.0f};
        glm::vec3 added{0.0f};
    };
    virtual Effect effect(const glm::dvec3& origin, const glm::vec3& dir, float distance) const = 0;
};

/// POV-Ray's fog mixing for a transmittance a (already floored by the fog's transmit):
/// (1 - a) * fog + a * ((1 - filter) + filter * fog) * c (POVRAY.md 7).
inline Atmosphere::Effect fog_mix(float a, const glm::vec3& fog, float filter) {
    return {a * ((1.0f - filter) + filter * fog), (1.0f - a) * fog};
}

/// The depth at which an escaping ray meets the background, as POV-Ray's BOUND_HUGE
/// (POVRAY.md 7): fog covers the background too.
inline constexpr float kMissDistance = 2e10f;

/// A light source, bound to its parameters.
class Light {
  public:
    virtual ~Light() = default;
    /// Direction, distance and colour of the light reaching P, before shadowing. Returns false
    /// when no light can reach P at all (so no shadow ray is needed).
    virtual bool illuminate(const glm::vec3& P, LightSample& out) const = 0;
    /// Whether objects between P and the light block it.
    virtual bool casts_shadows() const = 0;
    /// Shadow rays per shaded point: 1 for point-like lights, N1 x N2 for area lights.
    virtual int shadow_ray_count() const { return 1; }
    /// Shadow ray k towards the light from P; the weights of all k sum to 1. The default is
    /// the single ray along the illumination direction.
    virtual ShadowRay shadow_ray(const glm::vec3& P, const LightSample& ls, int k) const {
        return {ls.L, ls.distance, 1.0f};
    }
};

/// A light whose N.L is below this is skipped entirely: no diffuse and no highlight. POV-Ray
/// uses the same bound (POVRAY.md 2.2), which is what makes "light behind the surface" exact.
inline constexpr float kBacklightEpsilon = 1e-10f;

}  // namespace specula
