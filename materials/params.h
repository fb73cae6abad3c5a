// SPDX-License-Identifier: Apache-2.0
// Typed plugin parameters: the schema a plugin declares, the values a scene gives, and the one
// validation path shared by the JSON loader and the C++ builder, so both report errors alike.
#pragma once

#include <limits>
#include <map>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>

namespace specula {

enum class ParamType { Number, Integer, Bool, Color, Vector };

const char* to_string(ParamType t);

/// A parameter value before or after validation. Numbers and integers are doubles; colours
/// (scene-linear Rec.709) and vectors are dvec3.
using ParamValue = std::variant<double, bool, glm::dvec3>;

/// One declared parameter: name, type, default, valid range and a one-line doc.
struct ParamSpec {
    std::string name;
    ParamType type = ParamType::Number;
    ParamValue default_value = 0.0;
    double min = -std::numeric_limits<double>::infinity();  // numbers: inclusive bounds
    double max = std::numeric_limits<double>::infinity();
    bool min_exclusive = false;   // e.g. "ns > 0"
    bool nonzero_vector = false;  // vectors: must have a length (directions)
    bool is_point = false;        // vectors: a position, which moves when the scene moves
    std::string doc;
    std::string units;  // free text: "degrees", "scene units", "" for none

    /// The expectation in words, as error messages print it: "a number >= 0".
    std::string expectation() const;
};

/// Fluent helpers so a plugin's declaration reads like a table.
ParamSpec number(std::string name, double def, double min, double max, std::string doc);
ParamSpec positive(std::string name, double def, std::string doc);  // > 0
ParamSpec color(std::string name, glm::dvec3 def, std::string doc);
ParamSpec vector(std::string name, glm::dvec3 def, std::string doc, bool nonzero = false);
ParamSpec point(std::string name, glm::dvec3 def, std::string doc);
ParamSpec flag(std::string name, bool def, std::string doc);
ParamSpec integer(std::string name, double def, double min, double max, std::string doc);

class ParamSchema {
  public:
    ParamSchema() = default;
    ParamSchema(std::initializer_list<ParamSpec> specs) : m_specs(specs) {}
    explicit ParamSchema(std::vector<ParamSpec> specs) : m_specs(std::move(specs)) {}
    /// This schema followed by `more` (shared parameter groups such as attenuation).
    ParamSchema with(const std::vector<ParamSpec>& more) const;
    const std::vector<ParamSpec>& specs() const { return m_specs; }
    const ParamSpec* find(const std::string& name) const;

  private:
    std::vector<ParamSpec> m_specs;
};

/// Validated values for every parameter of a schema (defaults filled in). Reads are typed and
/// cannot fail at render time because the set was checked against the schema on creation.
class ParamSet {
  public:
    double number(const std::string& name) const;
    bool flag(const std::string& name) const;
    glm::dvec3 vec(const std::string& name) const;
    const ParamValue& value(const std::string& name) const;
    const std::map<std::string, ParamValue>& values() const { return m_values; }
    void set_unchecked(const std::string& name, ParamValue v) { m_values[name] = std::move(v); }

  private:
    std::map<std::string, ParamValue> m_values;
};

/// Checks `given` against `schema` and fills defaults. Every error is an InputError whose
/// message starts with `where_prefix` followed by the parameter name, e.g. "scene.json:
/// /materials/red/phong/ns: expected a number >= 0, got -3". Unknown names are errors.
ParamSet validate_params(const ParamSchema& schema, const std::map<std::string, ParamValue>& given,
                         const std::string& where_prefix);

/// Formats a value for messages: "-3", "[1, 0, 0]", "true", "NaN".
std::string describe(const ParamValue& v);

}  // namespace specula
