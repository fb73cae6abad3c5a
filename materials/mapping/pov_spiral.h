// SPDX-License-Identifier: Apache-2.0
// POV-Ray's two spiral patterns, spiral1 and spiral2 (docs/povray-semantics.md 11.5): what they
// share, the winding round the z axis with its arms and POV-Ray's turbulence added inside.
#pragma once

#include <cmath>

#include "materials/mapping/pov_pattern.h"

namespace specula {

/// A spiral of `arms` arms round the z axis, read at the warped point p in POV-Ray's axes:
/// with r the distance from the axis and phi the angle round it (0 towards -y, pi/2 towards
/// +x, pi towards +y), F::value(w, r) shapes the winding w = p_z + r + arms phi / (2 pi) + t,
/// t being the x amount of the turbulence times POV-Ray's Turbulence(p). F also has the
/// pattern's name (F::name).
template <class F>
class PovSpiralPattern final : public Pattern {
  public:
    /// The parameters it reads: the arms, the turbulence's, the noise generator and the wave's
    /// (the triangle wave by default, as in POV-Ray).
    static ParamSchema schema() {
        return ParamSchema{integer("arms", 1, -1000, 1000,
                                   "arms of the spiral, POV-Ray's count after the keyword "
                                   "(negative: turning the other way)")}
            .with(Turbulence::params())
            .with({noise_generator_param()})
            .with(wave_params("triangle"));
    }

    explicit PovSpiralPattern(const ParamSet& p)
        : m_arms(p.number("arms")),
          m_warp(p, p.vec("turbulence").x != 0),
          m_wave(p, Wave::Held::PovBuiltin) {}
    void prepare(const PatternContext& ctx) override { m_warp.prepare(ctx, F::name); }
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override {
        return at(m_warp(q));
    }
    double value_around(const glm::dvec3& q, const glm::dvec3& d,
                        const SurfaceInteraction&) const override {
        return at(m_warp.around(q, d));
    }

  private:
    // The value at p, the warped point in POV-Ray's axes; its own turbulence is read there.
    double at(const glm::dvec3& p) const {
        const double turb = m_warp.amount().x != 0 ? m_warp.amount().x * m_warp.turbulence(p) : 0;
        const double r = std::sqrt(p.x * p.x + p.y * p.y);
        // The angle from asin, as POV-Ray's spirals take it, so the rounding is theirs.
        double phi = 0;
        if (r != 0)
            phi = p.x < 0 ? 3 * (M_PI / 2) - std::asin(p.y / r) : M_PI / 2 + std::asin(p.y / r);
        return m_wave(F::value(p.z + r + m_arms * phi / (2 * M_PI) + turb, r));
    }

    double m_arms;
    PovWarp m_warp;
    Wave m_wave;
};

}  // namespace specula
