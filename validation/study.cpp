// SPDX-License-Identifier: Apache-2.0
#include "validation/study.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "imaging/error.h"

namespace specula {

using nlohmann::json;

namespace {

[[noreturn]] void bad(const std::string& file, const std::string& ptr, const std::string& what) {
    throw InputError(file + ": " + ptr + ": " + what);
}

}  // namespace

StudySpec read_study(const json& j, const std::string& file, const std::string& ptr) {
    StudySpec s;
    s.present = true;
    if (!j.is_object()) bad(file, ptr, "expected an object");
    for (const auto& [k, v] : j.items()) {
        const std::string at = ptr + "/" + k;
        if (k == "parameter") {
            if (!v.is_string() || v.get<std::string>().empty() || v.get<std::string>()[0] != '/')
                bad(file, at,
                    "expected a JSON pointer into the scene, like \"/materials/m/color/filter\"");
            s.parameter = v.get<std::string>();
        } else if (k == "values") {
            if (!v.is_array() || v.empty()) bad(file, at, "expected a non-empty array of strings");
            for (std::size_t i = 0; i < v.size(); ++i) {
                if (!v[i].is_string()) bad(file, at + "/" + std::to_string(i), "expected a string");
                s.values.push_back(v[i].get<std::string>());
            }
        } else if (k == "ground_truth") {
            if (!v.is_object() || !v.contains("value") || !v.contains("spp") ||
                !v["value"].is_string() || !v["spp"].is_number_integer() || v.size() != 2 ||
                v["spp"].get<long long>() < 1 || v["spp"].get<long long>() > 65536)
                bad(file, at, "expected {\"value\": \"<parameter value>\", \"spp\": 1..65536}");
            s.truth_value = v["value"].get<std::string>();
            s.truth_spp = v["spp"].get<int>();
        } else if (k == "povray_args") {
            if (!v.is_array()) bad(file, at, "expected an array of POV-Ray options");
            for (std::size_t i = 0; i < v.size(); ++i) {
                const std::string o = v[i].is_string() ? v[i].get<std::string>() : "";
                // Options only (+X / -X), never a file or an ini: the study must not be a way to
                // make POV-Ray read or write elsewhere.
                if (o.size() < 2 || (o[0] != '+' && o[0] != '-') ||
                    o.find_first_of("=/\\ \"'") != std::string::npos)
                    bad(file, at + "/" + std::to_string(i),
                        "expected a POV-Ray switch like \"+A0.0\" or \"-J\"");
                s.povray_args.push_back(o);
            }
        } else if (k == "max_mean_abs_vs_truth" || k == "min_mean_abs_vs_truth") {
            if (!v.is_object()) bad(file, at, "expected {\"<row>\": bound, ...}");
            auto& bounds = k == "max_mean_abs_vs_truth" ? s.max_mean_abs : s.min_mean_abs;
            for (const auto& [row, b] : v.items()) {
                if (!b.is_number() || b.get<double>() < 0)
                    bad(file, at + "/" + row, "expected a number >= 0");
                bounds[row] = b.get<double>();
            }
        } else if (k == "reason") {
            if (!v.is_string()) bad(file, at, "expected a string");
            s.reason = v.get<std::string>();
        } else {
            bad(file, at,
                "unknown key (expected parameter, values, ground_truth, povray_args, "
                "max_mean_abs_vs_truth, min_mean_abs_vs_truth, reason)");
        }
    }
    for (const char* need : {"parameter", "values", "ground_truth"})
        if (!j.contains(need)) bad(file, ptr + "/" + need, "missing");
    for (const char* key : {"max_mean_abs_vs_truth", "min_mean_abs_vs_truth"})
        for (const auto& [row, b] :
             std::string(key) == "max_mean_abs_vs_truth" ? s.max_mean_abs : s.min_mean_abs)
            if (row != "povray" &&
                std::find(s.values.begin(), s.values.end(), row) == s.values.end())
                bad(file, ptr + "/" + key + "/" + row, "not a row (a value, or \"povray\")");
    for (const auto& [row, lo] : s.min_mean_abs)
        if (auto hi = s.max_mean_abs.find(row); hi != s.max_mean_abs.end() && hi->second < lo)
            bad(file, ptr + "/min_mean_abs_vs_truth/" + row,
                "expected a bound <= max_mean_abs_vs_truth/" + row);
    if ((!s.max_mean_abs.empty() || !s.min_mean_abs.empty()) && s.reason.empty())
        bad(file, ptr + "/reason", "bounds need a reason");
    return s;
}

bool StudyResult::pass() const {
    for (const StudyRow& r : rows)
        if (!r.pass) return false;
    return true;
}

json to_json(const StudyResult& s) {
    if (!s.present) return nullptr;
    json rows = json::array();
    for (const StudyRow& r : s.rows)
        rows.push_back({{"name", r.name},
                        {"seconds", r.seconds},
                        {"vs_truth", to_json(r.vs_truth)},
                        {"bound", r.bound >= 0 ? json(r.bound) : json(nullptr)},
                        {"bound_min", r.bound_min >= 0 ? json(r.bound_min) : json(nullptr)},
                        {"pass", r.pass},
                        {"message", r.message.empty() ? json(nullptr) : json(r.message)},
                        {"preview", r.preview},
                        {"heatmap", r.heatmap}});
    return {{"parameter", s.parameter},
            {"ground_truth",
             {{"value", s.truth_value},
              {"spp", s.truth_spp},
              {"seconds", s.truth_s},
              {"preview", s.truth_preview}}},
            {"povray_args", s.povray_args},
            {"reason", s.reason},
            {"pass", s.pass()},
            {"rows", rows}};
}

}  // namespace specula
