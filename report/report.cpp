// SPDX-License-Identifier: Apache-2.0
// report.json and write_report; the HTML side is in report_html.cpp.
#include "report/report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <system_error>

#include "imaging/atomic_file.h"
#include "imaging/error.h"
#include "imaging/image_io.h"
#include "validation/diff_images.h"

namespace specula {

namespace {

nlohmann::json str_or_null(const std::string& s) {
    return s.empty() ? nlohmann::json() : nlohmann::json(s);
}

nlohmann::json seconds_or_null(double s) {
    return s >= 0 && std::isfinite(s) ? nlohmann::json(s) : nlohmann::json();
}

nlohmann::json finite_or_null(double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

// Heat-map scales: 0 means unknown.
nlohmann::json positive_or_null(double v) {
    return v > 0 && std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

nlohmann::json comparison_json(const Comparison& c) {
    if (!c.present) return nullptr;
    nlohmann::json j = to_json(c.metrics);
    // The pairs the case gave and only those, as in case.json: a limit that does not apply
    // is not written as if it did.
    const Thresholds& t = c.thresholds;
    nlohmann::json& tj = j["thresholds"] = nlohmann::json::object();
    if (t.pixelwise) {
        tj["max_mean_abs"] = t.max_mean_abs;
        tj["max_frac_over_1_255"] = t.max_frac_over_1_255;
    }
    if (t.statistical) {
        tj["max_mean_difference"] = t.max_mean_difference;
        tj["max_std_ratio_error"] = t.max_std_ratio_error;
    }
    tj["reason"] = t.reason;
    j["statistics"] = t.statistical ? to_json(c.statistics) : nlohmann::json();
    j["pass"] = c.pass;
    j["heatmap"] = str_or_null(c.heatmap);
    j["mask"] = str_or_null(c.mask);
    j["diff_exr"] = str_or_null(c.diff_exr);
    j["heatmap_scale"] = positive_or_null(c.heatmap_scale);
    j["threshold_use"] = finite_or_null(threshold_use(c));
    return j;
}

nlohmann::json baseline_case_json(const BaselineCase& b) {
    if (b.change.empty()) return nullptr;
    nlohmann::json metrics = nlohmann::json::array();
    for (const MetricChange& m : b.metrics)
        metrics.push_back({{"pair", m.pair},
                           {"metric", m.metric},
                           {"old", finite_or_null(m.old_value)},
                           {"new", finite_or_null(m.new_value)},
                           {"limit", m.limit},
                           {"worse", m.worse}});
    return {{"change", b.change},
            {"old_status", str_or_null(b.old_status)},
            {"old_margin", finite_or_null(b.old_margin)},
            {"metrics", metrics},
            {"preview_native", str_or_null(b.preview_native)},
            {"heatmap", str_or_null(b.heatmap)},
            {"heatmap_scale", positive_or_null(b.heatmap_scale)},
            {"heatmap_reference", str_or_null(b.heatmap_reference)},
            {"heatmap_reference_scale", positive_or_null(b.heatmap_reference_scale)}};
}

nlohmann::json baseline_meta_json(const BaselineInfo& b) {
    if (!b.present) return nullptr;
    return {{"dir", b.dir},
            {"created_utc", b.created_utc},
            {"specula_version", b.specula_version},
            {"tolerance", b.tolerance},
            {"regressed", b.regressed},
            {"improved", b.improved},
            {"missing", b.missing}};
}

nlohmann::json run_json(const RunInfo& r) {
    if (!r.present) return nullptr;
    return {{"suite_digest", r.suite_digest},
            {"selection", r.selection},
            {"specialize", r.specialize},
            {"update_references", r.update_references},
            {"interrupted", r.interrupted},
            {"shard", r.shard.whole()
                          ? nlohmann::json()
                          : nlohmann::json{{"index", r.shard.index}, {"count", r.shard.count}}}};
}

nlohmann::json case_json(const CaseReport& c) {
    return {
        {"name", c.name},
        {"family", case_family(c.name)},
        {"description", c.description},
        {"status", c.status},
        {"messages", c.messages},
        {"margin", finite_or_null(case_margin(c))},
        {"metrics",
         {{"native_vs_povray", comparison_json(c.native_vs_povray)},
          {"native_vs_reference", comparison_json(c.native_vs_reference)},
          {"native_vs_handwritten", comparison_json(c.native_vs_handwritten)}}},
        {"timings",
         {{"native_s", seconds_or_null(c.native_s)},
          {"povray_s", seconds_or_null(c.povray_s)},
          {"povray_trace_s", seconds_or_null(c.povray_trace_s)}}},
        {"images",
         {{"native", str_or_null(c.image_native)},
          {"povray", str_or_null(c.image_povray)},
          {"reference", str_or_null(c.image_reference)},
          {"handwritten", str_or_null(c.image_handwritten)},
          {"heatmap", str_or_null(c.native_vs_povray.heatmap)},
          {"heatmap_reference", str_or_null(c.native_vs_reference.heatmap)}}},
        {"previews",
         {{"native", str_or_null(c.preview_native)},
          {"povray", str_or_null(c.preview_povray)},
          {"reference", str_or_null(c.preview_reference)}}},
        {"pov", str_or_null(c.pov)},
        {"pov_handwritten", str_or_null(c.pov_handwritten)},
        {"povray_log", str_or_null(c.povray_log)},
        {"reference_colorspace", str_or_null(c.reference_colorspace)},
        {"pixels", str_or_null(c.pixels)},
        {"baseline", baseline_case_json(c.baseline)},
        {"study", to_json(c.study)},
    };
}

// Errors first (nothing was compared), then failures, then passes.
int status_rank(const std::string& s) {
    return s == "error" ? 0 : s == "fail" ? 1 : s == "pass" ? 2 : 0;
}

}  // namespace

double threshold_use(const Comparison& c) {
    if (!c.present) return std::numeric_limits<double>::quiet_NaN();
    constexpr double kInf = std::numeric_limits<double>::infinity();
    if (c.metrics.nonfinite > 0) return kInf;
    auto use = [&](double value, double limit) {
        if (!(value > 0)) return value == 0 ? 0.0 : kInf;  // NaN counts as over
        return limit > 0 ? value / limit : kInf;
    };
    const Thresholds& t = c.thresholds;
    double u = 0;
    if (t.pixelwise)
        u = std::max({u, use(c.metrics.mean_abs, t.max_mean_abs),
                      use(c.metrics.frac_over_1_255, t.max_frac_over_1_255)});
    if (t.statistical)
        u = std::max({u, use(c.statistics.mean_difference, t.max_mean_difference),
                      use(c.statistics.std_ratio_error, t.max_std_ratio_error)});
    return u;
}

double case_margin(const CaseReport& c) {
    double m = std::numeric_limits<double>::quiet_NaN();
    for (const Comparison* cmp :
         {&c.native_vs_povray, &c.native_vs_reference, &c.native_vs_handwritten})
        if (cmp->present)
            m = std::isnan(m) ? threshold_use(*cmp) : std::max(m, threshold_use(*cmp));
    return m;
}

std::string case_family(const std::string& name) {
    const auto u = name.find('_');
    return u == std::string::npos || u == 0 ? name : name.substr(0, u);
}

std::vector<const CaseReport*> report_order(const std::vector<CaseReport>& cases) {
    std::vector<const CaseReport*> order;
    for (const auto& c : cases)
        order.push_back(&c);
    std::stable_sort(order.begin(), order.end(), [](const CaseReport* a, const CaseReport* b) {
        const int ra = status_rank(a->status), rb = status_rank(b->status);
        if (ra != rb) return ra < rb;
        const double ma = case_margin(*a), mb = case_margin(*b);
        if (std::isnan(mb)) return !std::isnan(ma);
        return !std::isnan(ma) && ma > mb;
    });
    return order;
}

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
          {"created_utc", meta.created_utc},
          {"run", run_json(meta.run)},
          {"baseline", baseline_meta_json(meta.baseline)}}},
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
    // One colour bar for every heat map: the maps differ only in the scale their legend states.
    write_png8((d / "colorbar.png").string(), heatmap_colorbar(256, 12));
    detail::write_text_atomic((d / "report.html").string(), report_html(meta, cases));
}

}  // namespace specula
