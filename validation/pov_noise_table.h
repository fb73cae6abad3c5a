// SPDX-License-Identifier: Apache-2.0
// POV-Ray's noise table, measured from the installed POV-Ray: its 267 constants are literal data
// in POV-Ray's source, which Specula does not carry, so they are read back from noise values
// POV-Ray prints for chosen lattice points and cached outside the source tree
// (docs/povray-semantics.md 11.3).
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "materials/mapping/pov_noise.h"
#include "validation/povray_runner.h"

namespace specula {

/// A point as the three arguments of an SDL function call, "x, y, z", each the shortest
/// decimal that reads back as the same double.
std::string sdl_arguments(const glm::dvec3& p);

/// What POV-Ray prints for `expressions` (SDL float expressions, e.g. "f_noise_generator(0, 1,
/// 2, 1)", with functions.inc included), each with 20 decimals, in one parse in `workdir`.
/// Throws ToolError naming POV-Ray's failure, or a line it did not print.
std::vector<double> povray_values(const PovrayRunner& pov, const std::vector<std::string>& prelude,
                                  const std::vector<std::string>& expressions,
                                  const std::string& workdir);

/// An SDL function of the point that gives component c of DTurbulence(p) with these settings
/// (octaves 1: DNoise) scaled by `scale`, read back by dnoise_from(); a gradient pattern
/// displaced by a turbulence warp, whose value is frac(p_c + scale D_c).
std::string dturbulence_function(const std::string& name, int c, double scale,
                                 const PovTurbulence& t);
/// D_c from such a function's value w at p: the wrap undone, |scale D_c| < 1/2 assumed.
double dnoise_from(double w, double p_c, double scale);

/// Measures the table from POV-Ray (one parse, a few thousand values). Every constant is read
/// at least once, every value POV-Ray printed is reproduced by PovNoise to 1e-12 afterwards,
/// or ToolError says what did not hold.
PovNoiseTable measure_pov_noise_table(const PovrayRunner& pov, const std::string& workdir);

/// The table for this POV-Ray: read from the cache, or measured and written there. The cache
/// is $SPECULA_CACHE_DIR, else $XDG_CACHE_HOME/specula, else $HOME/.cache/specula; its file
/// names POV-Ray's version, and a file for another version is measured anew.
PovNoiseTable pov_noise_table(const PovrayRunner& pov);

/// The cache directory above ("" when none of the variables is set).
std::string specula_cache_dir();
/// POV-Ray's version number from its `--version` line, in characters safe in a file name.
std::string pov_version_tag(const std::string& version);
/// The cache file's name for POV-Ray version `version` (its `--version` line): the version
/// number is part of it, so that each installed POV-Ray has its own table.
std::string pov_noise_cache_name(const std::string& version);

/// A render's POV-Ray noise from this POV-Ray's table (pov_noise_table), fetched on the first
/// request only, so that a scene without POV-Ray's noise never runs POV-Ray. Thread-safe: the
/// cases of a validation share one.
class PovrayNoiseSource final : public PovNoiseSource {
  public:
    explicit PovrayNoiseSource(PovrayOptions opts = {});
    ~PovrayNoiseSource() override;
    const PovNoise& pov_noise() override;

  private:
    PovrayOptions m_opts;
    std::mutex m_mutex;
    std::unique_ptr<PovNoise> m_noise;
};

}  // namespace specula
