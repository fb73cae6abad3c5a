// SPDX-License-Identifier: Apache-2.0
// Parameter values as a C++ program writes them: `.term("phong", {{"ks", 0.9}, {"ns", 300}})`,
// `{"color", {1, 0.5, 0}}`, `{"shadows", true}`, `{"file", "wood.png"}`. A ParamValue has one
// alternative per type (a double for every number), so an int literal would match none; these
// types convert what a user naturally types and leave the checking to the schemas.
#pragma once

#include <initializer_list>
#include <map>
#include <string>
#include <type_traits>
#include <utility>

#include "materials/params/params.h"

namespace specula {

/// One parameter value: any arithmetic type but bool becomes a number (a double), bool stays
/// a bool, three numbers a colour or vector, text a string; a ParamValue passes as it is.
struct Arg {
    template <class T>
    requires(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) Arg(T v) : value(double(v)) {}
    Arg(bool b) : value(b) {}
    Arg(double x, double y, double z) : value(glm::dvec3(x, y, z)) {}
    Arg(const glm::dvec3& v) : value(v) {}
    Arg(const char* s) : value(std::string(s)) {}
    Arg(std::string s) : value(std::move(s)) {}
    Arg(BindingPtr b) : value(std::move(b)) {}
    Arg(ParamValue v) : value(std::move(v)) {}

    ParamValue value;
};

/// A plugin's parameters: a brace list of {name, value} pairs, or a map built beforehand.
class Params {
  public:
    Params() = default;
    Params(std::initializer_list<std::pair<const std::string, Arg>> values) {
        for (const auto& [name, arg] : values)
            m_values[name] = arg.value;
    }
    Params(std::map<std::string, ParamValue> values) : m_values(std::move(values)) {}

    std::map<std::string, ParamValue>& values() { return m_values; }
    const std::map<std::string, ParamValue>& values() const { return m_values; }

  private:
    std::map<std::string, ParamValue> m_values;
};

}  // namespace specula
