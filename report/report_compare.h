// SPDX-License-Identifier: Apache-2.0
// Reading a report folder back (report.json is the contract) and comparing a run with an
// earlier one: `specula validate --baseline DIR` and `specula report compare OLD NEW`.
#pragma once

#include <string>
#include <vector>

#include "report/report.h"

namespace specula {

struct LoadedReport {
    ReportMeta meta;
    std::vector<CaseReport> cases;
};

/// Reads <dir>/report.json as written by write_report. InputError naming the file and, for a
/// wrong shape, the JSON pointer and what was expected ("<dir>/report.json: cannot open
/// (expected the report.json of a `specula validate` run)" when there is none).
LoadedReport read_report(const std::string& dir);

/// Marks each case of `cases` against `old`, read from `old_dir`: "new" when the baseline has no
/// such case; "regressed" when its status got worse (pass -> fail -> error) or a thresholded
/// metric of either pair grew by more than tolerance x the current threshold (mean_abs and
/// frac_over_1_255 when the current thresholds are pixel-wise; mean_difference and
/// std_ratio_error when they are statistical and the baseline's were too); "improved" when the status got better or a metric shrank by that much and none
/// grew; else "unchanged". The baseline's native preview and heat maps of every case it
/// has are copied to <out_dir>/baseline/cases/<name>/, so the new report shows old and new
/// side by side without linking outside its folder. Sets meta.baseline and each case's
/// baseline. InputError for a negative tolerance or an image that cannot be copied.
void compare_with_baseline(ReportMeta& meta, std::vector<CaseReport>& cases,
                           const LoadedReport& old, const std::string& old_dir,
                           const std::string& out_dir, double tolerance);

/// InputError unless `baseline_dir` and `out_dir` are different folders: a run writing into
/// its own baseline would overwrite the pictures it is compared with.
void check_distinct_folders(const std::string& baseline_dir, const std::string& out_dir);

}  // namespace specula
