// SPDX-License-Identifier: Apache-2.0
#include "plugincheck/cases.h"

#include <sstream>

#include <glm/geometric.hpp>

#include "materials/model/local_model.h"

namespace specula::props {

namespace {

glm::vec3 random_colour(Rng& r, double top) {
    glm::vec3 c;
    for (int i = 0; i < 3; ++i) {
        const double edges[] = {0.0, 1.0, top};
        c[i] =
            narrow(r.chance(0.2) ? r.pick(edges)
                                 : (r.chance(0.9) ? r.uniform(0, 1) : r.log_uniform(1e-15, top)));
    }
    return c;
}

}  // namespace

// How the renderer's local model meets a light for this term (local_model.h light_cases).
char light_case(const ShadingTerm& t, const glm::vec3& N, const glm::vec3& L) {
    if (glm::dot(N, L) > kBacklightEpsilon) return kInFront;
    return t.lit_from_behind() ? kBehind : kUnlit;
}

// What the float and the double path of one term gave for one case.
TermResult eval(const ShadingTerm& t, SurfacePoint sp, const LightSample& ls, const glm::vec3& Ia,
                char lit) {
    t.prepare(sp);
    TermResult r;
    r.opacity = sp.opacity;
    r.transmission = glm::dvec3(sp.transmission);
    r.ambient = glm::dvec3(t.ambient(sp, Ia));
    if (lit == kInFront) r.direct = glm::dvec3(t.direct(sp, ls));
    if (lit == kBehind) r.direct = glm::dvec3(t.direct_behind(sp, ls));
    r.reflect = glm::dvec3(t.reflectivity(sp));
    return r;
}
TermResult eval(const ShadingTerm& t, SurfacePointD sp, const LightSampleD& ls,
                const glm::dvec3& Ia, char lit) {
    t.prepare(sp);
    TermResult r;
    r.opacity = sp.opacity;
    r.transmission = sp.transmission;
    r.ambient = t.ambient(sp, Ia);
    if (lit == kInFront) r.direct = t.direct(sp, ls);
    if (lit == kBehind) r.direct = t.direct_behind(sp, ls);
    r.reflect = t.reflectivity(sp);
    return r;
}

// A shaded point and a light for a term: N.L and N.V at their edges, L = -V, zero and
// denormal vectors, colours and light up to their largest accepted values.
TermCase make_term_case(const PluginInfo& info, Rng& r) {
    TermCase c;
    c.params = random_params(info, r, c.given);
    c.record_d = record_d(c.params);
    SurfacePoint& f = c.f;
    f.N = random_unit(r);
    f.V = with_cosine(f.N, random_cosine(r), r);
    const double which = r.uniform();
    f.N = which < 0.02 ? glm::vec3(0.0f) : which < 0.04 ? f.N * 1e-40f : f.N;
    f.base = random_colour(r, 1e6);
    f.opacity = r.chance(0.3) ? float(r.below(2)) : narrow(r.uniform());
    const double etas[] = {1.0, 1 + 1e-7, 1 - 1e-7, 1.5, 1 / 1.5, 1e3, 1e-3, 2.42, 1 / 2.42};
    f.eta = narrow(r.chance(0.5) ? r.pick(etas) : r.log_uniform(1e-3, 1e3));
    LightSample& l = c.lf;
    const double how = r.uniform();
    const glm::vec3 n = glm::length(f.N) > 0.5f ? f.N : random_unit(r);
    l.L = how < 0.05 ? -f.V : how < 0.07 ? glm::vec3(0.0f) : with_cosine(n, random_cosine(r), r);
    if (how >= 0.07 && how < 0.09) f.V = glm::vec3(1e-40f, 0.0f, 0.0f);
    // One draw per statement where the order of evaluation is unspecified, so that a seed
    // means one configuration under every compiler.
    const glm::dvec3 colour = widen(random_colour(r, 1e6));
    l.Il = narrow(colour * (r.chance(0.2) ? r.log_uniform(1e-6, 2e6) : 1.0));
    l.distance = narrow(r.log_uniform(1e-6, 1e30));
    l.highlights = r.chance(0.9);
    c.Ia = random_colour(r, 1e6);
    for (int k = 0; k < 3; ++k)
        f.P[k] = narrow(r.uniform(-10, 10));  // what a per-point random draw (crand) reads
    f.inputs = c.params.record().data();
    // The same numbers in double.
    SurfacePointD& d = c.d;
    d.N = widen(f.N);
    d.V = widen(f.V);
    d.P = widen(f.P);
    d.base = widen(f.base);
    d.opacity = narrow(double(f.opacity));
    d.eta = narrow(double(f.eta));
    d.inputs = c.record_d.data();
    c.ld.L = widen(l.L);
    c.ld.Il = widen(l.Il);
    c.ld.distance = narrow(double(l.distance));
    c.ld.highlights = l.highlights;
    return c;
}

std::string describe_case(const TermCase& c) {
    std::ostringstream o;
    o.precision(9);
    o << describe(c.given) << "N=" << describe(c.d.N) << " V=" << describe(c.d.V)
      << " L=" << describe(c.ld.L) << " C=" << describe(c.d.base) << " Il=" << describe(c.ld.Il)
      << " Ia=" << describe(widen(c.Ia)) << " opacity=" << c.d.opacity << " eta=" << c.d.eta
      << " highlights=" << c.ld.highlights;
    return o.str();
}

// A point for a light: near the scene, on the light itself (distance 0), or up to 1e30 away.
LightCase make_light_case(const PluginInfo& info, Rng& r) {
    LightCase c;
    c.params = random_params(info, r, c.given);
    const glm::dvec3 at = info.schema.find("position") ? c.params.vec("position") : glm::dvec3(0);
    const double how = r.uniform();
    glm::dvec3 P;
    if (how < 0.05)
        P = at;  // on the light
    else if (how < 0.2) {
        const glm::dvec3 u(random_unit(r));
        P = at + u * r.log_uniform(1e-6, 1e30);
    } else {
        P = glm::dvec3{r.uniform(-20, 20), r.uniform(-20, 20), r.uniform(-20, 20)};
    }
    c.Pf = narrow(P);
    c.Pd = widen(c.Pf);
    return c;
}

std::string describe_case(const LightCase& c) {
    return describe(c.given) + "P=" + describe(c.Pd);
}

FogCase make_fog_case(const PluginInfo& info, Rng& r) {
    FogCase c;
    c.params = random_params(info, r, c.given);
    c.origin = glm::dvec3{r.uniform(-1e3, 1e3), r.chance(0.2) ? 0.0 : r.uniform(-1e3, 1e3),
                          r.uniform(-1e3, 1e3)};
    c.dir = random_unit(r);
    const double ds[] = {0.0, 1e-6, 1.0, double(kMissDistance), 1e30};
    c.distance = narrow(r.chance(0.3) ? r.pick(ds) : r.log_uniform(1e-6, 1e30));
    return c;
}

std::string describe_case(const FogCase& c) {
    return describe(c.given) + "origin=" + describe(c.origin) +
           " dir=" + describe(glm::dvec3(c.dir)) + " distance=" + std::to_string(c.distance);
}

}  // namespace specula::props
