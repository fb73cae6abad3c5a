// SPDX-License-Identifier: Apache-2.0
// What the pattern plugins share about noise: which noise a pattern reads (Specula's own,
// materials/mapping/noise.h, or POV-Ray's, materials/mapping/pov_noise.h), the generator of
// POV-Ray's, POV-Ray's turbulence warp (docs/povray-semantics.md 11.1), and the frame of
// POV-Ray's built-in patterns: the point they read and how their values are shaped.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "materials/mapping/noise.h"
#include "materials/mapping/pattern.h"
#include "materials/mapping/pov_noise.h"
#include "materials/mapping/wave.h"
#include "materials/params/params.h"

namespace specula {

/// "noise" ("specula", the default, or "povray") and "noise_generator", for the patterns that
/// offer both noises.
std::vector<ParamSpec> noise_choice_params();
/// "noise_generator" alone, for POV-Ray's patterns, which read POV-Ray's noise wherever they
/// read noise.
ParamSpec noise_generator_param();

/// The noise a pattern reads.
/// POV-Ray's noise from the render's `source`, for `what` reads it ("scene.json:
/// /materials/m/color: pattern 'granite' reads POV-Ray's noise"): throws InputError naming
/// `what` when there is no source, ToolError when the source cannot make it.
const PovNoise& require_pov_noise(PovNoiseSource* source, const std::string& what);

struct PatternNoise {
    bool povray = false;
    int generator = 2;              // POV-Ray's noise_generator: 1, 2 (its default) or 3
    const PovNoise* pov = nullptr;  // set by prepare() when povray

    /// From validated parameters; a schema without "noise" reads POV-Ray's, one without
    /// "noise_generator" generator 2.
    static PatternNoise from(const ParamSet& p);
    /// Fetches POV-Ray's noise from the render when the pattern reads it; throws naming
    /// ctx.where and `pattern` when the render has no source of it or the source fails.
    void prepare(const PatternContext& ctx, const std::string& pattern);
};

/// A pattern's turbulence: the amount on each axis and the sums' settings.
struct PatternTurbulence {
    glm::dvec3 amount{0.0};
    Turbulence specula;  // octaves, omega and lambda for Specula's sums
    PovTurbulence pov;   // the same for POV-Ray's

    bool any() const { return amount.x != 0 || amount.y != 0 || amount.z != 0; }
    /// From the parameters of Turbulence::params().
    static PatternTurbulence from(const ParamSet& p);
};

/// POV-Ray's turbulence warp, which it applies to every pattern but marble and wood (they read
/// the turbulence themselves): p + DTurbulence(p) * amount, component by component.
inline glm::dvec3 pov_turbulence_warp(const PovNoise& n, const glm::dvec3& p,
                                      const PatternTurbulence& t) {
    if (!t.any()) return p;
    const glm::dvec3 d = n.dturbulence(p, t.pov);
    return {p.x + d.x * t.amount.x, p.y + d.y * t.amount.y, p.z + d.z * t.amount.z};
}

/// The point a POV-Ray built-in pattern reads: the pattern-space point in POV-Ray's axes, moved
/// by the turbulence warp when there is turbulence; and POV-Ray's scalar Turbulence with the
/// same settings, which spiral1, spiral2 and agate add inside the pattern as well.
class PovWarp {
  public:
    /// From parameters of Turbulence::params() and, where the pattern reads noise,
    /// noise_generator_param(). `reads_noise`: the pattern reads POV-Ray's noise itself (its
    /// Noise or Turbulence), so it needs the noise without a warp too.
    PovWarp(const ParamSet& p, bool reads_noise);
    /// Fetches POV-Ray's noise when the pattern reads it (see PatternNoise::prepare).
    void prepare(const PatternContext& ctx, const std::string& pattern) {
        m_noise.prepare(ctx, pattern);
    }
    /// The point in POV-Ray's axes that the pattern reads at Specula's pattern-space point q.
    glm::dvec3 operator()(const glm::dvec3& q) const {
        const glm::dvec3 p = pov_axes(q);
        return m_turb.any() ? pov_turbulence_warp(*m_noise.pov, p, m_turb) : p;
    }
    /// The warped point moved by d, given in Specula's axes (see Pattern::value_around).
    glm::dvec3 around(const glm::dvec3& q, const glm::dvec3& d) const {
        return (*this)(q) + pov_axes(d);
    }
    /// POV-Ray's Turbulence(p) with the pattern's octaves, omega, lambda and generator; only
    /// for a PovWarp made with own_turbulence.
    double turbulence(const glm::dvec3& p) const {
        return m_noise.pov->turbulence(p, m_turb.pov, m_noise.generator);
    }
    const glm::dvec3& amount() const { return m_turb.amount; }
    /// POV-Ray's noise once prepared, when the pattern or its warp reads it (else null), and
    /// the generator the pattern reads.
    const PovNoise* noise() const { return m_noise.pov; }
    int generator() const { return m_noise.generator; }

  private:
    PatternNoise m_noise;
    PatternTurbulence m_turb;
};

/// POV-Ray's fall-off of a distance r (its CLIP_DENSITY): 1 - r for r in [0, 1], 0 beyond 1.
inline double pov_density(double r) {
    if (r < 0) return 1;
    return r > 1 ? 0 : 1 - r;
}

/// POV-Ray's Triangle_Wave, which spiral2 applies inside the pattern as well as by its wave:
/// its own fraction for negative v, so the rounding is POV-Ray's.
inline double pov_triangle_wave(double v) {
    const double o = v >= 0 ? v - std::floor(v) : v + 1 + std::floor(std::abs(v));
    return o >= 0.5 ? 2 * (1 - o) : 2 * o;
}

/// A POV-Ray built-in pattern whose value depends on the point alone (onion, leopard,
/// spherical...), read at the warped point and shaped by POV-Ray's frequency, phase and wave
/// step. `F` has the pattern's name (F::name) and its value at a point in POV-Ray's axes
/// (F::value).
template <class F>
class PovPointPattern final : public Pattern {
  public:
    /// The parameters it reads: the turbulence's, then the wave's.
    static ParamSchema schema() { return ParamSchema(Turbulence::params()).with(wave_params()); }

    explicit PovPointPattern(const ParamSet& p)
        : m_warp(p, false), m_wave(p, Wave::Held::PovBuiltin) {}
    void prepare(const PatternContext& ctx) override { m_warp.prepare(ctx, F::name); }
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override {
        return m_wave(F::value(m_warp(q)));
    }
    double value_around(const glm::dvec3& q, const glm::dvec3& d,
                        const SurfaceInteraction&) const override {
        return m_wave(F::value(m_warp.around(q, d)));
    }

  private:
    PovWarp m_warp;
    Wave m_wave;
};

/// What POV-Ray's patterns that have no Specula form share (crackle, cells, wrinkles, dents,
/// ripples, waves): POV-Ray's noise where the pattern or its turbulence reads it, POV-Ray's
/// turbulence warp, and the frequency, phase and wave step.
class PovWarpedPattern : public Pattern {
  public:
    /// Fetches POV-Ray's noise when the pattern reads it (see PatternNoise::prepare).
    void prepare(const PatternContext& ctx) override;

  protected:
    /// `name` labels errors; `reads_noise` says whether the pattern reads POV-Ray's noise
    /// itself, besides the turbulence warp.
    PovWarpedPattern(const ParamSet& p, const char* name, bool reads_noise);
    /// The pattern-space point in POV-Ray's axes, moved by POV-Ray's turbulence warp.
    glm::dvec3 point(const glm::dvec3& q) const { return m_warp(q); }
    /// The same moved by d (in Specula's axes), for value_around.
    glm::dvec3 point_around(const glm::dvec3& q, const glm::dvec3& d) const {
        return m_warp.around(q, d);
    }

    PovWarp m_warp;
    Wave m_wave;

  private:
    const char* m_name;
};

/// A PovWarpedPattern's schema: its own parameters, then the turbulence, noise_generator when
/// the pattern reads Noise, and the wave step.
ParamSchema pov_warped_schema(std::vector<ParamSpec> own, bool noise_generator);

}  // namespace specula
