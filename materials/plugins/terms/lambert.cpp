// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `lambert` (term): diffuse reflection, Lambert's, with POV-Ray's brilliance, albedo,
 * backside illumination and crand.
 *
 *   in front (N.L > 1e-10):  I = (kd' * opacity * min(N.L, 1)^brilliance - crand * u) * C * Il
 *   behind:                  I = (kd_back' * opacity * min(|N.L|, 1)^brilliance - crand * u) * C * Il
 *   kd' = kd * (brilliance + 1) / 2 with albedo, else kd (kd_back' likewise)
 *
 * | parameter  | type   | default | range    | doc                                          |
 * |------------|--------|---------|----------|----------------------------------------------|
 * | kd         | number | 0.6     | [0, 1e3] | diffuse coefficient                          |
 * | brilliance | number | 1       | [0, 1e3] | exponent on N.L; 1 is Lambert's law          |
 * | albedo     | bool   | false   |          | kd and kd_back are albedos (scaled as above) |
 * | kd_back    | number | 0       | [0, 1e3] | diffuse coefficient for lights behind        |
 * | crand      | number | 0       | [0, 1]   | random darkening per light and point         |
 *
 * POV-Ray: `diffuse [albedo] kd, kd_back brilliance b crand c`, the same arithmetic
 * (docs/povray-semantics.md 2.2): a brilliance above 1 narrows the lit area towards the light,
 * as on metal, below 1 widens it. No 1/pi: this is the classic model, not a radiometric BRDF.
 * On a transparent surface the coefficient is scaled by the opacity 1 - filter - transmit, the
 * darkening is not, as in POV-Ray. `albedo` is POV-Ray's parse-time rescaling, which makes 1
 * scatter all the light a surface of that brilliance receives. A light behind the surface
 * (from the viewer's side) lights it only through kd_back, and gives no highlight: POV-Ray's
 * backside illumination, for thin translucent sheets such as paper or leaves.
 *
 * crand subtracts crand * u from the lit intensity for each light that reaches the point, u
 * uniform in [0, 1): POV-Ray's grain. POV-Ray draws u from an unseeded sequence; here it is a
 * hash of the point and the light's number, so that a render repeats and the float and double
 * paths draw the same u. The result may then be negative, as in POV-Ray.
 *
 * With brilliance 1, no albedo, no kd_back and no crand (all unbound), the term is the plain
 * cosine, so the common case costs no power and no branch.
 */
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>

#include <glm/geometric.hpp>

#include "materials/model/builtin.h"
#include "materials/model/hash.h"

namespace specula {
namespace {

// A uniform number in [0, 1) fixed by the point and the light's number. P is a float point in
// both precisions (the double reference widens the float hit), so both draw the same number;
// 24 bits, exact in float.
template <class T>
T crand_draw(const Vec3T<T>& P, std::uint32_t light) {
    std::uint32_t h = hash32(light * 0x9e3779b9u + 0x7f4a7c15u);
    for (int k = 0; k < 3; ++k)
        h = hash32(h ^ std::bit_cast<std::uint32_t>(float(P[k])));
    return T(h >> 8) * T(0x1p-24);
}

// The three forms of the term: the plain cosine; with brilliance; with every keyword.
enum class Form { Plain, Brilliance, Full };

template <Form kForm>
class LambertTerm final : public TermOf<LambertTerm<kForm>> {
  public:
    explicit LambertTerm(const ParamSet& p)
        : m_kd(p.input("kd")),
          m_brilliance(p.input("brilliance")),
          m_kd_back(p.input("kd_back")),
          m_crand(p.input("crand")),
          m_albedo(p.flag("albedo")),
          m_back(!is_zero(p, "kd_back")) {}
    bool lit_from_behind() const override { return kForm == Form::Full && m_back; }

    template <class SP, class T = typename SP::Scalar>
    Vec3T<T> direct_at(const SP& sp, const BasicLightSample<T>& ls) const {
        const T nl = glm::dot(sp.N, ls.L);
        if constexpr (kForm == Form::Full) {
            return lit(sp, ls, sp.input(m_kd), nl);
        } else {
            if (!(nl > T(0))) return Vec3T<T>(T(0));
            T cosine = nl;
            // Clamped to 1: rounding can push a unit dot just above it, and a high power of
            // it then exceeds the light.
            if constexpr (kForm == Form::Brilliance)
                cosine = std::pow(std::min(nl, T(1)), sp.input(m_brilliance));
            return (sp.input(m_kd) * sp.opacity * cosine) * sp.base * ls.Il;
        }
    }
    template <class SP, class T = typename SP::Scalar>
    Vec3T<T> behind_at(const SP& sp, const BasicLightSample<T>& ls) const {
        return lit(sp, ls, sp.input(m_kd_back), -glm::dot(sp.N, ls.L));
    }

  private:
    // POV-Ray's diffuse for one light with coefficient kd at cosine c = |N.L|: nothing unless
    // kd > 0, then the power, the albedo scale, the opacity and the grain.
    template <class SP, class T = typename SP::Scalar>
    Vec3T<T> lit(const SP& sp, const BasicLightSample<T>& ls, T kd, T c) const {
        if (!(kd > T(0))) return Vec3T<T>(T(0));
        const T b = sp.input(m_brilliance);
        const T cosine = std::clamp(c, T(0), T(1));
        T intensity = (b == T(1) ? cosine : std::pow(cosine, b)) * kd * sp.opacity;
        if (m_albedo) intensity *= (b + T(1)) / T(2);
        const T grain = sp.input(m_crand);
        if (grain > T(0)) intensity -= grain * crand_draw(sp.P, ls.light);
        return intensity * sp.base * ls.Il;
    }

    NumberInput m_kd, m_brilliance, m_kd_back, m_crand;
    bool m_albedo, m_back;
};

struct Lambert {
    static std::unique_ptr<ShadingTerm> create(const ParamSet& p) {
        if (p.flag("albedo") || !is_zero(p, "kd_back") || !is_zero(p, "crand"))
            return std::make_unique<LambertTerm<Form::Full>>(p);
        if (is_constant(p, "brilliance", 1.0)) return std::make_unique<LambertTerm<Form::Plain>>(p);
        return std::make_unique<LambertTerm<Form::Brilliance>>(p);
    }
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Term,
        .name = "lambert",
        .summary = "Lambert diffuse: kd * Il * C * max(N.L, 0)^brilliance",
        .doc =
            "POV-Ray finish `diffuse [albedo] kd, kd_back brilliance b crand c` (identical "
            "formula; crand's draw is a hash, not POV-Ray's unseeded sequence).",
        .schema = {number("kd", 0.6, 0.0, kMaxCoefficient, "diffuse coefficient"),
                   nonlinear(number("brilliance", 1.0, 0.0, kMaxCoefficient,
                                    "exponent on N.L; 1 is Lambert's law")),
                   flag("albedo", false,
                        "kd and kd_back are albedos, scaled by (brilliance + 1) / 2"),
                   number("kd_back", 0.0, 0.0, kMaxCoefficient,
                          "diffuse coefficient for lights behind the surface"),
                   // Linear: for one draw u the lit colour is linear in crand.
                   number("crand", 0.0, 0.0, 1.0,
                          "random darkening per light and point (POV-Ray's grain)")},
        .needs = Need::DirectLight,
        .needs_of = [](const ParamSet& p) {
            return is_zero(p, "kd") && is_zero(p, "kd_back") ? Need::None : Need::DirectLight;
        }};
    return i;
}

}  // namespace
SPECULA_PLUGIN(lambert, TermPlugin, Lambert, info)
}  // namespace specula
