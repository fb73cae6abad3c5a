// SPDX-License-Identifier: Apache-2.0
// The scene file reader's walk over one JSON document (sceneio/scene_json.cpp), shared with the
// readers of pattern objects and bumps (sceneio/scene_patterns.cpp): the file name and JSON
// pointer for messages, and the typed reads every part of the format uses.
#pragma once

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "imaging/error.h"
#include "materials/mapping/bump.h"
#include "materials/model/registry.h"
#include "materials/params/binding.h"
#include "materials/params/format.h"
#include "sceneio/json_document.h"
#include "sceneio/known_names.h"

namespace specula::sceneio_detail {

// Walks one JSON document, carrying the file name and the JSON pointer for messages.
class Reader {
  public:
    Reader(std::string source, const Registry& reg) : m_src(std::move(source)), m_reg(&reg) {}

    [[noreturn]] void fail(const std::string& ptr, const std::string& what) const {
        throw InputError(m_src + ": " + (ptr.empty() ? "/" : printable(ptr, kMaxPointerShown)) +
                         ": " + what);
    }

    static std::string shown(const json& j) {
        std::string s = j.dump();
        return s.size() > 60 ? s.substr(0, 57) + "..." : s;
    }

    const json& object(const json& j, const std::string& ptr) const {
        if (!j.is_object()) fail(ptr, "expected an object, got " + shown(j));
        return j;
    }

    // Rejects keys outside `allowed`: a typo must never pass silently.
    void only_keys(const json& j, const std::string& ptr,
                   const std::vector<std::string>& allowed) const {
        for (const auto& item : j.items()) {
            if (std::find(allowed.begin(), allowed.end(), item.key()) != allowed.end()) continue;
            std::string list;
            for (const std::string& a : allowed)
                list += (list.empty() ? "" : ", ") + a;
            fail(ptr + "/" + pointer_token(item.key()),
                 "unknown key (expected one of: " + list + ")" + did_you_mean(item.key(), allowed));
        }
    }

    double number(const json& j, const std::string& ptr) const {
        if (!j.is_number()) fail(ptr, "expected a number, got " + shown(j));
        const double d = j.get<double>();
        if (!std::isfinite(d)) fail(ptr, "expected a finite number, got " + shown(j));
        return d;
    }

    int integer(const json& j, const std::string& ptr, int lo, int hi) const {
        if (!j.is_number_integer() || j.get<long long>() < lo || j.get<long long>() > hi)
            fail(ptr, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                          "], got " + shown(j));
        return j.get<int>();
    }

    glm::dvec3 vec3(const json& j, const std::string& ptr) const {
        if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() ||
            !j[2].is_number())
            fail(ptr, "expected an array of 3 numbers, got " + shown(j));
        glm::dvec3 v(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
            fail(ptr, "expected finite numbers, got " + shown(j));
        return v;
    }

    std::string string(const json& j, const std::string& ptr) const {
        if (!j.is_string()) fail(ptr, "expected a string, got " + shown(j));
        return j.get<std::string>();
    }

    // Converts the JSON values of a plugin's parameters by the types its schema declares; the
    // range checks then happen in validate_params, shared with the C++ builder. A number or
    // colour given as an object is a pattern binding.
    // `offer_pattern`: false where no pattern can carry a value (a shape's, a light's), so a
    // wrong value's message does not suggest one; an object given there still reaches
    // resolve_binding, which says why it cannot follow a pattern.
    std::map<std::string, ParamValue> params(const json& j, const std::string& ptr,
                                             const ParamSchema& schema,
                                             std::initializer_list<const char*> skip,
                                             bool offer_pattern = true) const {
        std::map<std::string, ParamValue> out;
        for (const auto& [k, v] : j.items()) {
            bool skipped = false;
            for (const char* s : skip)
                skipped = skipped || k == s;
            if (skipped) continue;
            const std::string at = ptr + "/" + pointer_token(k);
            const ParamSpec* spec = schema.find(k);
            if (!spec)
                fail(at, "unknown parameter (known: " + schema.names() + ")" +
                             did_you_mean(k, spec_names(schema)));
            out[k] = value(v, at, *spec, true, offer_pattern);
        }
        return out;
    }

    // `bindable`: an object for a number or colour is a pattern binding; false for values no
    // pattern can carry (a solid's interior).
    ParamValue value(const json& v, const std::string& at, const ParamSpec& spec,
                     bool bindable = true, bool offer_pattern = true) const {
        bindable = bindable && is_input(spec.type);
        const char* or_pattern = bindable && offer_pattern ? " or a pattern object" : "";
        if (v.is_object() && bindable) return binding(v, at, spec);
        switch (spec.type) {
            case ParamType::Bool:
                if (!v.is_boolean())
                    fail(at, std::string("expected true or false, got ") + shown(v) +
                                 (v.is_object() ? " (only numbers and colours can follow a pattern)"
                                                : ""));
                return v.get<bool>();
            case ParamType::Number:
            case ParamType::Integer:
                if (!v.is_number())
                    fail(at, "expected " + spec.expectation() + or_pattern + ", got " + shown(v));
                return v.get<double>();
            case ParamType::Color:
                if (v.is_number()) return v.get<double>();  // a grey, promoted by validation
                [[fallthrough]];
            case ParamType::Vector:
                if (v.is_number() && spec.promotes_number) return v.get<double>();  // likewise
                if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() ||
                    !v[2].is_number())
                    fail(at, "expected " + spec.expectation() + or_pattern + ", got " + shown(v));
                return glm::dvec3(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
            case ParamType::String:
            case ParamType::Enum: {
                if (!v.is_string())
                    fail(at, "expected " + spec.expectation() + ", got " + shown(v));
                std::string text = v.get<std::string>();
                if (spec.is_path) text = resolve_path(text);
                return text;
            }
        }
        fail(at, "unsupported parameter type");
    }

    // A file name relative to the scene file's folder; absolute names stay as they are.
    std::string resolve_path(const std::string& name) const {
        namespace fs = std::filesystem;
        if (name.empty() || fs::path(name).is_absolute()) return name;
        return (fs::path(m_src).parent_path() / name).lexically_normal().string();
    }

    std::vector<TransformStep> transform(const json& j, const std::string& ptr) const {
        steps_array(j, ptr);
        std::vector<TransformStep> steps;
        for (std::size_t i = 0; i < j.size(); ++i)
            steps.push_back(step(j[i], ptr + "/" + std::to_string(i), false));
        return steps;
    }

    void steps_array(const json& j, const std::string& ptr) const {
        if (!j.is_array())
            fail(ptr,
                 "expected an array of steps like {\"translate\": [x, y, z]}, got " + shown(j));
    }

    // One placement step; `warps`: a pattern's, where a "warp" step is read by the caller.
    TransformStep step(const json& j, const std::string& at, bool warps) const {
        const char* kinds = warps ? "translate, rotate, scale, matrix or warp"
                                  : "translate, rotate, scale or matrix";
        const json& s = object(j, at);
        if (s.size() != 1) fail(at, std::string("expected one key: ") + kinds);
        const std::string k = s.begin().key();
        const json& v = s.begin().value();
        const std::string vat = at + "/" + pointer_token(k);
        TransformStep step;
        if (k == "translate") {
            step.kind = TransformStep::Kind::Translate;
            step.v = vec3(v, vat);
        } else if (k == "rotate") {
            step.kind = TransformStep::Kind::Rotate;
            step.v = vec3(v, vat);
        } else if (k == "scale") {
            step.kind = TransformStep::Kind::Scale;
            step.v = v.is_number() ? glm::dvec3(number(v, vat)) : vec3(v, vat);
            if (step.v.x == 0 || step.v.y == 0 || step.v.z == 0)
                fail(vat, "expected non-zero scale factors, got " + shown(v));
        } else if (k == "matrix") {
            if (!v.is_array() || v.size() != 12)
                fail(vat, "expected 12 numbers (POV-Ray's matrix layout), got " + shown(v));
            step.kind = TransformStep::Kind::Matrix;
            for (int e = 0; e < 12; ++e)
                step.m[e] = number(v[e], vat + "/" + std::to_string(e));
        } else {
            fail(at + "/" + pointer_token(k),
                 std::string("unknown step (expected ") + kinds +
                     (k == "warp" ? "; a warp belongs to a pattern's transform)" : ")"));
        }
        return step;
    }

    Mapping mapping(const json& j, const std::string& ptr) const {
        const std::string m = string(j, ptr);
        if (m != "solid" && m != "uv") fail(ptr, "expected \"solid\" or \"uv\", got " + shown(j));
        return m == "uv" ? Mapping::UV : Mapping::Solid;
    }

    // The scene's own keys of one group (materials/model/scene_schema.h), typed and validated
    // by its schema; `skip` are the group's keys that are not values (objects, arrays).
    ParamSet group(const json& j, const std::string& ptr, const ParamSchema& schema,
                   std::initializer_list<const char*> skip = {}) const {
        object(j, ptr);
        std::vector<std::string> keys;
        for (const ParamSpec& s : schema.specs())
            keys.push_back(s.name);
        keys.insert(keys.end(), skip.begin(), skip.end());
        only_keys(j, ptr, keys);
        return validate_params(schema, params(j, ptr, schema, skip), m_src + ": " + ptr + "/");
    }

    // {"pattern": name, "map": [...], "transform": [...], "mapping": "solid"|"uv", params...}
    BindingPtr binding(const json& j, const std::string& ptr, const ParamSpec& target) const;
    // A pattern object as written; a map output that is itself a pattern object is a
    // sub-pattern (POV-Ray's pigment_map entry), read the same way.
    BindingRequest request(const json& j, const std::string& ptr, const ParamSpec& target) const;
    // A pattern's "transform": its steps and its turbulence warps, into `req`.
    void pattern_transform(const json& j, const std::string& ptr, BindingRequest& req) const;
    // {"pattern": name, "bump_size": A, "method": "blinn"|"povray", "step": h, "transform": [...],
    //  "mapping": "solid"|"uv", "slope_map": [[value, [height, slope]], ...], "normal_map": ...,
    //  the pattern's own parameters}
    BumpPtr bump(const json& j, const std::string& ptr) const;
    BumpRequest bump_request(const json& j, const std::string& ptr) const;

    const std::string& source() const { return m_src; }

  private:
    std::string m_src;
    const Registry* m_reg;
};

}  // namespace specula::sceneio_detail
