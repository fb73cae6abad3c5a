// SPDX-License-Identifier: Apache-2.0
// A study's section of report.html (validation/study.h holds the study and its results): the
// report draws it, so that validation/ writes no HTML of its own.
#include <cstdio>
#include <sstream>

#include "report/report.h"

namespace specula {

namespace {

std::string esc(const std::string& s) {
    return html_escape(s);
}

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
}

// A row's bounds as the table shows them: "<= hi", ">= lo", "lo .. hi" or "-".
std::string bounds_text(const StudyRow& r) {
    if (r.bound_min >= 0 && r.bound >= 0) return num(r.bound_min) + " .. " + num(r.bound);
    if (r.bound_min >= 0) return "&gt;= " + num(r.bound_min);
    if (r.bound >= 0) return "&lt;= " + num(r.bound);
    return "-";
}

}  // namespace

std::string study_html(const StudyResult& s) {
    if (!s.present) return "";
    std::ostringstream h;
    h << "<div class=\"study\"><h4>Study: " << esc(s.parameter) << "</h4>\n<p>Each row at the "
      << "case's samples per pixel against the ground truth (" << esc(s.truth_value) << " at "
      << s.truth_spp << " spp, " << num(s.truth_s) << " s); POV-Ray "
      << (s.povray_args.empty() ? std::string("as the case renders it (no anti-aliasing)")
                                : "with " + esc(s.povray_args))
      << ". " << esc(s.reason) << "</p>\n<table><tr><th>row</th><th>mean abs vs truth</th>"
      << "<th>RMSE</th><th>frac &gt; 1/255</th><th>time (s)</th><th>bound</th><th>pass</th></tr>\n";
    for (const StudyRow& r : s.rows)
        h << "<tr><td>" << esc(r.name) << "</td><td>" << num(r.vs_truth.mean_abs) << "</td><td>"
          << num(r.vs_truth.rmse) << "</td><td>" << num(r.vs_truth.frac_over_1_255) << "</td><td>"
          << num(r.seconds) << "</td><td>" << bounds_text(r) << "</td><td>"
          << (r.pass ? "yes" : "<b>no</b>") << "</td></tr>\n";
    h << "</table>\n<div class=\"study-images\" style=\"display:flex;flex-wrap:wrap;gap:8px\">";
    h << "<figure><img src=\"" << esc(s.truth_preview) << "\" alt=\"ground truth\"><figcaption>"
      << "truth</figcaption></figure>";
    for (const StudyRow& r : s.rows)
        if (!r.preview.empty())
            h << "<figure><img src=\"" << esc(r.preview) << "\" alt=\"" << esc(r.name)
              << "\"><img src=\"" << esc(r.heatmap) << "\" alt=\"" << esc(r.name)
              << " difference\"><figcaption>" << esc(r.name) << "</figcaption></figure>";
    h << "</div></div>\n";
    return h.str();
}

}  // namespace specula
