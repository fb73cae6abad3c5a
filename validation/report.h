// SPDX-License-Identifier: Apache-2.0
// The validation report: report.json for machines and a self-contained report.html for
// people, failures and errors first.
#pragma once

#include <string>
#include <vector>

#include "validation/metrics.h"
#include "validation/study.h"

namespace specula {

/// A case passes a comparison when mean_abs <= max_mean_abs, frac_over_1_255 <=
/// max_frac_over_1_255 and no pixel is non-finite. `reason` says why these values.
struct Thresholds {
    double max_mean_abs = 1e-3;
    double max_frac_over_1_255 = 1e-3;
    std::string reason;
};

/// One image pair of a case; ignored unless `present`.
struct Comparison {
    bool present = false;
    Metrics metrics;
    Thresholds thresholds;
    bool pass = false;
    std::string heatmap;  // PNG, relative to the report folder
};

struct CaseReport {
    std::string name, description;
    std::string status;                 // "pass" | "fail" | "error"
    std::vector<std::string> messages;  // why it failed or errored, human sentences
    Comparison native_vs_povray, native_vs_reference;
    double native_s = 0, povray_s = 0, povray_trace_s = -1;  // < 0: unknown
    // Paths relative to the report folder; "" when absent.
    std::string image_native, image_povray, image_reference, pov;   // EXR / .pov
    std::string preview_native, preview_povray, preview_reference;  // sRGB PNGs for the HTML
    std::string povray_log, reference_colorspace;
    StudyResult study;  // present for cases with a study
};

struct ReportMeta {
    std::string specula_version, povray_version, povray_command, ocio_config, suite_dir,
        created_utc;
};

/// The report.json document (see write_report). Empty strings and unknown timings are null.
nlohmann::json report_json(const ReportMeta& meta, const std::vector<CaseReport>& cases);

/// The report.html text: inline CSS, no scripts, every string HTML-escaped.
std::string report_html(const ReportMeta& meta, const std::vector<CaseReport>& cases);

/// Writes <dir>/report.json and <dir>/report.html, each atomically (temp + rename); creates
/// `dir` if needed. Throws InputError("<path>: cannot write file: <why>") if unwritable.
/// report.json: {"meta": {...}, "summary": {"total","pass","fail","error"}, "cases": [{
///   "name", "description", "status", "messages",
///   "metrics": {"native_vs_povray": {<to_json(Metrics)>, "thresholds": {...}, "pass",
///               "heatmap"} | null, "native_vs_reference": ... | null},
///   "timings": {"native_s", "povray_s", "povray_trace_s"},
///   "images": {"native", "povray", "reference", "heatmap", "heatmap_reference"},
///   "previews": {"native", "povray", "reference"},
///   "pov", "povray_log", "reference_colorspace"}]}
void write_report(const std::string& dir, const ReportMeta& meta,
                  const std::vector<CaseReport>& cases);

}  // namespace specula
