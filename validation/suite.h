// SPDX-License-Identifier: Apache-2.0
// The validation suite: one folder per case (case.json, scene.json, a reference EXR), run
// natively and through POV-Ray, compared, and written into a report folder.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "materials/model/registry.h"
#include "report/report.h"
#include "validation/study.h"

namespace specula {

/// One case as stated in its case.json (docs/validation.md).
struct CaseSpec {
    std::string name, dir, description;
    std::string scene_file;            // absolute
    std::string reference_file;        // absolute
    std::string reference_colorspace;  // an OCIO colour space of the shipped config
    int spp = 1;
    Thresholds vs_povray, vs_reference;
    /// A .pov written by hand in POV-Ray's own terms for the same scene (absolute; "" = none):
    /// POV-Ray renders it too, and native must match it within vs_handwritten.
    std::string handwritten_pov;
    Thresholds vs_handwritten;
    StudySpec study;  // a parameter swept against a supersampled truth (validation/study.h)
};

/// One case.json's text (`file` names it in messages; `dir` is its folder, which names the case
/// and anchors its relative paths). InputError naming the file and JSON path on any problem.
CaseSpec parse_case(const std::string& text, const std::string& file, const std::string& dir);

/// Reads <suite>/<name>/case.json for every sub-folder holding one, sorted by name.
/// InputError naming the file and JSON path on any problem.
std::vector<CaseSpec> load_suite(const std::string& suite_dir);

/// A digest of the cases as run: FNV-1a 64 over, for each case in order, its name and every
/// regular file of its folder (relative path, size, bytes; sorted by path), plus its scene and
/// reference when they lie outside it. Shards agree on it only if they ran the same suite.
/// "fnv1a64:" and 16 hex digits.
std::string suite_digest(const std::vector<CaseSpec>& cases);

struct ValidateOptions {
    std::string suite_dir, out_dir;
    std::vector<std::string> only;  // --case NAME (repeatable); empty = all
    Shard shard;                    // --shard K/N: this share of the selection (shard.h)
    /// Cases run at once, each on its own thread with its own POV-Ray process; the report is
    /// the same as a serial run's (suite order) apart from timings. 0: one per core.
    int jobs = 1;
    bool update_references = false;
    bool specialize = true;  // false: the native renders run every stage (the off switch)
    int threads = 0;
    double povray_timeout_s = 300;
    std::string povray_binary;  // "" = $SPECULA_POVRAY, then PATH
    std::string ocio_config;    // "" = $OCIO, then the shipped config
    /// Called with the finished run just before the report is written (the baseline
    /// comparison marks the cases here, so the report is written once).
    std::function<void(ReportMeta&, std::vector<CaseReport>&)> before_report;
    /// (cases done, total, what) for progress display: called as a case starts (its name) and
    /// as it ends (the count moved on; "name: status").
    std::function<void(int, int, const std::string&)> progress;
};

struct ValidateResult {
    std::vector<CaseReport> cases;
    ReportMeta meta;
    std::string report_html, report_json;  // absolute paths
    bool all_pass() const;
};

/// Runs the suite. Problems inside a case (POV-Ray missing or failing, a missing reference)
/// become an "error" case; bad options or a bad suite throw InputError.
ValidateResult run_validation(const ValidateOptions& opts,
                              const Registry& reg = Registry::global());

}  // namespace specula
