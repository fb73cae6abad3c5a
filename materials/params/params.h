// SPDX-License-Identifier: Apache-2.0
// Typed plugin parameters: the schema a plugin declares, the values a scene gives, and the one
// validation path shared by the JSON loader and the C++ builder, so both report errors alike.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>

namespace specula {

enum class ParamType { Number, Integer, Bool, Color, Vector, String, Enum };

/// What every accepted value keeps within, so that the float renderer never forms an
/// infinity or a NaN from it (README "Robustness" gives the whole bound):
/// - numbers and vector components: |x| <= 1e15, the coordinate range (kMaxCoordinate), where
///   float still resolves 1e8 steps;
/// - non-integer numbers and the length of non-zero vectors: 0 or >= 1e-15, so that a
///   quotient of an accepted coordinate by an accepted number stays <= 1e30 (float's limit is
///   3.4e38) and the value does not vanish in float (below 1.2e-38: 5e-324 became 0, and a
///   division by it an infinity);
/// - colour components: in [0, 1e6], so that a colour times a light times a coefficient times
///   the attenuation (each bounded) stays far below float's limit.
inline constexpr double kMaxMagnitude = 1e15;
inline constexpr double kMinMagnitude = 1e-15;
inline constexpr double kMaxColorComponent = 1e6;
/// The shading coefficients (ka, kd, ks) go up to this: far beyond any physical value (a
/// coefficient above 1 adds light), and small enough for the bound above.
inline constexpr double kMaxCoefficient = 1e3;

const char* to_string(ParamType t);

struct
    PatternBinding;  // materials/mapping/pattern.h: a number or colour that varies over a surface

/// A parameter value before or after validation. Numbers and integers are doubles; colours
/// (scene-linear Rec.709) and vectors are dvec3; strings and enumerations are std::string. A
/// number or colour input of a material may instead be bound to a pattern.
using ParamValue =
    std::variant<double, bool, glm::dvec3, std::string, std::shared_ptr<const PatternBinding>>;
using BindingPtr = std::shared_ptr<const PatternBinding>;

/// One declared parameter: name, type, default, valid range and a one-line doc.
struct ParamSpec {
    std::string name;
    ParamType type = ParamType::Number;
    ParamValue default_value = 0.0;
    double min = -std::numeric_limits<double>::infinity();  // numbers (vectors: each component)
    double max = std::numeric_limits<double>::infinity();
    bool min_exclusive = false;  // e.g. "ns > 0"
    bool max_exclusive = false;  // e.g. a field of view "< 180"
    /// How a missing value is handled: filled from default_value; left absent (the reader of
    /// the set derives it, see ParamSet::has); or refused.
    enum class Presence { Defaulted, Optional, Required } presence = Presence::Defaulted;
    bool nonzero_vector = false;  // vectors: must have a length (directions)
    bool is_point = false;        // vectors: a position, which moves when the scene moves
    /// Vectors: one number n stands for [n, n, n], as POV-Ray promotes a float (turbulence).
    bool promotes_number = false;
    /// Strings: a file name, resolved relative to the scene file by the loader.
    bool is_path = false;
    /// Enumerations: the accepted spellings; the first is not implied as default.
    std::vector<std::string> choices;
    /// Numbers and colours of terms: the lit colour is linear in this value, so a binding to a
    /// continuous pattern can be expressed as POV-Ray's texture_map (a blend of lit textures).
    /// False for exponents and the like, which only list patterns (checker) can carry there.
    bool blends_linearly = true;
    std::string doc;
    std::string units;  // free text after a number's range: "degrees", "" for none

    /// The expectation in words, as error messages print it: "a number >= 0".
    std::string expectation() const;
    /// The default as the docs show it: "`1`", "derived" (optional), "required".
    std::string default_text() const;
};

/// Fluent helpers so a plugin's declaration reads like a table.
ParamSpec number(std::string name, double def, double min, double max, std::string doc);
ParamSpec positive(std::string name, double def, std::string doc);  // > 0
ParamSpec color(std::string name, glm::dvec3 def, std::string doc);
/// A colour of components in [0, 1]: a share of the light, such as a mirror's kr (a mirror
/// returning more than it receives would grow as kr^level along a chain of reflections).
ParamSpec unit_color(std::string name, glm::dvec3 def, std::string doc);
/// A colour of coefficients in [0, kMaxCoefficient], such as POV-Ray's ambient colour.
ParamSpec coefficient_color(std::string name, glm::dvec3 def, std::string doc);
ParamSpec vector(std::string name, glm::dvec3 def, std::string doc, bool nonzero = false);
/// A vector of components > 0, such as a size along each axis.
ParamSpec positive_vector(std::string name, glm::dvec3 def, std::string doc);
ParamSpec point(std::string name, glm::dvec3 def, std::string doc);
ParamSpec flag(std::string name, bool def, std::string doc);
ParamSpec integer(std::string name, double def, double min, double max, std::string doc);
ParamSpec text(std::string name, std::string def, std::string doc);
ParamSpec path(std::string name, std::string doc);  // a file name; "" = none given
ParamSpec choice(std::string name, std::string def, std::vector<std::string> choices,
                 std::string doc);
/// Modifiers for the less common cases, applied to a spec in place of a setter chain.
ParamSpec with_units(ParamSpec s, std::string units);
ParamSpec optional(ParamSpec s);   // absent stays absent
ParamSpec promoting(ParamSpec s);  // a vector that also takes one number n for [n, n, n]
ParamSpec required(ParamSpec s);   // absent is an error

/// Whether values of this type are shading inputs: numbers and colours, which a material can
/// bind to a pattern and which live in its flat record of coefficients.
inline bool is_input(ParamType t) {
    return t == ParamType::Number || t == ParamType::Color;
}

/// Where a number input lives in the flat record a material is compiled into (one float).
struct NumberInput {
    std::uint16_t slot = 0;
};
/// Where a colour input lives in that record (three consecutive floats).
struct ColorInput {
    std::uint16_t slot = 0;
};

class ParamSchema {
  public:
    ParamSchema() = default;
    ParamSchema(std::initializer_list<ParamSpec> specs) : m_specs(specs) {}
    explicit ParamSchema(std::vector<ParamSpec> specs) : m_specs(std::move(specs)) {}
    /// This schema followed by `more` (shared parameter groups such as attenuation).
    ParamSchema with(const std::vector<ParamSpec>& more) const;
    const std::vector<ParamSpec>& specs() const { return m_specs; }
    const ParamSpec* find(const std::string& name) const;
    /// "ka, kd" (or "none"): the parameter names, for messages about an unknown one.
    std::string names() const;

  private:
    std::vector<ParamSpec> m_specs;
};

/// Validated values for every parameter of a schema (defaults filled in). Reads are typed and
/// cannot fail at render time because the set was checked against the schema on creation.
///
/// The number and colour parameters are also laid out as a flat record of floats, one slot
/// each (three for a colour), in schema order: a term reads them at shading time through
/// input(), from the record of the point being shaded, so that any of them can follow a
/// pattern. `base` offsets the slots when a material concatenates its terms' records.
class ParamSet {
  public:
    /// Constant reads. A parameter bound to a pattern has no constant value: reading it here
    /// is a plugin bug (std::logic_error), since the binding would be silently ignored.
    double number(const std::string& name) const;
    bool flag(const std::string& name) const;
    glm::dvec3 vec(const std::string& name) const;
    const std::string& str(const std::string& name) const;
    const ParamValue& value(const std::string& name) const;
    /// False only for an optional parameter the scene did not give.
    bool has(const std::string& name) const { return m_values.count(name) != 0; }
    /// The binding of a number or colour parameter, or nullptr when it is a constant.
    const PatternBinding* binding(const std::string& name) const;
    bool any_binding() const;
    const std::map<std::string, ParamValue>& values() const { return m_values; }
    /// Replaces a value without checking it (the rebase of points); keeps the record in step.
    void set_unchecked(const std::string& name, ParamValue v);

    /// Input handles for the shading hot path (see the class comment).
    NumberInput input(const std::string& name) const;
    ColorInput color_input(const std::string& name) const;
    /// The record: constants in place, 0 where a parameter is bound; and the slot of each input.
    const std::vector<float>& record() const { return m_record; }
    const std::map<std::string, std::uint16_t>& slots() const { return m_slots; }
    void set_base(int base) { m_base = base; }

  private:
    friend ParamSet validate_params(const ParamSchema&, const std::map<std::string, ParamValue>&,
                                    const std::string&);
    std::uint16_t slot(const std::string& name) const;
    std::map<std::string, ParamValue> m_values;
    std::map<std::string, std::uint16_t> m_slots;  // relative to m_base
    std::vector<float> m_record;
    int m_base = 0;
};

/// A use of a plugin (a term, a light, a shape, a pattern...) with validated parameters.
struct PluginUse {
    std::string type;  // registry name
    ParamSet params;
};

/// Checks `given` against `schema` and fills defaults; a number given for a colour is the
/// grey of that number (POV-Ray's promotion). Every error is an InputError whose
/// message starts with `where_prefix` followed by the parameter name, e.g. "scene.json:
/// /materials/red/phong/ns: expected a number >= 0, got -3". Unknown names are errors.
ParamSet validate_params(const ParamSchema& schema, const std::map<std::string, ParamValue>& given,
                         const std::string& where_prefix);

/// Formats a value for messages: "-3", "[1, 0, 0]", "true", "NaN", "\"text\"", "<pattern>".
std::string describe(const ParamValue& v);

}  // namespace specula
