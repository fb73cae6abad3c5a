// SPDX-License-Identifier: Apache-2.0
#include "plugincheck/generate.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include <glm/geometric.hpp>

#include "imaging/error.h"

namespace specula::props {

double Rng::log_uniform(double lo, double hi) {
    return std::pow(10.0, uniform(std::log10(lo), std::log10(hi)));
}

std::uint64_t run_seed() {
    const char* s = std::getenv("SPECULA_PROPERTY_SEED");
    return s && *s ? std::strtoull(s, nullptr, 0) : 20261216;
}

long scaled(long n) {
    const char* s = std::getenv("SPECULA_PROPERTY_SCALE");
    const double k = s && *s ? std::strtod(s, nullptr) : 1.0;
    return std::max(1L, long(double(n) * k));
}

std::uint64_t case_seed(std::uint64_t run, const std::string& plugin, long index) {
    // FNV-1a over the name, mixed with the run and the index (splitmix64's finaliser).
    std::uint64_t h = 1469598103934665603ULL;
    for (char c : plugin)
        h = (h ^ std::uint64_t(static_cast<unsigned char>(c))) * 1099511628211ULL;
    std::uint64_t z = h ^ (run * 0x9e3779b97f4a7c15ULL) ^ (std::uint64_t(index) << 1);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

namespace {

double to_float(double x) {
    return double(narrow(x));
}

// The accepted interval of a number: its declared range within +-kMaxMagnitude.
std::pair<double, double> accepted(const ParamSpec& s) {
    return {std::max(s.min, -kMaxMagnitude), std::min(s.max, kMaxMagnitude)};
}

double random_number(const ParamSpec& s, Rng& r) {
    const auto [lo, hi] = accepted(s);
    const bool integer = s.type == ParamType::Integer;
    if (r.chance(0.35)) {  // an edge
        const double inside_lo =
            s.min_exclusive ? (integer ? lo + 1 : std::max(lo, 0.0) + 1e-15) : lo;
        const double edges[] = {inside_lo, hi, 0.0, 1.0, 1e-15, 1e-8, 1 - 1e-7, 1 + 1e-7, 1e6};
        const double e = r.pick(edges);
        if (e >= inside_lo && e <= hi && (!integer || std::floor(e) == e)) return to_float(e);
    }
    if (integer) {
        const double top = std::min(hi, lo + 100);
        return std::floor(r.uniform(lo, top + 1));
    }
    // Wide ranges by magnitude, narrow ones uniformly.
    if (hi - lo > 1e3) {
        const double m = r.log_uniform(kMinMagnitude, std::max(std::abs(hi), std::abs(lo)));
        const double x = (lo < 0 && (hi <= 0 || r.chance(0.5))) ? -m : m;
        return to_float(std::clamp(x, lo, hi));
    }
    return to_float(r.uniform(lo, hi));
}

glm::dvec3 random_colour(const ParamSpec& s, Rng& r) {
    const double top = std::min(s.max, kMaxColorComponent);
    glm::dvec3 c;
    for (int i = 0; i < 3; ++i) {
        if (r.chance(0.3)) {
            const double edges[] = {0.0, 1.0, top, 1e-8};
            c[i] = std::min(r.pick(edges), top);
        } else {
            c[i] = r.chance(0.9) ? r.uniform(0, std::min(1.0, top)) : r.log_uniform(1e-15, top);
        }
        c[i] = to_float(c[i]);
    }
    return c;
}

glm::dvec3 random_vector(const ParamSpec& s, Rng& r) {
    // Points mostly near the scene, sometimes anywhere in the accepted cube; directions of
    // every accepted length.
    if (s.is_point && r.chance(0.8)) {
        glm::dvec3 p;
        for (int i = 0; i < 3; ++i)
            p[i] = to_float(r.uniform(-10, 10));
        return p;
    }
    const glm::dvec3 u = widen(random_unit(r));
    const double len = r.chance(0.5) ? r.uniform(0.1, 10) : r.log_uniform(1e-14, 1e14);
    glm::dvec3 v = u * len;
    for (int i = 0; i < 3; ++i)
        v[i] = to_float(v[i]);
    return v;
}

}  // namespace

ParamValue random_value(const ParamSpec& s, Rng& r) {
    switch (s.type) {
        case ParamType::Number:
        case ParamType::Integer:
            return random_number(s, r);
        case ParamType::Bool:
            return r.chance(0.5);
        case ParamType::Color:
            return random_colour(s, r);
        case ParamType::Vector:
            return random_vector(s, r);
        case ParamType::Enum:
            return s.choices[std::size_t(r.below(int(s.choices.size())))];
        case ParamType::String:
            return s.default_value;
    }
    return s.default_value;
}

ParamSet random_params(const PluginInfo& info, Rng& r, std::map<std::string, ParamValue>& given) {
    for (int attempt = 0;; ++attempt) {
        given.clear();
        for (const ParamSpec& s : info.schema.specs())
            if (s.type != ParamType::String) given[s.name] = random_value(s, r);
        try {
            ParamSet p = validate_params(info.schema, given, "");
            if (!info.check || info.check(p).empty()) return p;
        } catch (const InputError&) {
            // Drawn outside what the loader accepts (say a vector shorter than 1e-15): again.
        }
        if (attempt > 1000)
            throw std::logic_error("no acceptable parameters for " + info.name +
                                   " after 1000 draws");
    }
}

glm::vec3 random_unit(Rng& r) {
    for (;;) {
        // Braces: the draws in order, so a seed means one configuration under every compiler
        // (function arguments are evaluated in an unspecified order; gcc and clang differ).
        const glm::dvec3 v{r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)};
        const double l = glm::length(v);
        if (l > 1e-3 && l <= 1) return narrow(v / l);
    }
}

glm::vec3 with_cosine(const glm::vec3& n, double c, Rng& r) {
    const glm::dvec3 nd = widen(n);
    glm::dvec3 t;
    do {
        const glm::dvec3 u = widen(random_unit(r));
        t = u - nd * glm::dot(nd, u);
    } while (glm::length(t - nd * glm::dot(t, nd)) < 1e-3);
    t -= nd * glm::dot(t, nd);
    t = glm::normalize(t);
    return narrow(c * nd + std::sqrt(std::max(0.0, 1 - c * c)) * t);
}

double random_cosine(Rng& r) {
    if (r.chance(0.3)) {
        const double edges[] = {0.0, 1e-8, -1e-8, 1e-10, -1e-10, 1.0, -1.0, 1e-4, 1 - 1e-7};
        return r.pick(edges);
    }
    return r.uniform(-1, 1);
}

std::string describe(const glm::dvec3& v) {
    std::ostringstream o;
    o.precision(9);
    o << '[' << v.x << ", " << v.y << ", " << v.z << ']';
    return o.str();
}

std::string describe(const std::map<std::string, ParamValue>& given) {
    std::ostringstream o;
    o.precision(9);
    for (const auto& [name, v] : given) {
        o << name << '=';
        if (const double* d = std::get_if<double>(&v))
            o << *d;
        else if (const bool* b = std::get_if<bool>(&v))
            o << (*b ? "true" : "false");
        else if (const glm::dvec3* c = std::get_if<glm::dvec3>(&v))
            o << describe(*c);
        else if (const std::string* t = std::get_if<std::string>(&v))
            o << '"' << *t << '"';
        o << ' ';
    }
    return o.str();
}

std::vector<double> record_d(const ParamSet& p) {
    std::vector<double> rec(p.record().begin(), p.record().end());
    return rec;
}

}  // namespace specula::props
