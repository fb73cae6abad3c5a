// SPDX-License-Identifier: Apache-2.0
// The validation report: report.json for machines and a self-contained report.html for
// people (a flip/zoom viewer per case, heat maps on a stated scale, filters), failures and
// errors first, then the cases closest to their thresholds.
#pragma once

#include <string>
#include <vector>

#include "validation/metrics.h"
#include "validation/shard.h"
#include "validation/study.h"

namespace specula {

/// A case passes a comparison when no pixel is non-finite and every pair of limits it gives
/// holds: pixel-wise, mean_abs <= max_mean_abs and frac_over_1_255 <= max_frac_over_1_255;
/// statistical, mean_difference <= max_mean_difference and std_ratio_error <=
/// max_std_ratio_error (ImageStatistics). At least one pair is given. `reason` says why these
/// values.
struct Thresholds {
    double max_mean_abs = 1e-3;
    double max_frac_over_1_255 = 1e-3;
    std::string reason;
    bool pixelwise = true;     // max_mean_abs and max_frac_over_1_255 are given
    bool statistical = false;  // max_mean_difference and max_std_ratio_error are given
    double max_mean_difference = 0;
    double max_std_ratio_error = 0;
};

/// One image pair of a case; ignored unless `present`.
struct Comparison {
    bool present = false;
    Metrics metrics;
    Thresholds thresholds;
    /// Of native (a) and the other image (b); measured only when thresholds.statistical.
    ImageStatistics statistics;
    bool pass = false;
    // Relative to the report folder: the false-colour heat map (white at heatmap_scale), the
    // mask of pixels over 1/255 and the signed linear difference a - b as float EXR.
    std::string heatmap, mask, diff_exr;
    double heatmap_scale = 0;  // linear max-channel |a - b| drawn white; 0: unknown
};

/// One thresholded metric of this run against the same metric of a baseline run.
struct MetricChange {
    std::string pair;  // "native_vs_povray" | "native_vs_reference"
    /// "mean_abs" | "frac_over_1_255" (pixel-wise) | "mean_difference" | "std_ratio_error"
    std::string metric;
    double old_value = 0, new_value = 0, limit = 0;
    bool worse = false;  // new - old > tolerance * limit
};

/// A case of this run as seen from a baseline run (ReportMeta::baseline).
struct BaselineCase {
    std::string change;  // "regressed" | "improved" | "unchanged" | "new"; "" = no baseline
    std::string old_status;
    double old_margin = 0;  // NaN when the old case had no comparison
    std::vector<MetricChange> metrics;
    // The baseline's own pictures, copied into this report folder (relative; "" if absent).
    std::string preview_native, heatmap, heatmap_reference;
    double heatmap_scale = 0, heatmap_reference_scale = 0;  // of those heat maps; 0: unknown
};

struct CaseReport {
    std::string name, description;
    std::string status;                 // "pass" | "fail" | "error"
    std::vector<std::string> messages;  // why it failed or errored, human sentences
    Comparison native_vs_povray, native_vs_reference;
    /// Native against POV-Ray rendering a hand-written .pov of the same scene (not Specula's
    /// export), so that a mapping mistake made alike in renderer and exporter shows.
    Comparison native_vs_handwritten;
    double native_s = 0, povray_s = 0, povray_trace_s = -1;  // < 0: unknown
    // Paths relative to the report folder; "" when absent.
    std::string image_native, image_povray, image_reference, pov;  // EXR / .pov
    std::string image_handwritten, pov_handwritten;  // the hand-written scene and its render
    std::string preview_native, preview_povray, preview_reference;  // sRGB PNGs for the HTML
    std::string povray_log, reference_colorspace;
    std::string pixels;  // pixels.js: linear values for the viewer's pointer read-out
    StudyResult study;   // present for cases with a study
    BaselineCase baseline;
};

/// The earlier run this one was compared with (`--baseline`, `specula report compare`).
struct BaselineInfo {
    bool present = false;
    std::string dir, created_utc, specula_version;
    /// A metric regresses when it grows by more than tolerance x its threshold.
    double tolerance = 0.1;
    int regressed = 0, improved = 0;
    std::vector<std::string> missing;  // cases of the baseline absent from this run
};

/// What a run was asked to do. The shards of one run agree on all of it but `shard`, and
/// `specula report merge` refuses any that do not (report/report_merge.h).
struct RunInfo {
    bool present = false;  // false only for reports written before runs were recorded
    /// Digest of every file of the selected cases' folders (validation/suite.h).
    std::string suite_digest;
    std::vector<std::string> selection;  // the run's cases in suite order, before sharding
    bool specialize = true, update_references = false;
    Shard shard;  // {1, 1}: the whole selection
    /// Stopped by a signal: the report holds the cases that finished before it, no others.
    bool interrupted = false;
};

struct ReportMeta {
    std::string specula_version, povray_version, povray_command, ocio_config, suite_dir,
        created_utc;
    RunInfo run;
    BaselineInfo baseline;
};

/// How much of its thresholds a comparison uses: the largest of value / limit over the limits
/// it gives (mean_abs / max_mean_abs and frac_over_1_255 / max_frac_over_1_255;
/// mean_difference / max_mean_difference and std_ratio_error / max_std_ratio_error), 0 / 0
/// counting 0, x / 0 with x > 0 and any non-finite pixel +inf. Above 1 the comparison fails;
/// NaN when not present.
double threshold_use(const Comparison& c);

/// The case's margin as the report shows it: the largest threshold_use of its comparisons,
/// NaN when it has none (an error before anything was compared).
double case_margin(const CaseReport& c);

/// The family of a case: its name up to the first '_' ("tex_checker" -> "tex"), else the name.
std::string case_family(const std::string& name);

/// The report order: errors, then failures, then passes; within each, the largest margin
/// first (cases without one last); ties keep their input order.
std::vector<const CaseReport*> report_order(const std::vector<CaseReport>& cases);

/// The report.json document (see write_report). Empty strings and unknown timings are null.
nlohmann::json report_json(const ReportMeta& meta, const std::vector<CaseReport>& cases);

/// The report.html text: inline CSS and script, no network, every string HTML-escaped.
std::string report_html(const ReportMeta& meta, const std::vector<CaseReport>& cases);

/// A study's section of a case (validation/study.h): a table (row, error, time, bound) and the
/// images side by side, every string HTML-escaped; "" when there is no study.
std::string study_html(const StudyResult& s);

/// Text made safe for HTML and XML 1.0 content and attribute values (& < > " '); control
/// characters other than tab and newline, which XML cannot carry, become spaces.
std::string html_escape(const std::string& s);

/// Writes <dir>/report.json, <dir>/report.html and the shared <dir>/colorbar.png, each
/// atomically (temp + rename); creates `dir` if needed. Throws
/// InputError("<path>: cannot write file: <why>") if unwritable.
/// report.json: {"meta": {..., "run": null | {"suite_digest", "selection", "specialize",
///   "update_references", "shard": null | {"index", "count"}},
///   "baseline": null | {"dir", "created_utc", "specula_version",
///   "tolerance", "regressed", "improved", "missing"}},
///   "summary": {"total","pass","fail","error"}, "cases": [{
///   "name", "family", "description", "status", "messages", "margin" (null: none),
///   "metrics": {"native_vs_povray": {<to_json(Metrics)>, "thresholds": {["max_mean_abs",
///               "max_frac_over_1_255",] ["max_mean_difference", "max_std_ratio_error",]
///               "reason"} (the pairs it gives), "statistics": <to_json(ImageStatistics)> |
///               null (null unless the thresholds are statistical), "pass", "heatmap",
///               "mask", "diff_exr", "heatmap_scale", "threshold_use"} | null,
///               "native_vs_reference": ... | null, "native_vs_handwritten": ... | null},
///   "timings": {"native_s", "povray_s", "povray_trace_s"},
///   "images": {"native", "povray", "reference", "heatmap", "heatmap_reference"},
///   "previews": {"native", "povray", "reference"}, "pixels",
///   "pov", "povray_log", "reference_colorspace",
///   "baseline": null | {"change", "old_status", "old_margin", "metrics": [{"pair", "metric",
///               "old", "new", "limit", "worse"}], "preview_native", "heatmap", "heatmap_scale",
///               "heatmap_reference", "heatmap_reference_scale"}}]}
/// Cases keep their input (suite) order, so two runs' files diff line by line.
void write_report(const std::string& dir, const ReportMeta& meta,
                  const std::vector<CaseReport>& cases);

}  // namespace specula
