// SPDX-License-Identifier: Apache-2.0
// What the pattern plugins share about noise: which noise a pattern reads (Specula's own,
// materials/mapping/noise.h, or POV-Ray's, materials/mapping/pov_noise.h), the generator of
// POV-Ray's, and POV-Ray's turbulence warp (docs/povray-semantics.md 11.1).
#pragma once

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
    glm::dvec3 point(const glm::dvec3& q) const {
        const glm::dvec3 p = pov_axes(q);
        return m_turb.any() ? pov_turbulence_warp(*m_noise.pov, p, m_turb) : p;
    }

    PatternNoise m_noise;
    PatternTurbulence m_turb;
    Wave m_wave;

  private:
    const char* m_name;
};

/// A PovWarpedPattern's schema: its own parameters, then the turbulence, noise_generator when
/// the pattern reads Noise, and the wave step.
ParamSchema pov_warped_schema(std::vector<ParamSpec> own, bool noise_generator);

}  // namespace specula
