// SPDX-License-Identifier: Apache-2.0
// Benchmark manifests (bench/scenes/<name>/bench.json, docs/benchmark.md) -> BenchSceneSpec.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "benchmark/bench.h"
#include "imaging/error.h"
#include "imaging/input_file.h"
#include "imaging/suggest.h"

namespace specula {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json read_json(const fs::path& p) {
    check_input_file(p.string(), "benchmark file", kMaxJsonFileBytes);
    std::ifstream in(p, std::ios::binary);
    if (!in) throw InputError(p.string() + ": cannot open");
    std::ostringstream s;
    s << in.rdbuf();
    json j = json::parse(s.str(), nullptr, false);
    if (j.is_discarded()) throw InputError(p.string() + ": not valid JSON");
    return j;
}

[[noreturn]] void bad(const std::string& file, const std::string& ptr, const std::string& what) {
    throw InputError(file + ": " + ptr + ": expected " + what);
}

int positive_int(const json& v, const std::string& file, const std::string& ptr, int max) {
    if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > max)
        bad(file, ptr, "an integer in [1, " + std::to_string(max) + "]");
    return v.get<int>();
}

std::vector<json> int_values(const json& v, const std::string& file, const std::string& ptr,
                             int max, bool square) {
    if (!v.is_array() || v.empty()) bad(file, ptr, "a non-empty array of integers");
    std::vector<json> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string at = ptr + "/" + std::to_string(i);
        const int n = positive_int(v[i], file, at, max);
        const int r = int(std::lround(std::sqrt(double(n))));
        // POV-Ray's matching setting traces an n x n grid: only squares have a match.
        if (square && r * r != n) bad(file, at, "a perfect square (1, 4, 9, 16, ...)");
        out.push_back(n);
    }
    return out;
}

// Adaptive sampling's targets: numbers in (0, 1], render's --error-target; or objects
// {"target": E, "spp": N, "area_samples": M}, the target with a first net of N samples
// (render's --spp) and M x M samples on every area light, each optional but the target.
std::vector<json> target_values(const json& v, const std::string& file, const std::string& ptr,
                                bool area_lights) {
    if (!v.is_array() || v.empty())
        bad(file, ptr, "a non-empty array of numbers or {\"target\": ...} objects");
    const auto target = [&](const json& t, const std::string& at) {
        if (!t.is_number() || !(t.get<double>() > 0) || t.get<double>() > 1)
            bad(file, at, "a number in (0, 1]");
    };
    for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string at = ptr + "/" + std::to_string(i);
        if (!v[i].is_object()) {
            target(v[i], at);
            continue;
        }
        if (!v[i].contains("target")) bad(file, at + "/target", "a number in (0, 1] (missing)");
        for (const auto& [k, x] : v[i].items()) {
            if (k == "target") {
                target(x, at + "/target");
            } else if (k == "spp") {
                const bool ok =
                    x.is_number_integer() && x.get<long long>() >= 1 && x.get<long long>() <= 65536;
                if (!ok) bad(file, at + "/spp", "an integer in [1, 65536]");
            } else if (k == "area_samples") {
                const bool ok =
                    x.is_number_integer() && x.get<long long>() >= 1 && x.get<long long>() <= 64;
                if (!ok) bad(file, at + "/area_samples", "an integer in [1, 64]");
                if (!area_lights) bad(file, at + "/area_samples", "a scene with an area light");
            } else {
                bad(file, at + "/" + k, "one of target, spp, area_samples (unknown key)");
            }
        }
    }
    return std::vector<json>(v.begin(), v.end());
}

}  // namespace

std::vector<BenchSceneSpec> load_bench_suite(const std::string& dir,
                                             const std::vector<std::string>& only) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw InputError(dir + ": not a folder (expected a benchmark suite, e.g. bench/scenes)");
    std::vector<BenchSceneSpec> out;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const fs::path manifest = entry.path() / "bench.json";
        if (!entry.is_directory() || !fs::is_regular_file(manifest)) continue;
        BenchSceneSpec s;
        s.name = entry.path().filename().string();
        if (!only.empty() && std::find(only.begin(), only.end(), s.name) == only.end()) continue;
        s.dir = fs::absolute(entry.path()).lexically_normal().string();
        s.manifest = (fs::path(s.dir) / "bench.json").string();
        const std::string& f = s.manifest;
        const json j = read_json(manifest);
        if (!j.is_object()) bad(f, "/", "an object");
        for (const auto& [k, v] : j.items())
            if (k != "description" && k != "scene" && k != "knobs" && k != "parameters" &&
                k != "reference")
                bad(f, "/" + k,
                    "one of description, scene, knobs, parameters, reference (unknown key)");
        s.description = j.value("description", "");
        if (!j.contains("scene") || !j["scene"].is_string()) bad(f, "/scene", "a file name");
        s.scene_file = (fs::path(s.dir) / j["scene"].get<std::string>()).lexically_normal();
        const json scene = read_json(s.scene_file);
        const json img = scene.value("image", json::object());
        s.width = img.value("width", 0);
        s.height = img.value("height", 0);
        if (s.width < 1 || s.height < 1) bad(s.scene_file, "/image", "a width and a height");
        const json lights = scene.value("lights", json::array());
        for (std::size_t i = 0; i < lights.size(); ++i)
            if (lights[i].value("type", "") == "area")
                s.area_lights.push_back("/lights/" + std::to_string(i));

        const json knobs = j.value("knobs", json::object());
        if (!knobs.is_object()) bad(f, "/knobs", "an object");
        for (const auto& [k, v] : knobs.items())
            if (k != "spp" && k != "area_samples" && k != "error_target")
                bad(f, "/knobs/" + k,
                    "spp, area_samples or error_target (other knobs go in /parameters)");
        // In a fixed order (the object's keys come sorted): samples per pixel first.
        for (const char* k : {"spp", "area_samples", "error_target"}) {
            if (!knobs.contains(k)) continue;
            const json& v = knobs[k];
            BenchKnob kn;
            kn.name = k;
            if (std::string(k) == "spp") {
                kn.kind = KnobKind::Spp;
                kn.values = int_values(v, f, "/knobs/spp", 65536, true);
            } else if (std::string(k) == "error_target") {
                kn.kind = KnobKind::ErrorTarget;
                kn.values = target_values(v, f, "/knobs/error_target", !s.area_lights.empty());
                kn.povray = false;  // POV-Ray's adaptive anti-aliasing is another knob
            } else {
                kn.kind = KnobKind::AreaSamples;
                kn.values = int_values(v, f, "/knobs/area_samples", 64, false);
                if (s.area_lights.empty())
                    bad(f, "/knobs/area_samples",
                        "a scene with an area light (" + s.scene_file + " has none)");
            }
            s.knobs.push_back(kn);
        }
        const json params = j.value("parameters", json::array());
        if (!params.is_array()) bad(f, "/parameters", "an array");
        for (std::size_t i = 0; i < params.size(); ++i) {
            const std::string at = "/parameters/" + std::to_string(i);
            const json& p = params[i];
            BenchKnob kn;
            kn.kind = KnobKind::Parameter;
            if (!p.is_object() || !p.contains("name") || !p["name"].is_string())
                bad(f, at + "/name", "a knob name");
            kn.name = p["name"];
            if (!p.contains("set") || !p["set"].is_array() || p["set"].empty())
                bad(f, at + "/set", "a non-empty array of JSON pointers into the scene");
            for (std::size_t k = 0; k < p["set"].size(); ++k) {
                const json& ptr = p["set"][k];
                const std::string pat = at + "/set/" + std::to_string(k);
                if (!ptr.is_string()) bad(f, pat, "a JSON pointer");
                try {
                    if (!scene.contains(json::json_pointer(ptr.get<std::string>())))
                        bad(f, pat,
                            "a value of " + s.scene_file + " (nothing at " +
                                ptr.get<std::string>() + ")");
                } catch (const json::exception&) {
                    bad(f, pat, "a JSON pointer (/key/0/...)");
                }
                kn.pointers.push_back(ptr);
            }
            if (!p.contains("values") || !p["values"].is_array() || p["values"].empty())
                bad(f, at + "/values", "a non-empty array of values");
            kn.values.assign(p["values"].begin(), p["values"].end());
            kn.povray = p.value("povray", true);
            s.knobs.push_back(kn);
        }
        if (s.knobs.empty()) bad(f, "/knobs", "at least one knob");

        const json ref = j.value("reference", json::object());
        if (!ref.is_object()) bad(f, "/reference", "an object");
        if (ref.contains("spp"))
            s.ref_spp = int_values(json::array({ref["spp"]}), f, "/reference/spp", 65536, false)[0]
                            .get<int>();
        if (s.ref_spp < 4) bad(f, "/reference/spp", "at least 4 (its convergence check is spp/4)");
        if (ref.contains("area_samples"))
            s.ref_area_samples =
                positive_int(ref["area_samples"], f, "/reference/area_samples", 64);
        if (ref.contains("set")) {
            if (!ref["set"].is_object()) bad(f, "/reference/set", "an object POINTER -> value");
            for (const auto& [ptr, v] : ref["set"].items())
                s.ref_overrides.push_back({ptr, v});
        }
        out.push_back(std::move(s));
    }
    // By name, or in the order --scene named them.
    const auto rank = [&](const BenchSceneSpec& s) {
        return std::find(only.begin(), only.end(), s.name) - only.begin();
    };
    std::sort(out.begin(), out.end(), [&](const BenchSceneSpec& a, const BenchSceneSpec& b) {
        return only.empty() ? a.name < b.name : rank(a) < rank(b);
    });
    for (const std::string& n : only)
        if (std::none_of(out.begin(), out.end(),
                         [&](const BenchSceneSpec& s) { return s.name == n; })) {
            // The folders are listed apart from the loop above, which skips the others.
            std::vector<std::string> names;
            for (const auto& entry : fs::directory_iterator(dir))
                if (entry.is_directory() && fs::is_regular_file(entry.path() / "bench.json"))
                    names.push_back(entry.path().filename().string());
            std::sort(names.begin(), names.end());
            std::string list;
            for (const std::string& m : names)
                list += (list.empty() ? "" : ", ") + m;
            throw InputError(
                dir + ": no benchmark scene '" + n + "' (expected a folder with a bench.json)" +
                did_you_mean(n, names, '\'') + "; scenes: " + (list.empty() ? "none" : list));
        }
    if (out.empty()) throw InputError(dir + ": no benchmark scene (no <name>/bench.json)");
    return out;
}

}  // namespace specula
