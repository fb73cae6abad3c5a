// SPDX-License-Identifier: Apache-2.0
#include "materials/params/params.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <glm/geometric.hpp>

#include "imaging/error.h"
#include "materials/mapping/pattern.h"
#include "materials/params/format.h"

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
        case ParamType::String:
            return "string";
        case ParamType::Enum:
            return "enum";
    }
    return "?";
}

std::string ParamSpec::expectation() const {
    switch (type) {
        case ParamType::Bool:
            return "true or false";
        case ParamType::Color:
            return std::isfinite(max)
                       ? "an RGB colour [r, g, b] of numbers in [0, " + format_number(max) + "]"
                       : "an RGB colour [r, g, b] of finite numbers >= 0";
        case ParamType::Vector: {
            // Vectors bound their components from below only (positive_vector).
            const std::string of =
                std::isfinite(min)
                    ? std::string("numbers ") + (min_exclusive ? "> " : ">= ") + format_number(min)
                    : "finite numbers";
            return std::string(nonzero_vector ? "a non-zero vector [x, y, z] of "
                                              : "a vector [x, y, z] of ") +
                   of + (promotes_number ? " or one number n for [n, n, n]" : "");
        }
        case ParamType::String:
            return is_path ? "a file name (a string)" : "a string";
        case ParamType::Enum: {
            std::string list;
            for (const std::string& c : choices)
                list += (list.empty() ? "\"" : ", \"") + c + "\"";
            return "one of " + list;
        }
        case ParamType::Number:
        case ParamType::Integer:
            break;
    }
    const std::string what = type == ParamType::Integer ? "an integer" : "a number";
    const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
    std::string s;
    if (has_min && has_max)
        s = what + " in " + (min_exclusive ? "(" : "[") + format_number(min) + ", " +
            format_number(max) + (max_exclusive ? ")" : "]");
    else if (has_min)
        s = what + (min_exclusive ? " > " : " >= ") + format_number(min);
    else if (has_max)
        s = what + (max_exclusive ? " < " : " <= ") + format_number(max);
    else
        s = "a finite number";
    return units.empty() ? s : s + " " + units;
}

std::string ParamSpec::default_text() const {
    switch (presence) {
        case Presence::Optional:
            return "derived";
        case Presence::Required:
            return "required";
        case Presence::Defaulted:
            break;
    }
    return "`" + describe(default_value) + "`";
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

ParamSpec unit_color(std::string name, glm::dvec3 def, std::string doc) {
    ParamSpec s = color(std::move(name), def, std::move(doc));
    s.max = 1;
    return s;
}

ParamSpec coefficient_color(std::string name, glm::dvec3 def, std::string doc) {
    ParamSpec s = color(std::move(name), def, std::move(doc));
    s.max = kMaxCoefficient;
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

ParamSpec positive_vector(std::string name, glm::dvec3 def, std::string doc) {
    ParamSpec s = vector(std::move(name), def, std::move(doc));
    s.min = 0;
    s.min_exclusive = true;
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

ParamSpec text(std::string name, std::string def, std::string doc) {
    ParamSpec s;
    s.name = std::move(name);
    s.type = ParamType::String;
    s.default_value = std::move(def);
    s.doc = std::move(doc);
    return s;
}

ParamSpec path(std::string name, std::string doc) {
    ParamSpec s = text(std::move(name), "", std::move(doc));
    s.is_path = true;
    return s;
}

ParamSpec choice(std::string name, std::string def, std::vector<std::string> choices,
                 std::string doc) {
    ParamSpec s = text(std::move(name), std::move(def), std::move(doc));
    s.type = ParamType::Enum;
    s.choices = std::move(choices);
    return s;
}

ParamSpec with_units(ParamSpec s, std::string units) {
    s.units = std::move(units);
    return s;
}

ParamSpec optional(ParamSpec s) {
    s.presence = ParamSpec::Presence::Optional;
    return s;
}

ParamSpec promoting(ParamSpec s) {
    s.promotes_number = true;
    return s;
}

ParamSpec required(ParamSpec s) {
    s.presence = ParamSpec::Presence::Required;
    return s;
}

ParamSchema ParamSchema::with(const std::vector<ParamSpec>& more) const {
    std::vector<ParamSpec> all = m_specs;
    all.insert(all.end(), more.begin(), more.end());
    return ParamSchema(std::move(all));
}

std::string ParamSchema::names() const {
    std::string s;
    for (const ParamSpec& spec : m_specs)
        s += (s.empty() ? "" : ", ") + spec.name;
    return s.empty() ? "none" : s;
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

namespace {

template <class T>
const T& constant(const ParamSet& p, const std::string& name) {
    const ParamValue& v = p.value(name);
    if (std::holds_alternative<BindingPtr>(v))
        throw std::logic_error("ParamSet: parameter '" + name +
                               "' is bound to a pattern; a plugin must read it with input()");
    return std::get<T>(v);
}

}  // namespace

double ParamSet::number(const std::string& name) const {
    return constant<double>(*this, name);
}
bool ParamSet::flag(const std::string& name) const {
    return constant<bool>(*this, name);
}
glm::dvec3 ParamSet::vec(const std::string& name) const {
    return constant<glm::dvec3>(*this, name);
}
const std::string& ParamSet::str(const std::string& name) const {
    return constant<std::string>(*this, name);
}

void ParamSet::set_unchecked(const std::string& name, ParamValue v) {
    m_values[name] = std::move(v);
    auto it = m_slots.find(name);
    if (it == m_slots.end()) return;
    const ParamValue& now = m_values[name];
    if (const double* d = std::get_if<double>(&now)) m_record[it->second] = float(*d);
    if (const glm::dvec3* c = std::get_if<glm::dvec3>(&now))
        for (int i = 0; i < 3; ++i)
            m_record[it->second + i] = float((*c)[i]);
}

const PatternBinding* ParamSet::binding(const std::string& name) const {
    const BindingPtr* b = std::get_if<BindingPtr>(&value(name));
    return b ? b->get() : nullptr;
}

bool ParamSet::any_binding() const {
    for (const auto& [name, v] : m_values)
        if (std::holds_alternative<BindingPtr>(v)) return true;
    return false;
}

std::uint16_t ParamSet::slot(const std::string& name) const {
    auto it = m_slots.find(name);
    if (it == m_slots.end())
        throw std::logic_error("ParamSet: parameter '" + name +
                               "' is not a number or colour input");
    return std::uint16_t(m_base + it->second);
}

NumberInput ParamSet::input(const std::string& name) const {
    if (!std::holds_alternative<double>(value(name)) && !binding(name))
        throw std::logic_error("ParamSet: '" + name + "' is not a number");
    return {slot(name)};
}

ColorInput ParamSet::color_input(const std::string& name) const {
    if (!std::holds_alternative<glm::dvec3>(value(name)) && !binding(name))
        throw std::logic_error("ParamSet: '" + name + "' is not a colour");
    return {slot(name)};
}

std::string describe(const ParamValue& v) {
    if (const double* d = std::get_if<double>(&v)) return format_number(*d);
    if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
    if (const std::string* s = std::get_if<std::string>(&v)) return "\"" + printable(*s) + "\"";
    if (std::holds_alternative<BindingPtr>(v)) return "a pattern";
    const glm::dvec3& c = std::get<glm::dvec3>(v);
    return "[" + format_number(c.x) + ", " + format_number(c.y) + ", " + format_number(c.z) + "]";
}

namespace {

bool in_range(const ParamSpec& s, double d) {
    if (!std::isfinite(d)) return false;
    if (s.min_exclusive ? !(d > s.min) : !(d >= s.min)) return false;
    return s.max_exclusive ? d < s.max : d <= s.max;
}

// Why a value that meets its declared range still cannot be rendered in float (the limits of
// params.h); "" when it can.
std::string beyond_float(const ParamSpec& s, const ParamValue& v) {
    if (const double* d = std::get_if<double>(&v)) {
        if (std::abs(*d) > kMaxMagnitude)
            return "within +-1e15, the range float rendering resolves";
        if (s.type != ParamType::Integer && *d != 0 && std::abs(*d) < kMinMagnitude)
            return "0 or of magnitude >= 1e-15 (smaller vanishes in float, and dividing by it "
                   "overflows)";
    }
    if (const glm::dvec3* c = std::get_if<glm::dvec3>(&v)) {
        if (s.type == ParamType::Color) {
            for (int i = 0; i < 3; ++i)
                if ((*c)[i] > kMaxColorComponent)
                    return "with components <= 1e6 (products of colours, lights, coefficients "
                           "and attenuation must stay within float)";
            return "";
        }
        for (int i = 0; i < 3; ++i)
            if (std::abs((*c)[i]) > kMaxMagnitude)
                return "within +-1e15, the range float rendering resolves";
        // The length in double: a vector whose length underflows there has none.
        if (s.nonzero_vector && !(std::sqrt(glm::dot(*c, *c)) >= kMinMagnitude))
            return "of length >= 1e-15 (a shorter direction cannot be normalised in float)";
    }
    return "";
}

// Returns true when `v` satisfies `s`; integers and vectors are checked beyond their type.
// A binding is acceptable for an input whose type it yields (resolve_binding built it for that
// input, and range-checked its map values against this spec there).
bool acceptable(const ParamSpec& s, const ParamValue& v) {
    if (const BindingPtr* b = std::get_if<BindingPtr>(&v))
        return *b && is_input(s.type) && (*b)->yields == s.type;
    switch (s.type) {
        case ParamType::String:
            return std::holds_alternative<std::string>(v);
        case ParamType::Enum: {
            const std::string* t = std::get_if<std::string>(&v);
            return t && std::find(s.choices.begin(), s.choices.end(), *t) != s.choices.end();
        }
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
            const bool colour = s.type == ParamType::Color;
            for (int i = 0; i < 3; ++i) {
                const double x = (*c)[i];
                if (!std::isfinite(x) || (colour && (x < 0 || x > s.max))) return false;
                if (!colour && !in_range(s, x)) return false;
            }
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
            throw InputError(where_prefix + name + ": unknown parameter (known: " + schema.names() +
                             ")");
        }
    }
    ParamSet out;
    for (const ParamSpec& s : schema.specs()) {
        auto it = given.find(s.name);
        if (it == given.end() && s.presence == ParamSpec::Presence::Optional) continue;
        if (it == given.end() && s.presence == ParamSpec::Presence::Required)
            throw InputError(where_prefix + s.name + ": missing (expected " + s.expectation() +
                             ")");
        ParamValue v = it == given.end() ? s.default_value : it->second;
        // One number n for a vector that promotes it is [n, n, n], as in POV-Ray.
        if (const double* n = std::get_if<double>(&v);
            n && s.type == ParamType::Vector && s.promotes_number)
            v = glm::dvec3(*n);
        // One number n for a colour is the grey [n, n, n], as in POV-Ray.
        if (const double* grey = std::get_if<double>(&v); grey && s.type == ParamType::Color) {
            const double n = *grey;
            v = glm::dvec3(n);
            if (!acceptable(s, v) || !beyond_float(s, v).empty())
                throw InputError(where_prefix + s.name + ": expected " + s.expectation() +
                                 " or one number for a grey, got " + describe(n));
        }
        if (!acceptable(s, v))
            throw InputError(where_prefix + s.name + ": expected " + s.expectation() + ", got " +
                             describe(v));
        if (const std::string why = beyond_float(s, v); !why.empty())
            throw InputError(where_prefix + s.name + ": expected " + s.expectation() + ", " + why +
                             ", got " + describe(v));
        if (is_input(s.type)) {
            // Its slot first (0 while bound), so set_unchecked writes the constant into it.
            out.m_slots[s.name] = std::uint16_t(out.m_record.size());
            out.m_record.resize(out.m_record.size() + (s.type == ParamType::Color ? 3 : 1), 0.0f);
        }
        out.set_unchecked(s.name, v);
    }
    return out;
}

}  // namespace specula
