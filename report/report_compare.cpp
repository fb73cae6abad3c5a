// SPDX-License-Identifier: Apache-2.0
#include "report/report_compare.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <vector>

#include <nlohmann/json.hpp>

#include "imaging/error.h"
#include "imaging/input_file.h"
#include "report/report_paths.h"

namespace specula {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A reader of one JSON document that names the file and pointer of every shape error.
struct Reader {
    std::string file;

    [[noreturn]] void bad(const std::string& ptr, const std::string& what) const {
        throw InputError(file + ": " + ptr + ": " + what);
    }
    const json& at(const json& j, const std::string& ptr, const char* key) const {
        if (!j.is_object()) bad(ptr, "expected an object");
        if (!j.contains(key)) bad(ptr + "/" + key, "missing");
        return j.at(key);
    }
    std::string str(const json& j, const std::string& ptr, const char* key) const {
        const json& v = at(j, ptr, key);
        if (v.is_null()) return "";
        if (!v.is_string()) bad(ptr + "/" + key, "expected a string or null");
        return v.get<std::string>();
    }
    // Numbers; null reads as `if_null` (the writer's spelling of infinities and unknowns).
    double number(const json& j, const std::string& ptr, const char* key, double if_null) const {
        const json& v = at(j, ptr, key);
        if (v.is_null()) return if_null;
        if (!v.is_number()) bad(ptr + "/" + key, "expected a number or null");
        return v.get<double>();
    }
};

Metrics read_metrics(const Reader& r, const json& j, const std::string& ptr) {
    Metrics m;
    const json& nf = r.at(j, ptr, "nonfinite");
    if (!nf.is_number_unsigned()) r.bad(ptr + "/nonfinite", "expected a count");
    m.nonfinite = nf.get<std::size_t>();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    m.mean_abs = r.number(j, ptr, "mean_abs", kInf);
    m.max_abs = r.number(j, ptr, "max_abs", kInf);
    m.rmse = r.number(j, ptr, "rmse", kInf);
    m.psnr = r.number(j, ptr, "psnr", m.nonfinite ? -kInf : kInf);
    m.frac_over_1_255 = r.number(j, ptr, "frac_over_1_255", nan);
    m.max_x = int(r.number(j, ptr, "max_x", 0));
    m.max_y = int(r.number(j, ptr, "max_y", 0));
    m.de2000_mean = r.number(j, ptr, "de2000_mean", nan);
    m.de2000_p95 = r.number(j, ptr, "de2000_p95", nan);
    m.de2000_max = r.number(j, ptr, "de2000_max", nan);
    return m;
}

bool boolean(const Reader& r, const json& j, const std::string& ptr, const char* key) {
    const json& v = r.at(j, ptr, key);
    if (!v.is_boolean()) r.bad(ptr + "/" + key, "expected true or false");
    return v.get<bool>();
}

// The "study" of a case (validation/study.h, to_json(StudyResult)); null: none.
StudyResult read_study_result(const Reader& r, const json& j, const std::string& ptr) {
    StudyResult s;
    if (j.is_null()) return s;
    s.present = true;
    s.parameter = r.str(j, ptr, "parameter");
    s.povray_args = r.str(j, ptr, "povray_args");
    s.reason = r.str(j, ptr, "reason");
    const json& t = r.at(j, ptr, "ground_truth");
    const std::string tp = ptr + "/ground_truth";
    s.truth_value = r.str(t, tp, "value");
    s.truth_spp = int(r.number(t, tp, "spp", 0));
    s.truth_s = r.number(t, tp, "seconds", 0);
    s.truth_preview = r.str(t, tp, "preview");
    const json& rows = r.at(j, ptr, "rows");
    if (!rows.is_array()) r.bad(ptr + "/rows", "expected an array");
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const std::string rp = ptr + "/rows/" + std::to_string(i);
        StudyRow row;
        row.name = r.str(rows[i], rp, "name");
        row.seconds = r.number(rows[i], rp, "seconds", 0);
        row.vs_truth = read_metrics(r, r.at(rows[i], rp, "vs_truth"), rp + "/vs_truth");
        row.bound = r.number(rows[i], rp, "bound", -1);
        // Reports written before studies had lower bounds have no key.
        if (rows[i].contains("bound_min")) row.bound_min = r.number(rows[i], rp, "bound_min", -1);
        row.pass = boolean(r, rows[i], rp, "pass");
        row.message = r.str(rows[i], rp, "message");
        row.preview = r.str(rows[i], rp, "preview");
        row.heatmap = r.str(rows[i], rp, "heatmap");
        s.rows.push_back(row);
    }
    return s;
}

// A limit as the writer wrote it: a finite number >= 0 (case.json allows no other).
double limit(const Reader& r, const json& t, const std::string& ptr, const char* key) {
    const json& v = r.at(t, ptr, key);
    if (!v.is_number() || !(v.get<double>() >= 0)) r.bad(ptr + "/" + key, "expected a number >= 0");
    return v.get<double>();
}

// The pairs a comparison's thresholds give, under the rules of case.json
// (validation/thresholds.h): both keys of a pair or neither, at least one pair. Reports written
// before the statistical pair always have the pixel-wise one.
Thresholds read_thresholds(const Reader& r, const json& t, const std::string& ptr) {
    Thresholds th;
    if (!t.is_object()) r.bad(ptr, "expected an object");
    for (const auto& [k, v] : t.items())
        if (k != "max_mean_abs" && k != "max_frac_over_1_255" && k != "max_mean_difference" &&
            k != "max_std_ratio_error" && k != "reason")
            r.bad(ptr + "/" + k,
                  "unknown key (expected max_mean_abs, max_frac_over_1_255, "
                  "max_mean_difference, max_std_ratio_error, reason)");
    th.pixelwise = t.contains("max_mean_abs") || t.contains("max_frac_over_1_255");
    th.statistical = t.contains("max_mean_difference") || t.contains("max_std_ratio_error");
    if (!th.pixelwise && !th.statistical)
        r.bad(ptr,
              "expected max_mean_abs and max_frac_over_1_255, or max_mean_difference and "
              "max_std_ratio_error, or both pairs");
    if (th.pixelwise) {
        th.max_mean_abs = limit(r, t, ptr, "max_mean_abs");
        th.max_frac_over_1_255 = limit(r, t, ptr, "max_frac_over_1_255");
    }
    if (th.statistical) {
        th.max_mean_difference = limit(r, t, ptr, "max_mean_difference");
        th.max_std_ratio_error = limit(r, t, ptr, "max_std_ratio_error");
    }
    th.reason = r.str(t, ptr, "reason");
    return th;
}

// Three numbers, R, G, B (each >= 0 for a standard deviation); null reads as NaN (a
// non-finite image's).
std::array<double, 3> rgb(const Reader& r, const json& j, const std::string& ptr, const char* key,
                          bool non_negative) {
    const json& v = r.at(j, ptr, key);
    if (!v.is_array() || v.size() != 3) r.bad(ptr + "/" + key, "expected [R, G, B]");
    std::array<double, 3> out{};
    for (std::size_t i = 0; i < 3; ++i) {
        if (v[i].is_null()) {
            out[i] = std::numeric_limits<double>::quiet_NaN();
        } else {
            if (!v[i].is_number() || (non_negative && v[i].get<double>() < 0))
                r.bad(
                    ptr + "/" + key + "/" + std::to_string(i),
                    non_negative ? "expected a number >= 0 or null" : "expected a number or null");
            out[i] = v[i].get<double>();
        }
    }
    return out;
}

ImageStatistics read_statistics(const Reader& r, const json& j, const std::string& ptr) {
    ImageStatistics s;
    if (!j.is_object()) r.bad(ptr, "expected an object (the thresholds are statistical)");
    s.mean_a = rgb(r, j, ptr, "mean_a", false);
    s.std_a = rgb(r, j, ptr, "std_a", true);
    s.mean_b = rgb(r, j, ptr, "mean_b", false);
    s.std_b = rgb(r, j, ptr, "std_b", true);
    // Null is the writer's infinity; an error is never negative.
    for (auto [key, value] : {std::pair{"mean_difference", &s.mean_difference},
                              std::pair{"std_ratio_error", &s.std_ratio_error}}) {
        *value = r.number(j, ptr, key, kInf);
        if (!(*value >= 0)) r.bad(ptr + "/" + key, "expected a number >= 0 or null");
    }
    return s;
}

Comparison read_comparison(const Reader& r, const json& j, const std::string& ptr) {
    Comparison c;
    if (j.is_null()) return c;
    c.present = true;
    c.metrics = read_metrics(r, j, ptr);
    c.thresholds = read_thresholds(r, r.at(j, ptr, "thresholds"), ptr + "/thresholds");
    // The statistics are there exactly when the thresholds judge them; reports from before
    // them have no key.
    const json none;
    const json& st = j.is_object() && j.contains("statistics") ? j["statistics"] : none;
    if (c.thresholds.statistical)
        c.statistics = read_statistics(r, r.at(j, ptr, "statistics"), ptr + "/statistics");
    else if (!st.is_null())
        r.bad(ptr + "/statistics", "expected null (the thresholds are not statistical)");
    c.pass = boolean(r, j, ptr, "pass");
    c.heatmap = r.str(j, ptr, "heatmap");
    // Reports from before the viewer have no mask, difference EXR or scale: optional.
    if (j.contains("mask")) c.mask = r.str(j, ptr, "mask");
    if (j.contains("diff_exr")) c.diff_exr = r.str(j, ptr, "diff_exr");
    if (j.contains("heatmap_scale")) c.heatmap_scale = r.number(j, ptr, "heatmap_scale", 0);
    return c;
}

CaseReport read_case(const Reader& r, const json& j, const std::string& ptr) {
    CaseReport c;
    c.name = r.str(j, ptr, "name");
    check_case_name(c.name, r.file + ": " + ptr + "/name");
    c.description = r.str(j, ptr, "description");
    c.status = r.str(j, ptr, "status");
    if (c.status != "pass" && c.status != "fail" && c.status != "error")
        r.bad(ptr + "/status", "expected \"pass\", \"fail\" or \"error\"");
    const json& msgs = r.at(j, ptr, "messages");
    if (!msgs.is_array()) r.bad(ptr + "/messages", "expected an array of strings");
    for (std::size_t i = 0; i < msgs.size(); ++i) {
        if (!msgs[i].is_string())
            r.bad(ptr + "/messages/" + std::to_string(i), "expected a string");
        c.messages.push_back(msgs[i].get<std::string>());
    }
    const json& metrics = r.at(j, ptr, "metrics");
    c.native_vs_povray = read_comparison(r, r.at(metrics, ptr + "/metrics", "native_vs_povray"),
                                         ptr + "/metrics/native_vs_povray");
    c.native_vs_reference =
        read_comparison(r, r.at(metrics, ptr + "/metrics", "native_vs_reference"),
                        ptr + "/metrics/native_vs_reference");
    // Absent from the reports of runs that had no hand-written scenes.
    if (metrics.is_object() && metrics.contains("native_vs_handwritten"))
        c.native_vs_handwritten = read_comparison(r, metrics["native_vs_handwritten"],
                                                  ptr + "/metrics/native_vs_handwritten");
    const json& t = r.at(j, ptr, "timings");
    c.native_s = r.number(t, ptr + "/timings", "native_s", -1);
    c.povray_s = r.number(t, ptr + "/timings", "povray_s", -1);
    c.povray_trace_s = r.number(t, ptr + "/timings", "povray_trace_s", -1);
    const json& img = r.at(j, ptr, "images");
    c.image_native = r.str(img, ptr + "/images", "native");
    c.image_povray = r.str(img, ptr + "/images", "povray");
    c.image_reference = r.str(img, ptr + "/images", "reference");
    const json& pre = r.at(j, ptr, "previews");
    c.preview_native = r.str(pre, ptr + "/previews", "native");
    c.preview_povray = r.str(pre, ptr + "/previews", "povray");
    c.preview_reference = r.str(pre, ptr + "/previews", "reference");
    c.pov = r.str(j, ptr, "pov");
    c.povray_log = r.str(j, ptr, "povray_log");
    c.reference_colorspace = r.str(j, ptr, "reference_colorspace");
    if (j.contains("pixels")) c.pixels = r.str(j, ptr, "pixels");
    if (j.contains("study")) c.study = read_study_result(r, j["study"], ptr + "/study");
    for (const std::string& rel : linked_files(c))
        check_linked_path(c, rel, r.file + ": " + ptr);
    return c;  // an earlier comparison ("baseline") is not carried over: it is recomputed
}

RunInfo read_run(const Reader& r, const json& j, const std::string& ptr) {
    RunInfo run;
    run.present = true;
    run.suite_digest = r.str(j, ptr, "suite_digest");
    const json& sel = r.at(j, ptr, "selection");
    if (!sel.is_array()) r.bad(ptr + "/selection", "expected an array of case names");
    for (std::size_t i = 0; i < sel.size(); ++i) {
        if (!sel[i].is_string())
            r.bad(ptr + "/selection/" + std::to_string(i), "expected a case name");
        run.selection.push_back(sel[i].get<std::string>());
        check_case_name(run.selection.back(),
                        r.file + ": " + ptr + "/selection/" + std::to_string(i));
    }
    run.specialize = boolean(r, j, ptr, "specialize");
    run.update_references = boolean(r, j, ptr, "update_references");
    // Absent from reports written before runs could be interrupted.
    run.interrupted = j.contains("interrupted") && boolean(r, j, ptr, "interrupted");
    const json& sh = r.at(j, ptr, "shard");
    if (!sh.is_null()) {
        const std::string sp = ptr + "/shard";
        const json &k = r.at(sh, sp, "index"), &n = r.at(sh, sp, "count");
        if (!k.is_number_integer() || !n.is_number_integer() || k.get<long long>() < 1 ||
            n.get<long long>() < 2 || k.get<long long>() > n.get<long long>() ||
            n.get<long long>() > 1000000)
            r.bad(sp, "expected {\"index\": K, \"count\": N} with 1 <= K <= N, N >= 2");
        run.shard = Shard{k.get<int>(), n.get<int>()};
    }
    return run;
}

int status_rank(const std::string& s) {
    return s == "pass" ? 0 : s == "fail" ? 1 : 2;
}

// Copies <old_dir>/<rel> to <out_dir>/baseline/cases/<name>/<file>; "" when there is nothing.
// `rel` was checked as written when the report was read; what it resolves to is checked here.
std::string copy_old(const fs::path& old_dir, const std::string& rel, const fs::path& out_dir,
                     const std::string& name, const std::string& file) {
    if (rel.empty()) return "";
    const fs::path from = resolve_in_folder(old_dir.string(), rel);
    if (from.empty()) return "";
    check_case_name(name, (out_dir / "report.json").string() + ": a case");
    const std::string to = "baseline/cases/" + name + "/" + file;
    std::error_code ec;
    fs::create_directories((out_dir / to).parent_path(), ec);
    // A link left where the copy goes is replaced, never written through.
    if (!ec) fs::remove(out_dir / to, ec);
    if (!ec) fs::copy_file(from, out_dir / to, ec);
    if (ec)
        throw InputError((out_dir / to).string() +
                         ": cannot copy the baseline image: " + ec.message());
    return to;
}

}  // namespace

LoadedReport read_report(const std::string& dir) {
    const Reader r{(fs::path(dir) / "report.json").string()};
    check_input_file(r.file, "report", kMaxJsonFileBytes);
    std::ifstream in(r.file);
    if (!in)
        throw InputError(r.file + ": cannot open (expected the report.json of a `specula " +
                         "validate` run)");
    json j;
    try {
        j = json::parse(in);
    } catch (const json::exception& e) {  // parse_error, and out_of_range for 1e999
        throw InputError(r.file + ": malformed JSON: " + e.what());
    }
    LoadedReport out;
    const json& meta = r.at(j, "", "meta");
    out.meta.specula_version = r.str(meta, "/meta", "specula_version");
    out.meta.povray_version = r.str(meta, "/meta", "povray_version");
    out.meta.povray_command = r.str(meta, "/meta", "povray_command");
    out.meta.ocio_config = r.str(meta, "/meta", "ocio_config");
    out.meta.suite_dir = r.str(meta, "/meta", "suite_dir");
    out.meta.created_utc = r.str(meta, "/meta", "created_utc");
    // Reports written before runs were recorded have no "run": present stays false.
    if (meta.is_object() && meta.contains("run") && !meta["run"].is_null())
        out.meta.run = read_run(r, meta["run"], "/meta/run");
    const json& cases = r.at(j, "", "cases");
    if (!cases.is_array()) r.bad("/cases", "expected an array");
    for (std::size_t i = 0; i < cases.size(); ++i)
        out.cases.push_back(read_case(r, cases[i], "/cases/" + std::to_string(i)));
    return out;
}

void check_distinct_folders(const std::string& baseline_dir, const std::string& out_dir) {
    std::error_code ec;
    if (fs::equivalent(baseline_dir, out_dir, ec))
        throw InputError(baseline_dir + ": the baseline is the output folder " + out_dir +
                         "; this run would overwrite what it is compared with (copy the " +
                         "earlier run elsewhere first)");
}

void compare_with_baseline(ReportMeta& meta, std::vector<CaseReport>& cases,
                           const LoadedReport& old, const std::string& old_dir,
                           const std::string& out_dir, double tolerance) {
    if (!(tolerance >= 0) || !std::isfinite(tolerance))
        throw InputError("--tolerance: expected a number >= 0, got " + std::to_string(tolerance));
    std::map<std::string, const CaseReport*> before;
    for (const CaseReport& c : old.cases)
        before[c.name] = &c;
    BaselineInfo& info = meta.baseline;
    info = BaselineInfo{};
    info.present = true;
    info.dir = old_dir;
    info.created_utc = old.meta.created_utc;
    info.specula_version = old.meta.specula_version;
    info.tolerance = tolerance;
    for (CaseReport& c : cases) {
        BaselineCase& b = c.baseline;
        b = BaselineCase{};
        const auto it = before.find(c.name);
        if (it == before.end()) {
            b.change = "new";
            continue;
        }
        const CaseReport& o = *it->second;
        before.erase(it);
        b.old_status = o.status;
        b.old_margin = case_margin(o);
        bool worse = status_rank(c.status) > status_rank(o.status);
        bool better = status_rank(c.status) < status_rank(o.status);
        const std::pair<const char*, const Comparison CaseReport::*> pairs[] = {
            {"native_vs_povray", &CaseReport::native_vs_povray},
            {"native_vs_reference", &CaseReport::native_vs_reference}};
        for (const auto& [pair, member] : pairs) {
            const Comparison &n = c.*member, &p = o.*member;
            if (!n.present || !p.present) continue;
            // The metrics the current thresholds judge; the statistics only when the baseline
            // measured them too.
            struct Judged {
                const char* metric;
                double new_value, old_value, limit;
            };
            std::vector<Judged> judged;
            if (n.thresholds.pixelwise) {
                judged.push_back({"mean_abs", n.metrics.mean_abs, p.metrics.mean_abs,
                                  n.thresholds.max_mean_abs});
                judged.push_back({"frac_over_1_255", n.metrics.frac_over_1_255,
                                  p.metrics.frac_over_1_255, n.thresholds.max_frac_over_1_255});
            }
            if (n.thresholds.statistical && p.thresholds.statistical) {
                judged.push_back({"mean_difference", n.statistics.mean_difference,
                                  p.statistics.mean_difference, n.thresholds.max_mean_difference});
                judged.push_back({"std_ratio_error", n.statistics.std_ratio_error,
                                  p.statistics.std_ratio_error, n.thresholds.max_std_ratio_error});
            }
            for (const Judged& jm : judged) {
                MetricChange m;
                m.pair = pair;
                m.metric = jm.metric;
                m.new_value = jm.new_value;
                m.old_value = jm.old_value;
                m.limit = jm.limit;
                const double slack = tolerance * m.limit;
                // A metric that became non-finite is worse; one that stayed so is not news.
                m.worse = m.new_value - m.old_value > slack ||
                          (std::isinf(m.new_value) && std::isfinite(m.old_value));
                worse = worse || m.worse;
                better = better || m.old_value - m.new_value > slack ||
                         (std::isinf(m.old_value) && std::isfinite(m.new_value));
                b.metrics.push_back(m);
            }
        }
        b.change = worse ? "regressed" : better ? "improved" : "unchanged";
        info.regressed += worse;
        info.improved += !worse && better;
        b.preview_native = copy_old(old_dir, o.preview_native, out_dir, c.name, "native.png");
        b.heatmap =
            copy_old(old_dir, o.native_vs_povray.heatmap, out_dir, c.name, "heatmap_povray.png");
        b.heatmap_scale = o.native_vs_povray.heatmap_scale;
        b.heatmap_reference = copy_old(old_dir, o.native_vs_reference.heatmap, out_dir, c.name,
                                       "heatmap_reference.png");
        b.heatmap_reference_scale = o.native_vs_reference.heatmap_scale;
    }
    for (const CaseReport& o : old.cases)
        if (before.count(o.name)) info.missing.push_back(o.name);
}

}  // namespace specula
