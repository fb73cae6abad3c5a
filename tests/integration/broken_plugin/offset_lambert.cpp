// SPDX-License-Identifier: Apache-2.0
// Term `offset_lambert`: Lambert with a wrong offset, kd * (N.L - 0.5) * Il * C, negative for
// every light below 60 degrees of elevation. `specula check-plugin offset_lambert` must report
// it ("non-negative", with the seed); nothing else uses it.
#include <memory>

#include <glm/geometric.hpp>

#include "materials/model/plugin_api.h"
#include "materials/params/plugin_helpers.h"

namespace {

using namespace specula;

class OffsetLambert final : public TermOf<OffsetLambert> {
  public:
    explicit OffsetLambert(const ParamSet& p) : m_kd(p.input("kd")) {}
    template <class SP, class T = typename SP::Scalar>
    Vec3T<T> direct_at(const SP& sp, const BasicLightSample<T>& ls) const {
        return (sp.input(m_kd) * (glm::dot(sp.N, ls.L) - T(0.5))) * sp.base * ls.Il;
    }

  private:
    NumberInput m_kd;
};

class OffsetLambertPlugin final : public TermPlugin {
  public:
    const PluginInfo& info() const override {
        static const PluginInfo i{.kind = PluginKind::Term,
                                  .name = "offset_lambert",
                                  .summary = "A wrong Lambert, for the checks to catch",
                                  .doc = "Test plugin.",
                                  .schema = {number("kd", 0.6, 0.0, 1.0, "diffuse coefficient")},
                                  .needs = Need::DirectLight};
        return i;
    }
    std::unique_ptr<ShadingTerm> create(const ParamSet& p) const override {
        return std::make_unique<OffsetLambert>(p);
    }
};

}  // namespace

SPECULA_PLUGIN_LIBRARY()

void specula_plugin_register(specula::Registry* registry) {
    registry->add(std::make_shared<OffsetLambertPlugin>());
}
