// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `area` (light): a rectangular distributed light with N1 x N2 samples and soft
 * shadows.
 *
 * | parameter | type    | default   | range     | doc                                    |
 * |-----------|---------|-----------|-----------|----------------------------------------|
 * | position  | vector  | [0, 0, 0] |           | centre of the rectangle                |
 * | axis1     | vector  | [1, 0, 0] | non-zero  | first side, full length                |
 * | axis2     | vector  | [0, 0, 1] | non-zero  | second side, full length               |
 * | samples1  | integer | 4         | [1, 64]   | samples along axis1                    |
 * | samples2  | integer | 4         | [1, 64]   | samples along axis2                    |
 * | jitter    | bool    | false     |           | move each sample randomly within its cell |
 * | seed      | integer | 0         | >= 0      | jitter seed: the same seed, the same image |
 * | color, shadows, fade_distance, fade_power, atten_a0..a2 | | | | as `point`     |
 *
 * Sample (u, v) sits at position + axis1 (u/(N1-1) - 1/2) + axis2 (v/(N2-1) - 1/2), ends
 * included (an axis with one sample uses the centre). As in POV-Ray, only the shadow factor
 * is sampled: direction, distance and attenuation come from the centre, and the samples are
 * weighted by POV-Ray's recursive halving (materials/model/area_weights.h), so without jitter both
 * renderers average exactly the same shadow rays. POV-Ray: `area_light axis1, axis2, N1, N2`
 * (full subdivision, its default). POV-Ray's jitter comes from an unseeded per-thread
 * sequence, so a jittered light agrees with it only statistically.
 */
#include <bit>
#include <cstdint>

#include <glm/geometric.hpp>

#include "materials/model/area_weights.h"
#include "materials/model/builtin.h"
#include "materials/model/hash.h"
#include "materials/model/positional_light.h"

namespace specula {
namespace {

class AreaLight final : public LightOf<AreaLight> {
  public:
    explicit AreaLight(const ParamSet& p)
        : m_light(p),
          m_a1(p.vec("axis1")),
          m_a2(p.vec("axis2")),
          m_n1(int(p.number("samples1"))),
          m_n2(int(p.number("samples2"))),
          m_jitter(p.flag("jitter")),
          m_seed(std::uint32_t(p.number("seed"))),
          m_w1(area_light_weights(m_n1)),
          m_w2(area_light_weights(m_n2)) {}

    template <class T>
    bool illuminate_at(const Vec3T<T>& P, BasicLightSample<T>& out) const {
        // Direction, distance and attenuation from the centre, as POV-Ray's.
        if (!m_light.toward(P, out)) return false;
        m_light.shine(out);
        return true;
    }
    bool casts_shadows() const override { return m_light.shadows; }
    int shadow_ray_count() const override { return m_n1 * m_n2; }
    int shadow_ray_row() const override { return m_n1; }
    double shadow_ray_weight(int k) const override { return m_w1[k % m_n1] * m_w2[k / m_n1]; }
    int shadow_ray_hull(glm::vec3* corners) const override {
        // The samples' extent along each axis: half of it, and half a cell more when jitter
        // may move a sample up to half a cell out.
        const auto half = [this](int n) {
            return n > 1 ? 0.5 + (m_jitter ? 0.5 / double(n - 1) : 0.0) : 0.0;
        };
        const glm::dvec3 c = m_light.position.at<double>();
        const glm::dvec3 a = m_a1.at<double>() * half(m_n1), b = m_a2.at<double>() * half(m_n2);
        corners[0] = glm::vec3(c - a - b);
        corners[1] = glm::vec3(c + a - b);
        corners[2] = glm::vec3(c + a + b);
        corners[3] = glm::vec3(c - a + b);
        return 4;
    }
    ShadowRay shadow_ray(const glm::vec3& P, const LightSample& ls, int k) const override {
        return shadow_ray_at(P, ls, k);
    }
    ShadowRayD shadow_ray(const glm::dvec3& P, const LightSampleD& ls, int k) const override {
        return shadow_ray_at(P, ls, k);
    }

    template <class T>
    BasicShadowRay<T> shadow_ray_at(const Vec3T<T>& P, const BasicLightSample<T>&, int k) const {
        const int iu = k % m_n1, iv = k / m_n1;
        T u = T(iu), v = T(iv);
        if (m_jitter) {
            // Keyed on the point (as float, so both precisions jitter alike) and the sample,
            // so the pattern is fixed for a given seed.
            std::uint32_t h = m_seed * 0x9e3779b9U + std::uint32_t(k);
            for (T c : {P.x, P.y, P.z})
                h = hash32(h ^ std::bit_cast<std::uint32_t>(float(c)));
            u += T(h & 0xFFFF) / T(65536) - T(0.5);
            v += T(hash32(h) & 0xFFFF) / T(65536) - T(0.5);
        }
        const T su = m_n1 > 1 ? u / T(m_n1 - 1) - T(0.5) : T(0);
        const T sv = m_n2 > 1 ? v / T(m_n2 - 1) - T(0.5) : T(0);
        const Vec3T<T> s = m_light.position.at<T>() + su * m_a1.at<T>() + sv * m_a2.at<T>();
        const Vec3T<T> d = s - P;
        const T dist = robust_length(d);
        return {d / dist, dist, T(shadow_ray_weight(k))};
    }

  private:
    PositionalLight m_light;
    BothVec3 m_a1, m_a2;
    int m_n1, m_n2;
    bool m_jitter;
    std::uint32_t m_seed;
    std::vector<double> m_w1, m_w2;
};

const PluginInfo& info() {
    static const PluginInfo i = light_info(
        {.name = "area",
         .summary = "Rectangular area light with N1 x N2 shadow samples (soft shadows)",
         .doc = "POV-Ray `area_light axis1, axis2, N1, N2` with its recursive sample weights.",
         .schema =
             ParamSchema{
                 point("position", {0, 0, 0}, "centre of the light, scene units"),
                 vector("axis1", {1, 0, 0}, "first side of the rectangle, full length", true),
                 vector("axis2", {0, 0, 1}, "second side of the rectangle, full length", true),
                 integer("samples1", 4, 1, 64, "samples along axis1"),
                 integer("samples2", 4, 1, 64, "samples along axis2"),
                 flag("jitter", false, "jitter each sample within its cell (fixed by seed)"),
                 integer("seed", 0, 0, 4294967295.0, "jitter seed")}
                 .with(positional_light_params()),
         .check = check_attenuation});
    return i;
}

}  // namespace
SPECULA_PLUGIN(area_light, LightPlugin, AreaLight, info)
}  // namespace specula
