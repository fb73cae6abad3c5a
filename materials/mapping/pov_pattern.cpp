// SPDX-License-Identifier: Apache-2.0
#include "materials/mapping/pov_pattern.h"

#include <exception>

#include "imaging/error.h"

namespace specula {

std::vector<ParamSpec> noise_choice_params() {
    return {choice("noise", "specula", {"specula", "povray"},
                   "Specula's own noise, or POV-Ray's (measured from the installed POV-Ray)"),
            noise_generator_param()};
}

ParamSpec noise_generator_param() {
    return integer("noise_generator", 2, 1, 3,
                   "POV-Ray's noise: 1 the original, 2 range-corrected, 3 Perlin's improved");
}

PatternNoise PatternNoise::from(const ParamSet& p) {
    PatternNoise n;
    n.povray = !p.has("noise") || p.str("noise") == "povray";
    // A pattern that reads DNoise alone (the turbulence warp) has no generator to choose.
    if (p.has("noise_generator")) n.generator = int(p.number("noise_generator"));
    return n;
}

const PovNoise& require_pov_noise(PovNoiseSource* source, const std::string& what) {
    if (!source)
        throw InputError(what +
                         ", and this render was given no source of it (RenderOptions::"
                         "pov_noise; `specula render` measures it from POV-Ray)");
    try {
        return source->pov_noise();
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        throw ToolError(what + ": " + e.what());
    }
}

void PatternNoise::prepare(const PatternContext& ctx, const std::string& pattern) {
    if (povray)
        pov = &require_pov_noise(ctx.pov_noise,
                                 ctx.where + ": pattern '" + pattern + "' reads POV-Ray's noise");
}

PatternTurbulence PatternTurbulence::from(const ParamSet& p) {
    PatternTurbulence t;
    t.amount = p.vec("turbulence");
    t.specula = Turbulence::from(p);
    t.pov = {t.specula.octaves, t.specula.omega, t.specula.lambda};
    return t;
}

PovWarp::PovWarp(const ParamSet& p, bool reads_noise)
    : m_noise(PatternNoise::from(p)), m_turb(PatternTurbulence::from(p)) {
    m_noise.povray = reads_noise || m_turb.any();  // no noise read otherwise
}

PovWarpedPattern::PovWarpedPattern(const ParamSet& p, const char* name, bool reads_noise)
    : m_warp(p, reads_noise), m_wave(p, Wave::Held::PovBuiltin), m_name(name) {}

void PovWarpedPattern::prepare(const PatternContext& ctx) {
    m_warp.prepare(ctx, m_name);
}

ParamSchema pov_warped_schema(std::vector<ParamSpec> own, bool noise_generator) {
    ParamSchema s = ParamSchema(std::move(own)).with(Turbulence::params());
    if (noise_generator) s = s.with({noise_generator_param()});
    return s.with(wave_params());
}

}  // namespace specula
