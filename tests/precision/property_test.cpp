// SPDX-License-Identifier: Apache-2.0
// Property tests over seeded random configurations of every registered term, light and
// medium, driven by the registry and each plugin's schema (tests/precision/generate.h) and
// judged by its declaration (models.h): every result finite, non-negative, within the energy
// its model allows, within the declared distance of the double-precision reference, and
// continuous where the model is. A failure prints the seed that rebuilds its configuration;
// SPECULA_PROPERTY_ONLY=<plugin>:<seed> then runs that one configuration alone.
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <span>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "materials/model/local_model.h"
#include "materials/model/registry.h"
#include "plugincheck/cases.h"
#include "plugincheck/check.h"
#include "plugincheck/generate.h"
#include "plugincheck/measures.h"
#include "precision/models.h"

namespace specula::props {
namespace {

// SPECULA_PROPERTY_ONLY=<plugin>:<seed>: that one configuration, else every index of the run.
struct Only {
    std::string plugin;
    std::uint64_t seed = 0;
    bool set = false;
};
Only only() {
    Only o;
    if (const char* s = std::getenv("SPECULA_PROPERTY_ONLY")) {
        const std::string v(s);
        const auto colon = v.find(':');
        if (colon != std::string::npos) {
            o.plugin = v.substr(0, colon);
            o.seed = std::strtoull(v.c_str() + colon + 1, nullptr, 0);
            o.set = true;
        }
    }
    return o;
}

// Configurations that once failed, run first in every run: a failure becomes a regression
// test by adding its reproduce line here, with what it found.
struct Regression {
    const char* plugin;
    std::uint64_t seed;
};
constexpr Regression kRegressions[] = {
    // The Fresnel mirror at normal incidence with eta = 0.0011: W dips to 1/2 at Brewster's
    // angle, 6.7e-10 rad wide inside the critical angle; the continuity bound sampled six
    // cosines and allowed 0.0044 where the change can be 1/2 (models/shared.cpp fresnel_change).
    {"mirror", 13703485883367412823ull},
};

// Runs `body(seed)` for `n` configurations of `plugin` (or the one SPECULA_PROPERTY_ONLY names),
// after its regressions.
template <class F>
void for_cases(const std::string& plugin, long n, F body) {
    const Only o = only();
    if (o.set) {
        if (o.plugin == plugin) body(o.seed);
        return;
    }
    for (const Regression& r : kRegressions)
        if (plugin == r.plugin) body(r.seed);
    const std::uint64_t run = run_seed();
    for (long i = 0; i < n; ++i)
        body(case_seed(run, plugin, i));
}

// Collects the failures of one plugin: the first few in full, then a count.
class Verdict {
  public:
    explicit Verdict(std::string plugin) : m_plugin(std::move(plugin)) {}
    void fail(std::uint64_t seed, const std::string& what, const std::string& config) {
        if (++m_failures <= 5)
            ADD_FAILURE() << m_plugin << ": " << what << "\n  configuration: " << config
                          << "\n  reproduce: SPECULA_PROPERTY_ONLY=" << m_plugin << ":" << seed;
    }
    int failures() const { return m_failures; }

  private:
    std::string m_plugin;
    int m_failures = 0;
};

glm::dvec3 rotate(const glm::dvec3& v, const glm::dvec3& axis, double angle) {
    // Rodrigues' formula about the unit axis.
    return v * std::cos(angle) + glm::cross(axis, v) * std::sin(angle) +
           axis * glm::dot(axis, v) * (1 - std::cos(angle));
}

// The worst float-vs-double error seen per plugin, in eps x scale: what the docs report.
void report(const std::string& kind, const std::string& name, double worst, double worst_rel,
            double used, long n, const char* bound) {
    std::cout << "[precision] " << kind << " " << name << ": " << n
              << " configurations, max |float - double| = " << worst << " eps x scale, at most "
              << used << " of the declared bound (" << bound
              << "); max relative error where the result exceeds 1e-3 of its scale = " << worst_rel
              << '\n';
}

TEST(Properties, EveryRegisteredPluginIsDeclared) {
    const Registry& reg = Registry::global();
    for (const PluginInfo* i : reg.list(PluginKind::Term))
        EXPECT_TRUE(term_models().count(i->name))
            << "term " << i->name << ": declare its model in tests/precision/models/terms/";
    for (const PluginInfo* i : reg.list(PluginKind::Light))
        EXPECT_TRUE(light_models().count(i->name))
            << "light " << i->name << ": declare its model in tests/precision/models/lights/";
    for (const PluginInfo* i : reg.list(PluginKind::Effect))
        EXPECT_TRUE(fog_models().count(i->name))
            << "effect " << i->name << ": declare its model in tests/precision/models/effects/";
}

constexpr double kEps = FLT_EPSILON;
constexpr double kDelta = 1e-3;  // the perturbation of the continuity checks, radians

TEST(Properties, TermsAreFiniteBoundedAndCloseToTheReference) {
    const Registry& reg = Registry::global();
    const long n = scaled(100000);
    for (const PluginInfo* info : reg.list(PluginKind::Term)) {
        const auto model_it = term_models().find(info->name);
        if (model_it == term_models().end()) continue;  // EveryRegisteredPluginIsDeclared
        const TermModel& model = model_it->second;
        const TermPlugin* plugin = reg.find<TermPlugin>(info->name);
        Verdict verdict(info->name);
        double worst = 0, worst_rel = 0, used = 0;
        long count = 0;
        for_cases(info->name, n, [&](std::uint64_t seed) {
            Rng r(seed);
            TermCase c = make_term_case(*info, r);
            const auto term = plugin->create(c.params);
            ++count;
            // The renderer calls direct() only for lights in front and direct_behind() for
            // those behind a term lit from behind (local_model.h); both paths take the float
            // decision, so they are compared on the same thing.
            const char lit = light_case(*term, c.f.N, c.lf.L);
            const TermResult f = eval(*term, c.f, c.lf, c.Ia, lit);
            const TermResult d = eval(*term, c.d, c.ld, widen(c.Ia), lit);
            const glm::dvec3 zero(0);
            const glm::dvec3 ba = model.ambient ? model.ambient(c) : zero;
            const glm::dvec3 bd = model.direct && lit ? model.direct(c) : zero;
            // What the direct part may fall below zero by (crand's darkening).
            const glm::dvec3 below = model.below && lit ? model.below(c) : zero;
            const glm::dvec3 br = model.reflect ? model.reflect(c) : zero;
            const std::pair<const char*, std::pair<glm::dvec3, std::pair<glm::dvec3, glm::dvec3>>>
                hooks[] = {
                    {"ambient", {ba, {f.ambient, d.ambient}}},
                    {"direct", {bd + below, {f.direct + below, d.direct + below}}},
                    {"reflectivity", {br, {f.reflect, d.reflect}}},
                    {"transmission",
                     {glm::max(glm::dvec3(c.d.base), glm::dvec3(1)),
                      {f.transmission, d.transmission}}},
                    {"opacity", {glm::dvec3(1), {glm::dvec3(f.opacity), glm::dvec3(d.opacity)}}}};
            for (const auto& [hook, v] : hooks) {
                const auto& [bound, fd] = v;
                const auto& [got, ref] = fd;
                const double scale = max3(bound);
                std::string what;
                if (!finite(got) || !finite(ref))
                    what = "not finite";
                else if (min3(got) < 0)
                    what = "negative";
                else if (max3(got - bound * (1 + 1e-5)) > 1e-30)
                    what = "more than the model allows: " + describe(bound);
                else {
                    const double err = max_abs(got - ref);
                    const double tol = model.error_ulps(c) * kEps * scale + 1e-37;
                    if (scale > 1e-30) worst = std::max(worst, err / (kEps * scale));
                    used = std::max(used, err / tol);
                    if (max_abs(ref) > 1e-3 * scale && scale > 0)
                        worst_rel = std::max(worst_rel, err / max_abs(ref));
                    if (err > tol)
                        what = "float " + describe(got) + " vs double " + describe(ref) + ": " +
                               std::to_string(err / (kEps * std::max(scale, 1e-300))) +
                               " eps x scale, declared " + model.error_text;
                }
                if (!what.empty())
                    verdict.fail(seed,
                                 std::string(hook) + " " + what + " (float " + describe(got) + ")",
                                 describe_case(c));
            }
            // Continuity: N, V and L turned by up to kDelta about random axes.
            if (r.chance(0.2) && model.continuity) {
                const double allowed = model.continuity(c, kDelta);
                if (allowed < 0) return;
                TermCase p = c;
                auto turn = [&](glm::vec3& v) {
                    v = narrow(rotate(widen(v), widen(random_unit(r)), kDelta));
                };
                turn(p.f.N);
                turn(p.f.V);
                turn(p.lf.L);
                const char plit = light_case(*term, p.f.N, p.lf.L);
                const TermResult q = eval(*term, p.f, p.lf, p.Ia, plit);
                const double scale = std::max(
                    {max3(ba), max3(model.direct ? model.direct(c) : zero), max3(br), 1e-300});
                const double change =
                    std::max({max_abs(q.ambient - f.ambient), max_abs(q.direct - f.direct),
                              max_abs(q.reflect - f.reflect)});
                const double tol =
                    scale * (allowed * (1 + 1e-6) + 4 * model.error_ulps(c) * kEps) + 1e-37;
                if (change > tol)
                    verdict.fail(seed,
                                 "discontinuous: turning N, V, L by " + std::to_string(kDelta) +
                                     " rad changed the result by " +
                                     std::to_string(change / scale) + " of its scale, allowed " +
                                     std::to_string(allowed),
                                 describe_case(c));
            }
        });
        report("term", info->name, worst, worst_rel, used, count, model.error_text);
        EXPECT_EQ(verdict.failures(), 0) << info->name;
    }
}

TEST(Properties, LightsAreFiniteBoundedAndCloseToTheReference) {
    const Registry& reg = Registry::global();
    const long n = scaled(60000);
    for (const PluginInfo* info : reg.list(PluginKind::Light)) {
        const auto model_it = light_models().find(info->name);
        if (model_it == light_models().end()) continue;
        const LightModel& model = model_it->second;
        const LightPlugin* plugin = reg.find<LightPlugin>(info->name);
        Verdict verdict(info->name);
        double worst = 0, worst_rel = 0, used = 0;
        long count = 0;
        for_cases(info->name, n, [&](std::uint64_t seed) {
            Rng r(seed);
            const LightCase c = make_light_case(*info, r);
            const auto light = plugin->create(c.params);
            ++count;
            LightSample f;
            LightSampleD d;
            const bool fon = light->illuminate(c.Pf, f);
            const bool don = light->illuminate(c.Pd, d);
            const glm::dvec3 got = fon ? glm::dvec3(f.Il) : glm::dvec3(0);
            const glm::dvec3 ref = don ? d.Il : glm::dvec3(0);
            const glm::dvec3 bound = model.max_il(c);
            const double scale = max3(bound);
            std::string what;
            if (fon && (!finite(glm::dvec3(f.L)) || std::abs(glm::length(f.L) - 1) > 1e-5f))
                what = "L " + describe(glm::dvec3(f.L)) + " is not a unit vector";
            else if (fon && !(f.distance >= 0))
                what = "distance " + std::to_string(f.distance);
            else if (!finite(got) || !finite(ref))
                what = "Il not finite";
            else if (min3(got) < 0)
                what = "Il negative";
            else if (max3(got - bound * (1 + 1e-5)) > 1e-30)
                what = "Il above colour x attenuation's maximum " + describe(bound);
            else {
                const double err = max_abs(got - ref);
                if (scale > 1e-30) worst = std::max(worst, err / (kEps * scale));
                if (scale > 0 && max_abs(ref) > 1e-3 * scale)
                    worst_rel = std::max(worst_rel, err / max_abs(ref));
                used = std::max(used, err / (model.error_ulps(c) * kEps * scale + 1e-37));
                if (err > model.error_ulps(c) * kEps * scale + 1e-37)
                    what = "Il float " + describe(got) + " vs double " + describe(ref) +
                           ", declared " + model.error_text;
            }
            if (!what.empty())
                verdict.fail(seed,
                             what + " (L " + describe(glm::dvec3(f.L)) + " vs " + describe(d.L) +
                                 ", distance " + std::to_string(f.distance) + " vs " +
                                 std::to_string(d.distance) + ")",
                             describe_case(c));
            // Shadow rays: unit directions, weights in [0, 1] summing to 1 (checked in full on a
            // few cases: an area light of 64 x 64 has 4096).
            if (fon && light->casts_shadows()) {
                const int count_k = light->shadow_ray_count();
                const bool all = r.chance(0.02);
                double sum = 0;
                for (int k = 0; k < count_k; ++k) {
                    if (!all && k != 0 && k != count_k - 1) continue;
                    const ShadowRay sr = light->shadow_ray(c.Pf, f, k);
                    const ShadowRayD srd = light->shadow_ray(c.Pd, d, k);
                    sum += sr.weight;
                    const bool unit = std::abs(glm::length(sr.dir) - 1) <= 1e-5f;
                    if (!unit || !(sr.weight >= 0 && sr.weight <= 1) || !(sr.distance >= 0) ||
                        !(srd.distance >= 0))
                        verdict.fail(seed,
                                     "shadow ray " + std::to_string(k) + " dir " +
                                         describe(glm::dvec3(sr.dir)) + " distance " +
                                         std::to_string(sr.distance) + " weight " +
                                         std::to_string(sr.weight),
                                     describe_case(c));
                }
                if (all && std::abs(sum - 1) > 1e-5)
                    verdict.fail(seed, "shadow weights sum to " + std::to_string(sum),
                                 describe_case(c));
            }
            // Continuity: P moved by kDelta x its distance to the light.
            if (fon && don && r.chance(0.2) && model.continuity && std::isfinite(f.distance)) {
                const double allowed = model.continuity(c, kDelta);
                if (allowed < 0) return;
                LightCase p = c;
                p.Pf = narrow(c.Pd + widen(random_unit(r)) * (kDelta * double(f.distance)));
                LightSample q;
                const glm::dvec3 moved =
                    light->illuminate(p.Pf, q) ? glm::dvec3(q.Il) : glm::dvec3(0);
                const double change = max_abs(moved - got);
                if (change >
                    scale * (allowed * (1 + 1e-6) + 4 * model.error_ulps(c) * kEps) + 1e-37)
                    verdict.fail(seed,
                                 "discontinuous: moving P by " + std::to_string(kDelta) +
                                     " of its distance changed Il by " +
                                     std::to_string(change / scale) + " of its scale, allowed " +
                                     std::to_string(allowed),
                                 describe_case(c));
            }
        });
        report("light", info->name, worst, worst_rel, used, count, model.error_text);
        EXPECT_EQ(verdict.failures(), 0) << info->name;
    }
}

TEST(Properties, FogsAreFiniteBoundedAndCloseToTheReference) {
    const Registry& reg = Registry::global();
    const long n = scaled(60000);
    for (const PluginInfo* info : reg.list(PluginKind::Effect)) {
        const auto model_it = fog_models().find(info->name);
        if (model_it == fog_models().end()) continue;
        const FogModel& model = model_it->second;
        const EffectPlugin* plugin = reg.find<EffectPlugin>(info->name);
        Verdict verdict(info->name);
        double worst = 0, used = 0;
        long count = 0;
        for_cases(info->name, n, [&](std::uint64_t seed) {
            Rng r(seed);
            const FogCase c = make_fog_case(*info, r);
            const auto fog = plugin->create(c.params);
            ++count;
            const Atmosphere::Effect f = fog->effect(c.origin, c.dir, c.distance);
            const Atmosphere::EffectD d =
                fog->effect(c.origin, widen(c.dir), double(narrow(double(c.distance))));
            const glm::dvec3 colour = c.params.vec("color");
            const double scale = std::max(1.0, max3(colour));
            const glm::dvec3 fa(f.attenuation), fd(f.added);
            std::string what;
            if (!finite(fa) || !finite(fd) || !finite(d.attenuation) || !finite(d.added))
                what = "not finite";
            else if (min3(fa) < 0 || min3(fd) < 0)
                what = "negative";
            else if (max3(fa + fd) > scale * (1 + 1e-6) || max3(fd - colour * (1 + 1e-6)) > 0)
                what = "more light than the fog and the ray carry";
            else {
                const double err = std::max(max_abs(fa - d.attenuation), max_abs(fd - d.added));
                worst = std::max(worst, err / (kEps * scale));
                used = std::max(used, err / (model.error_ulps(c) * kEps * scale));
                if (err > model.error_ulps(c) * kEps * scale)
                    what = "float vs double " + std::to_string(err / (kEps * scale)) +
                           " eps, declared " + model.error_text;
            }
            if (!what.empty())
                verdict.fail(
                    seed, what + " (attenuation " + describe(fa) + ", added " + describe(fd) + ")",
                    describe(c.given) + "origin=" + describe(c.origin) + " dir=" +
                        describe(glm::dvec3(c.dir)) + " distance=" + std::to_string(c.distance));
            // Continuity in the depth: the transmittance's slope is at most 1/(e D) per unit.
            if (r.chance(0.2) && std::isfinite(c.distance)) {
                const float moved = c.distance * float(1 + kDelta);
                const Atmosphere::Effect g = fog->effect(c.origin, c.dir, moved);
                const double change = std::max(max_abs(glm::dvec3(g.attenuation) - fa),
                                               max_abs(glm::dvec3(g.added) - fd));
                if (change > scale * (2 * kDelta + 8 * model.error_ulps(c) * kEps))
                    verdict.fail(seed, "discontinuous in the depth: " + std::to_string(change),
                                 describe(c.given));
            }
        });
        report("effect", info->name, worst, 0, used, count, model.error_text);
        EXPECT_EQ(verdict.failures(), 0) << info->name;
    }
}

// Materials of one random term each under random lights, through the local model the renderer
// runs (plugincheck/check.h light_from_behind): a light behind the surface adds nothing at all,
// in either precision, unless a term is lit from behind (POV-Ray's backside diffuse, whose
// part the term test above checks).
TEST(Properties, NoLightFromBehindASurface) {
    const Registry& reg = Registry::global();
    const auto terms = reg.list(PluginKind::Term);
    const auto lights = reg.list(PluginKind::Light);
    Verdict verdict("material");
    const long n = scaled(100000);
    for_cases("material", n, [&](std::uint64_t seed) {
        Rng r(seed);
        const int count = 1 + r.below(4);
        for (int i = 0; i < count; ++i) {
            const PluginInfo* term = terms[std::size_t(r.below(int(terms.size())))];
            const PluginInfo* light = lights[std::size_t(r.below(int(lights.size())))];
            const std::string what = light_from_behind(reg, *term, *light, r);
            if (!what.empty()) verdict.fail(seed, term->name + ": " + what, "");
        }
    });
    EXPECT_EQ(verdict.failures(), 0);
}

}  // namespace
}  // namespace specula::props
