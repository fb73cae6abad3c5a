// SPDX-License-Identifier: Apache-2.0
// Seeded random shading configurations drawn from a plugin's own schema: every parameter over
// its accepted range, with its edges (the range's ends, 0, 1, the smallest accepted magnitude)
// drawn often. Each configuration has its own seed, derived from the run's seed, the plugin
// and its index, so a failure names the one seed that rebuilds it (SPECULA_PROPERTY_SEED sets
// the run's seed; SPECULA_PROPERTY_SCALE multiplies the counts).
#pragma once

#include <cstdint>
#include <map>
#include <random>
#include <string>

#include <glm/vec3.hpp>

#include "materials/model/plugin.h"
#include "materials/params/params.h"

namespace specula::props {

class Rng {
  public:
    explicit Rng(std::uint64_t seed) : m_g(seed) {}
    double uniform(double lo = 0, double hi = 1) {
        return std::uniform_real_distribution<double>(lo, hi)(m_g);
    }
    int below(int n) { return int(m_g() % std::uint64_t(n)); }
    bool chance(double p) { return uniform() < p; }
    /// 10^u with u uniform in [lg lo, lg hi]: every magnitude between lo and hi alike.
    double log_uniform(double lo, double hi);
    template <class T, std::size_t N>
    const T& pick(const T (&a)[N]) {
        return a[below(int(N))];
    }

  private:
    std::mt19937_64 m_g;
};

/// The run's seed: SPECULA_PROPERTY_SEED, else a fixed one (CI runs the same configurations).
std::uint64_t run_seed();
/// `n` times SPECULA_PROPERTY_SCALE (default 1).
long scaled(long n);
/// The seed of configuration `index` of `plugin` in this run.
std::uint64_t case_seed(std::uint64_t run, const std::string& plugin, long index);

/// A value for `s` within what the loader accepts (materials/params/params.h: |x| <= 1e15, non-zero
/// magnitudes >= 1e-15, colours <= 1e6), rounded to float so that both precisions start from
/// the same numbers. Edges come about a third of the time.
ParamValue random_value(const ParamSpec& s, Rng& r);

/// Parameters for every entry of `info`'s schema, drawn until validate_params and the plugin's
/// own check accept them. `given` receives the drawn values, for the failure message.
ParamSet random_params(const PluginInfo& info, Rng& r, std::map<std::string, ParamValue>& given);

/// The float rounding of v, and the same float numbers in double. Through memory: GCC 12-13
/// at -O3 was seen to forward the unrounded double of a dvec3 -> vec3 -> dvec3 round trip
/// (tests/precision showed L differing by 3e-3 for points 1e-5 from a light), which would
/// make the two precisions start from different numbers.
inline float narrow(double x) {
    volatile float f = float(x);
    return f;
}
inline glm::vec3 narrow(const glm::dvec3& v) {
    volatile float x = float(v.x), y = float(v.y), z = float(v.z);
    return {x, y, z};
}
inline glm::dvec3 widen(const glm::vec3& v) {
    volatile float x = v.x, y = v.y, z = v.z;
    return {double(x), double(y), double(z)};
}

/// A float unit vector, uniform on the sphere.
glm::vec3 random_unit(Rng& r);
/// A float unit vector whose cosine with unit `n` is `c` (exactly as far as float allows).
glm::vec3 with_cosine(const glm::vec3& n, double c, Rng& r);
/// A cosine for N.L or N.V: often one of the edges 0, +-1e-8, +-1e-10, +-1, else uniform.
double random_cosine(Rng& r);

/// "kd=0.6 ns=1e+06 ..." for a failure message.
std::string describe(const std::map<std::string, ParamValue>& given);
std::string describe(const glm::dvec3& v);

/// The record of a parameter set in double, for the reference: the same values as its float
/// record (they were drawn representable in float).
std::vector<double> record_d(const ParamSet& p);

}  // namespace specula::props
