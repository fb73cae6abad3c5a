// SPDX-License-Identifier: Apache-2.0
#include "plugincheck/check.h"

#include <cmath>
#include <memory>
#include <span>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "imaging/error.h"
#include "imaging/suggest.h"
#include "materials/model/local_model.h"
#include "plugincheck/cases.h"
#include "plugincheck/measures.h"

namespace specula::props {

namespace {

constexpr int kKeptFailures = 5;

// The largest linear coefficient of a configuration (at least 1): what the result may scale
// with when nothing is known of the formula. Exponents and other nonlinear numbers are left
// out.
double coefficient_scale(const PluginInfo& info, const std::map<std::string, ParamValue>& given) {
    double k = 1;
    for (const ParamSpec& s : info.schema.specs()) {
        if (!s.blends_linearly) continue;
        const auto it = given.find(s.name);
        if (it == given.end()) continue;
        if (const double* x = std::get_if<double>(&it->second)) k = std::max(k, std::abs(*x));
        if (const glm::dvec3* v = std::get_if<glm::dvec3>(&it->second))
            k = std::max(k, max_abs(*v));
    }
    return k;
}

// |float - double| within 1e-3 of the result plus 1e-4 of the case's scale: loose enough for
// any well-conditioned formula at the drawn edges, tight enough to catch a path that computes
// something else (a hook missing from one precision, a wrong constant).
bool close(const glm::dvec3& f, const glm::dvec3& d, double scale) {
    return max_abs(f - d) <= 1e-3 * std::max(max_abs(f), max_abs(d)) + 1e-4 * scale;
}

class Collector {
  public:
    explicit Collector(CheckResult& r) : m_r(r) {}
    void fail(const std::string& property, std::uint64_t seed, const std::string& detail) {
        if (++m_r.failure_count <= kKeptFailures) m_r.failures.push_back({property, seed, detail});
    }

  private:
    CheckResult& m_r;
};

void check_term(const Registry& reg, const PluginInfo& info, std::uint64_t seed, Collector& out) {
    Rng r(seed);
    const TermCase c = make_term_case(info, r);
    const auto term = reg.find<TermPlugin>(info.name)->create(c.params);
    const char lit = light_case(*term, c.f.N, c.lf.L);
    const TermResult f = eval(*term, c.f, c.lf, c.Ia, lit);
    const TermResult d = eval(*term, c.d, c.ld, widen(c.Ia), lit);
    const double scale = coefficient_scale(info, c.given) * std::max(1.0, max_abs(c.d.base)) *
                         std::max({1.0, max_abs(c.ld.Il), max_abs(widen(c.Ia))});
    // Float and double are compared away from the angles where a formula may step or turn
    // steep (the backlight gate at N.L = 0, a highlight's peak at N.V = 1): there the two
    // precisions can differ by the whole result, and only a model of the formula can say by
    // how much (Specula's own property tests have one per plugin).
    const double nl = std::abs(glm::dot(c.d.N, c.ld.L)), nv = std::abs(glm::dot(c.d.N, c.d.V));
    const bool well_conditioned = nl > 1e-3 && nl < 1 - 1e-3 && nv > 1e-3 && nv < 1 - 1e-3 &&
                                  std::abs(glm::length(c.d.N) - 1) < 1e-3 &&
                                  std::abs(glm::length(c.d.V) - 1) < 1e-3 &&
                                  std::abs(glm::length(c.ld.L) - 1) < 1e-3;
    const std::pair<const char*, std::pair<glm::dvec3, glm::dvec3>> hooks[] = {
        {"ambient", {f.ambient, d.ambient}},
        {"direct", {f.direct, d.direct}},
        {"reflectivity", {f.reflect, d.reflect}},
        {"transmission", {f.transmission, d.transmission}},
        {"opacity", {glm::dvec3(f.opacity), glm::dvec3(d.opacity)}}};
    for (const auto& [hook, fd] : hooks) {
        const auto& [got, ref] = fd;
        const std::string at = std::string(hook) + ": float " + describe(got) + ", double " +
                               describe(ref) + "; configuration " + describe_case(c);
        if (!finite(got) || !finite(ref))
            out.fail("finite", seed, at);
        else if (min3(got) < 0 || min3(ref) < 0)
            out.fail("non-negative", seed, at);
        else if (std::string(hook) == "opacity" && (got.x > 1 || ref.x > 1))
            out.fail("opacity at most 1", seed, at);
        else if (well_conditioned && !close(got, ref, scale))
            out.fail("float matches double", seed, at);
    }
    // Light from behind, with the registry's point light (every build has it).
    if (const PluginInfo* point = reg.find_info(PluginKind::Light, "point")) {
        const std::string what = light_from_behind(reg, info, *point, r);
        if (!what.empty()) out.fail("no light from behind", seed, what);
    }
}

void check_light(const Registry& reg, const PluginInfo& info, std::uint64_t seed, Collector& out) {
    Rng r(seed);
    const LightCase c = make_light_case(info, r);
    const auto light = reg.find<LightPlugin>(info.name)->create(c.params);
    LightSample f;
    LightSampleD d;
    const bool fon = light->illuminate(c.Pf, f);
    const bool don = light->illuminate(c.Pd, d);
    const glm::dvec3 got = fon ? glm::dvec3(f.Il) : glm::dvec3(0);
    const glm::dvec3 ref = don ? d.Il : glm::dvec3(0);
    const std::string at = "Il float " + describe(got) + ", double " + describe(ref) + ", L " +
                           describe(glm::dvec3(f.L)) + ", distance " + std::to_string(f.distance) +
                           "; configuration " + describe_case(c);
    if (!finite(got) || !finite(ref))
        out.fail("finite", seed, at);
    else if (min3(got) < 0 || min3(ref) < 0)
        out.fail("non-negative", seed, at);
    else if (fon && (!finite(glm::dvec3(f.L)) || std::abs(glm::length(f.L) - 1) > 1e-5f))
        out.fail("unit direction", seed, at);
    else if (fon && !(f.distance >= 0))
        out.fail("non-negative distance", seed, at);
    else if (!close(got, ref, coefficient_scale(info, c.given)))
        out.fail("float matches double", seed, at);
    if (fon && light->casts_shadows()) {
        const int n = light->shadow_ray_count();
        double sum = 0;
        for (int k = 0; k < n; ++k) {
            const ShadowRay sr = light->shadow_ray(c.Pf, f, k);
            sum += sr.weight;
            if (std::abs(glm::length(sr.dir) - 1) > 1e-5f || !(sr.weight >= 0 && sr.weight <= 1) ||
                !(sr.distance >= 0)) {
                out.fail("shadow rays", seed,
                         "ray " + std::to_string(k) + " dir " + describe(glm::dvec3(sr.dir)) +
                             " distance " + std::to_string(sr.distance) + " weight " +
                             std::to_string(sr.weight) + "; configuration " + describe_case(c));
                return;
            }
        }
        if (std::abs(sum - 1) > 1e-5)
            out.fail(
                "shadow rays", seed,
                "weights sum to " + std::to_string(sum) + "; configuration " + describe_case(c));
    }
}

void check_effect(const Registry& reg, const PluginInfo& info, std::uint64_t seed, Collector& out) {
    Rng r(seed);
    const FogCase c = make_fog_case(info, r);
    const auto fog = reg.find<EffectPlugin>(info.name)->create(c.params);
    const Atmosphere::Effect f = fog->effect(c.origin, c.dir, c.distance);
    const Atmosphere::EffectD d = fog->effect(c.origin, widen(c.dir), double(c.distance));
    const glm::dvec3 fa(f.attenuation), fd(f.added);
    const std::string at = "attenuation float " + describe(fa) + ", double " +
                           describe(d.attenuation) + ", added float " + describe(fd) + ", double " +
                           describe(d.added) + "; configuration " + describe_case(c);
    if (!finite(fa) || !finite(fd) || !finite(d.attenuation) || !finite(d.added))
        out.fail("finite", seed, at);
    else if (min3(fa) < 0 || min3(fd) < 0 || min3(d.attenuation) < 0 || min3(d.added) < 0)
        out.fail("non-negative", seed, at);
    else if (max3(fa + fd) > coefficient_scale(info, c.given) * (1 + 1e-6))
        out.fail("no more light than the ray and the medium carry", seed, at);
    else if (!close(fa, d.attenuation, 1) || !close(fd, d.added, coefficient_scale(info, c.given)))
        out.fail("float matches double", seed, at);
}

}  // namespace

std::string light_from_behind(const Registry& reg, const PluginInfo& term_info,
                              const PluginInfo& light_info, Rng& r) {
    TermCase c = make_term_case(term_info, r);
    std::vector<std::unique_ptr<ShadingTerm>> one;
    one.push_back(reg.find<TermPlugin>(term_info.name)->create(c.params));
    const CompiledMaterial material = CompiledMaterial::of_terms(std::move(one));
    const LightCase lc = make_light_case(light_info, r);
    const auto light = reg.find<LightPlugin>(light_info.name)->create(lc.params);
    if (material.lit_from_behind) return "";
    const Light* lp = light.get();
    const std::span<const Light* const> none;
    c.f.P = lc.Pf;
    c.d.P = lc.Pd;
    LightSample ls;
    if (!light->illuminate(c.f.P, ls)) return "";
    // Turn the normal away from the light: N.L <= 0 exactly, in float.
    if (glm::dot(c.f.N, ls.L) > 0) c.f.N = -c.f.N;
    c.d.N = widen(c.f.N);
    SurfacePoint a = c.f, b = c.f;
    const glm::vec3 with = shade_point(material, a, std::span(&lp, 1), c.Ia);
    const glm::vec3 without = shade_point(material, b, none, c.Ia);
    if (!(with == without))
        return "float: a " + light_info.name + " light behind the surface added " +
               describe(glm::dvec3(with - without)) + "; configuration " + describe_case(c);
    SurfacePointD ad = c.d, bd = c.d;
    const glm::dvec3 withd = shade_point(material, ad, std::span(&lp, 1), widen(c.Ia));
    const glm::dvec3 withoutd = shade_point(material, bd, none, widen(c.Ia));
    LightSampleD lsd;
    if (light->illuminate(c.d.P, lsd) && glm::dot(c.d.N, lsd.L) <= kBacklightEpsilon &&
        !(withd == withoutd))
        return "double: a " + light_info.name + " light behind the surface added " +
               describe(withd - withoutd) + "; configuration " + describe_case(c);
    return "";
}

CheckResult check_plugin(const Registry& reg, const std::string& name, const CheckOptions& o) {
    CheckResult result;
    result.plugin = name;
    const PluginKind kinds[] = {PluginKind::Term, PluginKind::Light, PluginKind::Effect};
    const PluginInfo* info = nullptr;
    for (PluginKind k : kinds)
        if (!info) info = reg.find_info(k, name);
    if (!info) {
        std::vector<std::string> known;
        for (PluginKind k : kinds)
            for (const PluginInfo* i : reg.list(k))
                known.push_back(i->name);
        throw InputError("check-plugin: no term, light or effect plugin '" + name + "'" +
                         did_you_mean(name, known, '\'') +
                         " (a plugin of your own: give its folder with --plugin-path or "
                         "SPECULA_PLUGIN_PATH)");
    }
    result.kind = info->kind;
    Collector out(result);
    auto one = [&](std::uint64_t seed) {
        ++result.configurations;
        if (info->kind == PluginKind::Term) check_term(reg, *info, seed, out);
        if (info->kind == PluginKind::Light) check_light(reg, *info, seed, out);
        if (info->kind == PluginKind::Effect) check_effect(reg, *info, seed, out);
    };
    if (o.only) {
        one(o.only_seed);
    } else {
        for (long i = 0; i < o.count; ++i)
            one(case_seed(o.seed, name, i));
    }
    return result;
}

}  // namespace specula::props
