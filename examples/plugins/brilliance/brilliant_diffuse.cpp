// SPDX-License-Identifier: Apache-2.0
/**
 * External plugin `brilliant_diffuse` (term), built as a shared library to show how plugins
 * come from outside: put the .so on SPECULA_PLUGIN_PATH and scenes can use the term.
 *
 *   I = kd * Il * C * min(N.L, 1)^brilliance where N.L > 0, else 0
 *
 * | parameter  | type   | default | range | doc                                      |
 * |------------|--------|---------|-------|------------------------------------------|
 * | kd         | number | 0.6     | [0, 1e3] | diffuse coefficient                   |
 * | brilliance | number | 1       | [0, 1e3] | exponent on N.L; 1 is Lambert         |
 *
 * POV-Ray: `diffuse kd brilliance b`, the same formula (docs/povray-semantics.md 2.2). The template
 * is the file brilliant_diffuse.pov beside this one, embedded into the library at build time.
 */
#include <algorithm>
#include <cmath>
#include <memory>

#include <glm/geometric.hpp>

#include "materials/model/plugin_api.h"
#include "materials/params/plugin_helpers.h"
#include "translator/pov_impl.h"

namespace {

using namespace specula;

// Written once over the precision: TermOf instantiates it for the float renderer and the
// double reference (materials/model/shading.h).
class BrilliantDiffuse final : public TermOf<BrilliantDiffuse> {
  public:
    // Inputs, not constants: either may follow a pattern, read at each shaded point.
    explicit BrilliantDiffuse(const ParamSet& p)
        : m_kd(p.input("kd")), m_b(p.input("brilliance")) {}
    template <class SP, class T = typename SP::Scalar>
    Vec3T<T> direct_at(const SP& sp, const BasicLightSample<T>& ls) const {
        // N.L of unit vectors may round past 1, which a large brilliance would amplify.
        const T nl = std::min(glm::dot(sp.N, ls.L), T(1));
        return nl > T(0)
                   ? (sp.input(m_kd) * sp.opacity * std::pow(nl, sp.input(m_b))) * sp.base * ls.Il
                   : Vec3T<T>(T(0));
    }

  private:
    NumberInput m_kd, m_b;
};

class BrilliantDiffusePlugin final : public TermPlugin {
  public:
    const PluginInfo& info() const override {
        static const PluginInfo i{
            .kind = PluginKind::Term,
            .name = "brilliant_diffuse",
            .summary = "Diffuse with a brilliance exponent: kd * Il * C * max(N.L, 0)^brilliance",
            .doc = "External example plugin; POV-Ray `diffuse kd brilliance b`.",
            // Bounded as the built-in coefficients are: the property tests found that an
            // unbounded kd or brilliance overflows float (and double) in the product.
            .schema = {number("kd", 0.6, 0.0, kMaxCoefficient, "diffuse coefficient"),
                       nonlinear(number("brilliance", 1.0, 0.0, kMaxCoefficient,
                                        "exponent on N.L; 1 is Lambert"))},
            .needs = Need::DirectLight};
        return i;
    }
    std::unique_ptr<ShadingTerm> create(const ParamSet& p) const override {
        return std::make_unique<BrilliantDiffuse>(p);
    }
};

}  // namespace

namespace specula {
const std::map<std::string, std::string>& brilliance_templates();  // generated
}

SPECULA_PLUGIN_LIBRARY()

void specula_plugin_register(specula::Registry* registry) {
    using namespace specula;
    registry->add(std::make_shared<BrilliantDiffusePlugin>());
    registry->add_target_impl(
        kPovrayTarget, PluginKind::Term, "brilliant_diffuse",
        std::make_shared<PovImpl>("brilliant_diffuse.pov",
                                  brilliance_templates().at("brilliant_diffuse.pov")));
}
