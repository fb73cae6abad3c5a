// SPDX-License-Identifier: Apache-2.0
// A case's study: one scene parameter swept over its values (a texture's filter), each native
// render at the case's spp against a supersampled native ground truth, beside POV-Ray with its
// own anti-aliasing against the same truth; error and time for every row, images side by side.
// This is how the aliasing case shows what each filter buys and what it costs, and how the bump
// methods case shows how far Blinn's method is from POV-Ray's (a row kept between bounds).
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "validation/metrics.h"

namespace specula {

/// case.json "study" (docs/validation.md):
///   {"parameter": "/materials/floor/color/filter",       a JSON pointer into scene.json
///    "values": ["nearest", "mipmap", ...],               what it is set to, one row each
///    "ground_truth": {"value": "nearest", "spp": 256},   the truth: that value, supersampled
///    "povray_args": ["+A0.0", "+AM2", "+R3", "-J"],      POV-Ray's row, its AA settings
///    "max_mean_abs_vs_truth": {"mipmap": 0.04, ...},     rows that must beat a bound
///    "min_mean_abs_vs_truth": {"seed": 0.04, ...},       rows that must stay this far off
///    "reason": "why these bounds"}
struct StudySpec {
    bool present = false;
    std::string parameter;
    std::vector<std::string> values;
    std::string truth_value;
    int truth_spp = 256;
    std::vector<std::string> povray_args;
    std::map<std::string, double> max_mean_abs;  // by row name ("povray" for POV-Ray's)
    std::map<std::string, double> min_mean_abs;  // likewise: a distance that must not vanish
    std::string reason;
};

/// Reads the "study" object of `file` at JSON path `ptr`; InputError naming both.
StudySpec read_study(const nlohmann::json& j, const std::string& file, const std::string& ptr);

struct StudyRow {
    std::string name;              // the parameter's value, or "povray"
    double seconds = 0;            // render time (POV-Ray: its trace time when known, else wall)
    Metrics vs_truth;              // against the ground truth
    double bound = -1;             // max_mean_abs_vs_truth for this row; < 0: none
    double bound_min = -1;         // min_mean_abs_vs_truth for this row; < 0: none
    bool pass = true;              // within the bounds (always, without one)
    std::string message;           // why the row has no result (POV-Ray failed), else ""
    std::string preview, heatmap;  // PNGs relative to the report folder
};

struct StudyResult {
    bool present = false;
    std::string parameter, reason, povray_args, truth_value;
    int truth_spp = 0;
    double truth_s = 0;
    std::string truth_preview;
    std::vector<StudyRow> rows;
    bool pass() const;
};

nlohmann::json to_json(const StudyResult& s);

class ColorManager;
class Registry;
class TextureSource;
struct PovrayOptions;
struct RenderOptions;

/// Runs the study of the case whose scene is `scene_file`, writing its images into `dir`
/// (`rel` is that folder relative to the report). Native rows render with `ro` (its spp is the
/// case's); POV-Ray's row renders the scene as it is with `pov` plus spec.povray_args. A
/// failing row is recorded, not thrown; bad specs (a parameter the scene lacks) throw
/// InputError naming the case file.
StudyResult run_study(const StudySpec& spec, const std::string& case_file,
                      const std::string& scene_file, const std::string& dir, const std::string& rel,
                      const ColorManager& cm, const PovrayOptions& pov, const RenderOptions& ro,
                      const Registry& reg);

}  // namespace specula
