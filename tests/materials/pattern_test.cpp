// SPDX-License-Identifier: Apache-2.0
// The built-in patterns against POV-Ray's formulas (docs/povray-semantics.md 11.5-11.7 and the
// renders of its Appendix A): checker's cells and nudges, gradient's fmod and the 1.00001 modulus,
// the waves, and the map lookup.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "materials/mapping/pattern.h"
#include "materials/mapping/wave.h"
#include "materials/model/registry.h"

namespace specula {
namespace {

std::unique_ptr<Pattern> make(const std::string& name,
                              const std::map<std::string, ParamValue>& given = {}) {
    const PatternPlugin* p = Registry::global().find<PatternPlugin>(name);
    if (!p) throw std::logic_error("no pattern " + name);
    return p->create(validate_params(p->info().schema, given, "test: "));
}

double at(const Pattern& p, const glm::dvec3& q) {
    return p.value(q, SurfaceInteraction{});
}

TEST(Checker, AlternatesUnitCubesWithPovRaysNudge) {
    const auto c = make("checker");
    EXPECT_EQ(at(*c, {0.5, 0.5, -0.5}), 0);  // POV-Ray z = 0.5: cell (0, 0, 0)
    EXPECT_EQ(at(*c, {1.5, 0.5, -0.5}), 1);
    EXPECT_EQ(at(*c, {1.5, 1.5, -0.5}), 0);
    EXPECT_EQ(at(*c, {-0.5, 0.5, -0.5}), 1);
    // Exactly on a wall the 1e-10 nudge picks the cell on the positive side (POV-Ray's z).
    EXPECT_EQ(at(*c, {1, 0.5, -0.5}), 1);
    EXPECT_EQ(at(*c, {1 - 1e-9, 0.5, -0.5}), 0);
    // In Specula's z the mirror flips the side: the wall z = 0 is POV-Ray's z = 0.
    EXPECT_EQ(at(*c, {0.5, 0.5, 0.0}), 0);
    EXPECT_EQ(at(*c, {0.5, 0.5, 1e-9}), 1);
}

TEST(Gradient, ReproducesPovRaysValuesAtExactPoints) {
    // POV-Ray 3.7.0.10, gradient y with the default frequency (the grad render,
    // docs/povray-semantics.md Appendix A).
    const auto g = make("gradient", {{"direction", glm::dvec3(0, 2, 0)}});
    const std::pair<double, double> table[] = {{2.0, 0}, {1.75, 0.75},  {1.0, 1.0},
                                               {0.0, 0}, {-0.25, 0.75}, {-1.0, 0}};
    for (const auto& [y, v] : table)
        EXPECT_NEAR(at(*g, {0, y, 0}), v, 1e-12) << "y = " << y;
}

TEST(Gradient, FrequencyStepUsesTheModulus1Point00001) {
    const auto g = make("gradient", {{"direction", glm::dvec3(1, 0, 0)}, {"frequency", 2.0}});
    EXPECT_NEAR(at(*g, {0.75, 0, 0}), std::fmod(1.5, 1.00001), 1e-15);  // 0.49999, not 0.5
    EXPECT_NEAR(at(*g, {0.5, 0, 0}), 1.0, 1e-15);
    EXPECT_NEAR(at(*g, {1.0, 0, 0}), std::fmod(2.0, 1.00001), 1e-15);  // 0.99999
    EXPECT_NEAR(at(*g, {-0.25, 0, 0}), 0.5, 1e-15);
}

TEST(Wave, ShapesMatchTheirFormulas) {
    const auto wave = [&](const char* w) {
        ParamSchema s(wave_params());
        return Wave(validate_params(s, {{"wave", std::string(w)}}, "test: "));
    };
    EXPECT_DOUBLE_EQ(wave("ramp")(0.3), 0.3);
    EXPECT_DOUBLE_EQ(wave("triangle")(0.3), 0.6);
    EXPECT_DOUBLE_EQ(wave("triangle")(0.8), 2 * (1 - 0.8));
    EXPECT_NEAR(wave("sine")(0.25), 1.0, 1e-15);
    EXPECT_NEAR(wave("scallop")(0.5), 1.0, 1e-15);
    EXPECT_DOUBLE_EQ(wave("cubic")(0.5), 0.5);
}

TEST(Lookup, BlendMapsFollowSearchBlendMap) {
    const std::vector<MapEntry> map = {
        {0.2, {1, 0, 0}}, {0.6, {0, 1, 0}}, {0.6, {0, 0, 1}}, {0.9, {1, 1, 1}}};
    EXPECT_EQ(lookup(map, MapStyle::Blend, 0.1), glm::dvec3(1, 0, 0));   // below the first
    EXPECT_EQ(lookup(map, MapStyle::Blend, 0.95), glm::dvec3(1, 1, 1));  // above the last
    EXPECT_EQ(lookup(map, MapStyle::Blend, 0.6), glm::dvec3(0, 1, 0));   // the first at 0.6
    const glm::dvec3 mid = lookup(map, MapStyle::Blend, 0.3);
    EXPECT_NEAR(mid.x, 0.75, 1e-15);
    EXPECT_NEAR(mid.y, 0.25, 1e-15);
}

TEST(Lookup, MapsWhoseValuesStepBackFollowPovRaysOrderOfTests) {
    // The last entry is tested first, then the first, then the walk from the front.
    const std::vector<MapEntry> map = {{0.9, {1, 0, 0}}, {0.2, {0, 1, 0}}, {0.5, {0, 0, 1}}};
    EXPECT_EQ(lookup(map, MapStyle::Blend, 0.7), glm::dvec3(0, 0, 1));   // >= the last
    EXPECT_EQ(lookup(map, MapStyle::Blend, 0.95), glm::dvec3(0, 0, 1));  // >= the last
    EXPECT_EQ(lookup(map, MapStyle::Blend, 0.3), glm::dvec3(1, 0, 0));   // <= the first
    // Duplicated values only: at the value itself the last entry, as in POV-Ray.
    const std::vector<MapEntry> same = {{0.5, {1, 0, 0}}, {0.5, {0, 1, 0}}};
    EXPECT_EQ(lookup(same, MapStyle::Blend, 0.5), glm::dvec3(0, 1, 0));
    EXPECT_EQ(lookup(same, MapStyle::Blend, 0.4), glm::dvec3(1, 0, 0));
}

TEST(Lookup, ListMapsPickByIndex) {
    const std::vector<MapEntry> map = {{0, {1, 0, 0}}, {1, {0, 1, 0}}};
    EXPECT_EQ(lookup(map, MapStyle::List, 0), glm::dvec3(1, 0, 0));
    EXPECT_EQ(lookup(map, MapStyle::List, 1), glm::dvec3(0, 1, 0));
    EXPECT_EQ(lookup(map, MapStyle::List, 7), glm::dvec3(0, 1, 0));
}

}  // namespace
}  // namespace specula
