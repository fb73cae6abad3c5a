// SPDX-License-Identifier: Apache-2.0
#include "materials/params.h"

#include <cmath>
#include <sstream>

#include "materials/error.h"
#include "materials/format.h"

namespace specula {

const char* to_string(ParamType t) {
    switch (t) {
        case ParamType::Number:
            return "number";
        case ParamType::Integer:
            return "integer";
        case ParamType::Bool:
            return "boolean";
        case ParamType::Color:
            return "colour";
        case ParamType::Vector:
            return "vector";
    }
    return "?";
}

std::string ParamSpec::expectation() const {
    switch (type) {
        case ParamType::Bool:
            return "true or false";
        case ParamType::Color:
            return "an RGB colour [r, g, b] of finite numbers >= 0";
        case ParamType::Vector:
            return nonzero_vector ? "a non-zero vector [x, y, z] of finite numbers"
                                  : "a vector [x, y, z] of finite numbers";
        case ParamType::Number:
        case ParamType::Integer:
            break;
    }
    const std::string what = type == ParamType::Integer ? "an integer" : "a number";
    const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
    if (has_min && has_max && !min_exclusive)
        return what + " in [" + format_number(min) + ", " + format_number(max) + "]";
    std::string s = what;
    if (has_min) s += (min_exclusive ? " > " : " >= ") + format_number(min);
    if (has_min && has_max) s += " and";
    if (has_max) s += " <= " + format_number(max);
    if (!has_min && !has_max) s = "a finite number";
    return s;
}

ParamSpec number(std::string name, double def, double min, double max, std::string doc) {
    ParamSpec s;
    s.name = std::move(name);
    s.default_value = def;
    s.min = min;
    s.max = max;
    s.doc = std::move(doc);
    return s;
}

ParamSpec positive(std::string name, double def, std::string doc) {
    ParamSpec s =
        number(std::move(name), def, 0.0, std::numeric_limits<double>::infinity(), std::move(doc));
    s.min_exclusive = true;
    return s;
}

ParamSpec color(std::string name, glm::dvec3 def, std::string doc) {
    ParamSpec s;
    s.name = std::move(name);
    s.type = ParamType::Color;
    s.default_value = def;
    s.doc = std::move(doc);
    return s;
}

ParamSpec vector(std::string name, glm::dvec3 def, std::string doc, bool nonzero) {
    ParamSpec s;
    s.name = std::move(name);
    s.type = ParamType::Vector;
    s.default_value = def;
    s.nonzero_vector = nonzero;
    s.doc = std::move(doc);
    return s;
}

ParamSpec point(std::string name, glm::dvec3 def, std::string doc) {
    ParamSpec s = vector(std::move(name), def, std::move(doc));
    s.is_point = true;
    return s;
}

ParamSpec flag(std::string name, bool def, std::string doc) {
    ParamSpec s;
    s.name = std::move(name);
    s.type = ParamType::Bool;
    s.default_value = def;
    s.doc = std::move(doc);
    return s;
}

ParamSpec integer(std::string name, double def, double min, double max, std::string doc) {
    ParamSpec s = number(std::move(name), def, min, max, std::move(doc));
    s.type = ParamType::Integer;
    return s;
}

ParamSchema ParamSchema::with(const std::vector<ParamSpec>& more) const {
    std::vector<ParamSpec> all = m_specs;
    all.insert(all.end(), more.begin(), more.end());
    return ParamSchema(std::move(all));
}

const ParamSpec* ParamSchema::find(const std::string& name) const {
    for (const ParamSpec& s : m_specs)
        if (s.name == name) return &s;
    return nullptr;
}

const ParamValue& ParamSet::value(const std::string& name) const {
    auto it = m_values.find(name);
    if (it == m_values.end())
        throw std::logic_error("ParamSet: parameter '" + name + "' is not in the schema");
    return it->second;
}

double ParamSet::number(const std::string& name) const {
    return std::get<double>(value(name));
}
bool ParamSet::flag(const std::string& name) const {
    return std::get<bool>(value(name));
}
glm::dvec3 ParamSet::vec(const std::string& name) const {
    return std::get<glm::dvec3>(value(name));
}

std::string describe(const ParamValue& v) {
    if (const double* d = std::get_if<double>(&v)) return format_number(*d);
    if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
    const glm::dvec3& c = std::get<glm::dvec3>(v);
    return "[" + format_number(c.x) + ", " + format_number(c.y) + ", " + format_number(c.z) + "]";
}

namespace {

bool in_range(const ParamSpec& s, double d) {
    if (!std::isfinite(d)) return false;
    if (s.min_exclusive ? !(d > s.min) : !(d >= s.min)) return false;
    return d <= s.max;
}

// Returns true when `v` satisfies `s`; integers and vectors are checked beyond their type.
bool acceptable(const ParamSpec& s, const ParamValue& v) {
    switch (s.type) {
        case ParamType::Bool:
            return std::holds_alternative<bool>(v);
        case ParamType::Number:
        case ParamType::Integer: {
            const double* d = std::get_if<double>(&v);
            if (!d || !in_range(s, *d)) return false;
            return s.type != ParamType::Integer || std::floor(*d) == *d;
        }
        case ParamType::Color:
        case ParamType::Vector: {
            const glm::dvec3* c = std::get_if<glm::dvec3>(&v);
            if (!c) return false;
            for (int i = 0; i < 3; ++i)
                if (!std::isfinite((*c)[i]) || (s.type == ParamType::Color && (*c)[i] < 0))
                    return false;
            return !s.nonzero_vector || (c->x != 0 || c->y != 0 || c->z != 0);
        }
    }
    return false;
}

}  // namespace

ParamSet validate_params(const ParamSchema& schema, const std::map<std::string, ParamValue>& given,
                         const std::string& where_prefix) {
    for (const auto& [name, v] : given) {
        if (!schema.find(name)) {
            std::string known;
            for (const ParamSpec& s : schema.specs())
                known += (known.empty() ? "" : ", ") + s.name;
            throw InputError(where_prefix + name + ": unknown parameter (known: " +
                             (known.empty() ? "none" : known) + ")");
        }
    }
    ParamSet out;
    for (const ParamSpec& s : schema.specs()) {
        auto it = given.find(s.name);
        const ParamValue& v = it == given.end() ? s.default_value : it->second;
        if (!acceptable(s, v))
            throw InputError(where_prefix + s.name + ": expected " + s.expectation() + ", got " +
                             describe(v));
        out.set_unchecked(s.name, v);
    }
    return out;
}

}  // namespace specula
