// SPDX-License-Identifier: Apache-2.0
// report.json and write_report; the HTML side is in report_html.cpp.
#include "validation/report.h"

#include <cmath>
#include <filesystem>
#include <system_error>

#include "imaging/atomic_file.h"
#include "materials/error.h"

namespace specula {

namespace {

nlohmann::json str_or_null(const std::string& s) {
    return s.empty() ? nlohmann::json() : nlohmann::json(s);
}

nlohmann::json seconds_or_null(double s) {
    return s >= 0 && std::isfinite(s) ? nlohmann::json(s) : nlohmann::json();
}

nlohmann::json comparison_json(const Comparison& c) {
    if (!c.present) return nullptr;
    nlohmann::json j = to_json(c.metrics);
    j["thresholds"] = {{"max_mean_abs", c.thresholds.max_mean_abs},
                       {"max_frac_over_1_255", c.thresholds.max_frac_over_1_255},
                       {"reason", c.thresholds.reason}};
    j["pass"] = c.pass;
    j["heatmap"] = str_or_null(c.heatmap);
    return j;
}

nlohmann::json case_json(const CaseReport& c) {
    return {
        {"name", c.name},
        {"description", c.description},
        {"status", c.status},
        {"messages", c.messages},
        {"metrics",
         {{"native_vs_povray", comparison_json(c.native_vs_povray)},
          {"native_vs_reference", comparison_json(c.native_vs_reference)}}},
        {"timings",
         {{"native_s", seconds_or_null(c.native_s)},
          {"povray_s", seconds_or_null(c.povray_s)},
          {"povray_trace_s", seconds_or_null(c.povray_trace_s)}}},
        {"images",
         {{"native", str_or_null(c.image_native)},
          {"povray", str_or_null(c.image_povray)},
          {"reference", str_or_null(c.image_reference)},
          {"heatmap", str_or_null(c.native_vs_povray.heatmap)},
          {"heatmap_reference", str_or_null(c.native_vs_reference.heatmap)}}},
        {"previews",
         {{"native", str_or_null(c.preview_native)},
          {"povray", str_or_null(c.preview_povray)},
          {"reference", str_or_null(c.preview_reference)}}},
        {"pov", str_or_null(c.pov)},
        {"povray_log", str_or_null(c.povray_log)},
        {"reference_colorspace", str_or_null(c.reference_colorspace)},
        {"study", to_json(c.study)},
    };
}

}  // namespace

nlohmann::json report_json(const ReportMeta& meta, const std::vector<CaseReport>& cases) {
    int pass = 0, fail = 0, error = 0;
    nlohmann::json list = nlohmann::json::array();
    for (const CaseReport& c : cases) {
        pass += c.status == "pass";
        fail += c.status == "fail";
        error += c.status == "error";
        list.push_back(case_json(c));
    }
    return {
        {"meta",
         {{"specula_version", meta.specula_version},
          {"povray_version", meta.povray_version},
          {"povray_command", meta.povray_command},
          {"ocio_config", meta.ocio_config},
          {"suite_dir", meta.suite_dir},
          {"created_utc", meta.created_utc}}},
        {"summary", {{"total", cases.size()}, {"pass", pass}, {"fail", fail}, {"error", error}}},
        {"cases", list}};
}

void write_report(const std::string& dir, const ReportMeta& meta,
                  const std::vector<CaseReport>& cases) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw InputError(dir + ": cannot create report folder: " + ec.message());
    const std::filesystem::path d(dir);
    detail::write_text_atomic(
        (d / "report.json").string(),
        report_json(meta, cases).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) +
            "\n");
    detail::write_text_atomic((d / "report.html").string(), report_html(meta, cases));
}

}  // namespace specula
