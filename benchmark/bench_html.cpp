// SPDX-License-Identifier: Apache-2.0
// bench.html and the per-scene SVG plots of `specula bench` (benchmark/bench.h): drawn here,
// as text, so the page needs no script, no library and no network.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include <nlohmann/json.hpp>

#include "benchmark/bench.h"
#include "report/report.h"

namespace specula {

namespace {

constexpr double kW = 640, kH = 420;                                 // the plot's size
constexpr double kLeft = 70, kRight = 170, kTop = 30, kBottom = 50;  // margins; legend right
// One colour per knob (in the order they appear), one marker and dash per renderer.
const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

std::string num(double v, const char* f = "%.2f") {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

// 1, 2 and 5 times each power of ten within [lo, hi] (log10 bounds).
std::vector<double> ticks(double lo, double hi) {
    std::vector<double> t;
    for (int e = int(std::floor(lo)); e <= int(std::ceil(hi)); ++e)
        for (double m : {1.0, 2.0, 5.0}) {
            const double v = std::log10(m) + e;
            if (v >= lo - 1e-9 && v <= hi + 1e-9) t.push_back(v);
        }
    return t;
}

std::string tick_label(double lg) {
    const double v = std::pow(10.0, lg);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g",
                  std::round(v / std::pow(10.0, std::floor(lg))) * std::pow(10.0, std::floor(lg)));
    return buf;
}

struct Range {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    void add(double lg) { lo = std::min(lo, lg), hi = std::max(hi, lg); }
    void pad() {
        if (!(lo <= hi)) lo = -1, hi = 0;
        const double p = std::max(0.08, 0.06 * (hi - lo));
        lo -= p, hi += p;
        if (hi - lo < 0.5) lo -= 0.25, hi += 0.25;  // at least half a decade, so ticks exist
    }
};

// Errors of exactly 0 (a point at the reference's own settings) sit on the floor.
double err_of(const BenchPoint& p) {
    return std::max(p.error.rmse, 1e-12);
}

// The step line of a renderer's front: the native one solid and dark, POV-Ray's dashed, so
// that the two read apart where they cross.
std::string front_stroke(const std::string& renderer) {
    return renderer == "native" ? "stroke=\"#000\" stroke-width=\"2.5\" stroke-opacity=\"0.45\""
                                : "stroke=\"#e377c2\" stroke-width=\"2.5\" stroke-opacity=\"0.7\" "
                                  "stroke-dasharray=\"7 4\"";
}

std::string time_to_error_cell(const BenchSceneResult& s) {
    if (s.time_to_error.empty()) return "-";
    int reached = 0;
    for (const ErrorLevel& e : s.time_to_error)
        reached += e.native_s > 0;
    return (s.time_to_error_geomean > 0 ? num(s.time_to_error_geomean) + "x" : "-") + " (" +
           std::to_string(reached) + " of " + std::to_string(s.time_to_error.size()) +
           " levels reached)";
}

// Each level of POV-Ray's best front and the native front's time to it.
std::string time_to_error_table(const BenchSceneResult& s) {
    if (s.time_to_error.empty()) return "";
    std::string h =
        "<table class=\"time-to-error\"><tr><th>RMSE (a point of POV-Ray's best "
        "front)</th><th>POV-Ray setting</th><th>POV-Ray trace s</th><th>native s to the same "
        "RMSE</th><th>POV-Ray / native</th><th>at most (POV-Ray / the floor)</th><th>whole "
        "process: POV-Ray s, native s, POV-Ray / native</th></tr>\n";
    const auto ratio = [](double r) { return r > 0 ? num(r) + "x" : std::string("-"); };
    for (const ErrorLevel& e : s.time_to_error)
        h += "<tr><td>" + num(e.error, "%.3g") + "</td><td><code>" + html_escape(e.povray_value) +
             "</code></td><td>" + num(e.povray_s, "%.3f") + "</td><td>" +
             (e.native_s > 0 ? num(e.native_s, "%.3f") : "not reached") + "</td><td>" +
             ratio(e.ratio) + "</td><td>" + ratio(e.bound) + "</td><td>" +
             (e.process_ratio > 0
                  ? num(e.povray_process_s, "%.3f") + ", " + num(e.native_process_s, "%.3f") +
                        ", " + ratio(e.process_ratio)
                  : "-") +
             "</td></tr>\n";
    return h + "<tr><th colspan=\"4\">geometric mean over the levels reached</th><th>" +
           ratio(s.time_to_error_geomean) + "</th><th>" + ratio(s.bound_geomean) + "</th><th>" +
           ratio(s.process_geomean) + "</th></tr></table>\n";
}

std::string summary_rows(const BenchResult& r) {
    std::string h;
    for (const BenchSceneResult& s : r.scenes) {
        const BenchPoint* nb = nullptr;
        const BenchPoint* pb = nullptr;
        for (const BenchSeries& se : s.series)
            if (se.knob == "spp")
                for (const BenchPoint& p : se.points)
                    if (p.value == "1" && p.ok()) (se.renderer == "native" ? nb : pb) = &p;
        h += "<tr><td><a href=\"#" + html_escape(s.name) + "\">" + html_escape(s.name) +
             "</a></td><td>" + std::to_string(s.width) + "x" + std::to_string(s.height) +
             "</td><td>" + (nb ? num(nb->render_s.median, "%.3f") : "-") + "</td><td>" +
             (pb ? num(pb->render_s.median, "%.3f") : "-") + "</td><td>" +
             (s.trace_ratio > 0 ? num(s.trace_ratio) + "x" : "-") + "</td><td>" +
             (nb ? num(nb->process_s.median, "%.3f") : "-") + "</td><td>" +
             (pb ? num(pb->process_s.median, "%.3f") : "-") + "</td><td>" +
             (s.process_ratio > 0 ? num(s.process_ratio) + "x" : "-") + "</td><td>" +
             (s.trace_ratio > 0 ? num(s.native_vs_povray.mean_abs, "%.2g") : "-") + "</td><td>" +
             (s.visibility_ratio > 0 ? num(s.visibility_s.median, "%.3f") : "-") + "</td><td>" +
             (s.visibility_ratio > 0 ? num(s.visibility_ratio) + "x" : "-") + "</td><td>" +
             time_to_error_cell(s) + "</td><td>" +
             (s.has_double ? num(s.float_vs_double.max_abs, "%.2g") : "-") + "</td><td>" +
             html_escape(s.ref_settings) + "</td><td>" + num(s.ref_vs_low.rmse, "%.2g") +
             "</td></tr>\n";
    }
    return h;
}

std::string point_rows(const BenchSceneResult& s) {
    std::string h;
    for (const BenchSeries& se : s.series)
        for (const BenchPoint& p : se.points) {
            h += "<tr class=\"" + se.renderer + "\"><td>" + se.renderer + "</td><td>" +
                 html_escape(se.knob) + "</td><td>" + html_escape(p.value) + "</td><td><code>" +
                 html_escape(p.settings) + "</code></td>";
            if (!p.ok()) {
                h += "<td colspan=\"6\">failed: " + html_escape(p.message) + "</td></tr>\n";
                continue;
            }
            h += "<td>" + num(p.render_s.median, "%.3f") + " (" + num(p.render_s.min, "%.3f") +
                 "-" + num(p.render_s.max, "%.3f") + ")</td><td>" +
                 num(p.process_s.median, "%.3f") + " (" + num(p.process_s.min, "%.3f") + "-" +
                 num(p.process_s.max, "%.3f") + ")</td><td>" + num(p.error.rmse, "%.3g") +
                 "</td><td>" + num(p.error.mean_abs, "%.3g") + "</td><td>" +
                 num(p.error.frac_over_1_255, "%.3g") + "</td><td>" + (p.pareto ? "yes" : "") +
                 "</td></tr>\n";
        }
    return h;
}

}  // namespace

std::string bench_svg(const BenchSceneResult& s) {
    Range x, y;
    for (const BenchSeries& se : s.series)
        for (const BenchPoint& p : se.points)
            if (p.ok() && p.render_s.median > 0) {
                x.add(std::log10(std::max(p.render_s.min, 1e-6)));
                x.add(std::log10(std::max(p.render_s.max, 1e-6)));
                y.add(std::log10(err_of(p)));
            }
    x.pad();
    y.pad();
    const double pw = kW - kLeft - kRight, ph = kH - kTop - kBottom;
    const auto px = [&](double t) {
        return kLeft + (std::log10(std::max(t, 1e-6)) - x.lo) / (x.hi - x.lo) * pw;
    };
    const auto py = [&](double e) { return kTop + (y.hi - std::log10(e)) / (y.hi - y.lo) * ph; };
    std::string g = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"bench-plot\" width=\"" +
                    num(kW, "%.0f") + "\" height=\"" + num(kH, "%.0f") + "\" viewBox=\"0 0 " +
                    num(kW, "%.0f") + " " + num(kH, "%.0f") + "\" data-scene=\"" +
                    html_escape(s.name) +
                    "\" font-family=\"sans-serif\" font-size=\"11\">\n"
                    "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    g += "<text x=\"" + num(kLeft) + "\" y=\"18\" font-size=\"13\" font-weight=\"bold\">" +
         html_escape(s.name) + " (" + std::to_string(s.width) + "x" + std::to_string(s.height) +
         ")</text>\n";
    // Axes, grid and ticks.
    for (double t : ticks(x.lo, x.hi)) {
        const double X = kLeft + (t - x.lo) / (x.hi - x.lo) * pw;
        g += "<line x1=\"" + num(X) + "\" y1=\"" + num(kTop) + "\" x2=\"" + num(X) + "\" y2=\"" +
             num(kTop + ph) + "\" stroke=\"#e4e4e4\"/><text x=\"" + num(X) + "\" y=\"" +
             num(kTop + ph + 15) + "\" text-anchor=\"middle\">" + tick_label(t) + "</text>\n";
    }
    for (double t : ticks(y.lo, y.hi)) {
        const double Y = kTop + (y.hi - t) / (y.hi - y.lo) * ph;
        char lab[32];
        std::snprintf(lab, sizeof lab, "%.0e", std::pow(10.0, t));
        g += "<line x1=\"" + num(kLeft) + "\" y1=\"" + num(Y) + "\" x2=\"" + num(kLeft + pw) +
             "\" y2=\"" + num(Y) + "\" stroke=\"#e4e4e4\"/><text x=\"" + num(kLeft - 5) +
             "\" y=\"" + num(Y + 4) + "\" text-anchor=\"end\">" + lab + "</text>\n";
    }
    g += "<rect x=\"" + num(kLeft) + "\" y=\"" + num(kTop) + "\" width=\"" + num(pw) +
         "\" height=\"" + num(ph) + "\" fill=\"none\" stroke=\"#444\"/>\n";
    g += "<text x=\"" + num(kLeft + pw / 2) + "\" y=\"" + num(kH - 12) +
         "\" text-anchor=\"middle\">tracing time, s (native: after its set-up; POV-Ray: trace "
         "time), median; bars min-max</text>\n";
    g += "<text transform=\"translate(16 " + num(kTop + ph / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">RMSE against the reference</text>\n";

    // The Pareto front of each renderer, as a step line through its front's points.
    for (const char* renderer : {"native", "povray"}) {
        std::vector<const BenchPoint*> front;
        for (const BenchSeries& se : s.series)
            if (se.renderer == renderer)
                for (const BenchPoint& p : se.points)
                    if (p.ok() && p.pareto) front.push_back(&p);
        if (front.empty()) continue;
        std::sort(front.begin(), front.end(), [](const BenchPoint* a, const BenchPoint* b) {
            return a->render_s.median < b->render_s.median;
        });
        std::string d;
        for (std::size_t i = 0; i < front.size(); ++i) {
            const double X = px(front[i]->render_s.median), Y = py(err_of(*front[i]));
            if (i == 0)
                d += "M" + num(X) + " " + num(Y);
            else
                d += " H" + num(X) + " V" + num(Y);
        }
        d += " H" + num(kLeft + pw);
        g += "<path class=\"pareto\" data-renderer=\"" + std::string(renderer) + "\" d=\"" + d +
             "\" fill=\"none\" " + front_stroke(renderer) + "/>\n";
    }

    // One curve per renderer and knob, its points in the knob's order.
    std::map<std::string, int> knob_color;
    std::string legend;
    double ly = kTop + 8;
    for (const BenchSeries& se : s.series) {
        const int c = knob_color.emplace(se.knob, int(knob_color.size())).first->second;
        const std::string color = kColors[c % 6];
        const bool native = se.renderer == "native";
        // POV-Ray's adaptive settings are a cloud, not a curve: no line, and a label only on
        // the front, or the plot is all text.
        const bool cloud = se.knob == "adaptive";
        std::string d;
        for (const BenchPoint& p : se.points)
            if (!cloud && p.ok() && p.render_s.median > 0)
                d += (d.empty() ? "M" : " L") + num(px(p.render_s.median)) + " " +
                     num(py(err_of(p)));
        g += "<g class=\"curve\" data-renderer=\"" + se.renderer + "\" data-knob=\"" +
             html_escape(se.knob) + "\">\n";
        if (!d.empty())
            g += "<path d=\"" + d + "\" fill=\"none\" stroke=\"" + color +
                 "\" stroke-width=\"1.5\"" + (native ? "" : " stroke-dasharray=\"5 3\"") + "/>\n";
        for (const BenchPoint& p : se.points) {
            if (!p.ok() || p.render_s.median <= 0) continue;
            const double X = px(p.render_s.median), Y = py(err_of(p));
            g += "<line x1=\"" + num(px(p.render_s.min)) + "\" y1=\"" + num(Y) + "\" x2=\"" +
                 num(px(p.render_s.max)) + "\" y2=\"" + num(Y) + "\" stroke=\"" + color + "\"/>";
            const std::string cls = p.pareto ? "point on-front" : "point";
            if (native)
                g += "<circle class=\"" + cls + "\" cx=\"" + num(X) + "\" cy=\"" + num(Y) +
                     "\" r=\"3.5\" fill=\"" + color + "\"/>";
            else
                g += "<rect class=\"" + cls + "\" x=\"" + num(X - 3.5) + "\" y=\"" + num(Y - 3.5) +
                     "\" width=\"7\" height=\"7\" fill=\"white\" stroke=\"" + color +
                     "\" stroke-width=\"1.5\"/>";
            if (p.pareto)
                g += "<circle cx=\"" + num(X) + "\" cy=\"" + num(Y) +
                     "\" r=\"7\" fill=\"none\" stroke=\"#000\" stroke-width=\"1\"/>";
            if (!cloud || p.pareto)
                g += "<text x=\"" + num(X + 6) + "\" y=\"" + num(Y - 6) +
                     "\" font-size=\"9\" fill=\"" + color + "\">" +
                     html_escape(cloud ? std::string(p.value, 0, p.value.find(';')) : p.value) +
                     "</text>\n";
            else
                g += "\n";
        }
        g += "</g>\n";
        legend +=
            (cloud ? "<rect x=\"" + num(kW - kRight + 20) + "\" y=\"" + num(ly - 3.5) +
                         "\" width=\"7\" height=\"7\" fill=\"white\" stroke=\"" + color + "\"/>"
                   : "<line x1=\"" + num(kW - kRight + 12) + "\" y1=\"" + num(ly) + "\" x2=\"" +
                         num(kW - kRight + 36) + "\" y2=\"" + num(ly) + "\" stroke=\"" + color +
                         "\" stroke-width=\"1.5\"" + (native ? "" : " stroke-dasharray=\"5 3\"") +
                         "/>") +
            "<text x=\"" + num(kW - kRight + 42) + "\" y=\"" + num(ly + 4) + "\">" +
            (native ? "native " : "POV-Ray ") + html_escape(se.knob) + "</text>\n";
        ly += 16;
    }
    legend += "<circle cx=\"" + num(kW - kRight + 24) + "\" cy=\"" + num(ly) +
              "\" r=\"7\" fill=\"none\" stroke=\"#000\"/><text x=\"" + num(kW - kRight + 42) +
              "\" y=\"" + num(ly + 4) + "\">on a front</text>\n";
    for (const char* renderer : {"native", "povray"}) {
        ly += 16;
        legend += "<line x1=\"" + num(kW - kRight + 12) + "\" y1=\"" + num(ly) + "\" x2=\"" +
                  num(kW - kRight + 36) + "\" y2=\"" + num(ly) + "\" " + front_stroke(renderer) +
                  "/><text x=\"" + num(kW - kRight + 42) + "\" y=\"" + num(ly + 4) + "\">" +
                  (std::string(renderer) == "native" ? "native front" : "POV-Ray's best front") +
                  "</text>\n";
    }
    g += legend + "</svg>\n";
    return g;
}

std::string bench_html(const BenchResult& r) {
    const nlohmann::json& m = r.meta;
    const auto str = [&](const char* k) {
        return m.contains(k) ? html_escape(m[k].is_string() ? m[k].get<std::string>() : m[k].dump())
                             : std::string("-");
    };
    std::string h =
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
        "<title>Specula benchmark: run time against error</title>\n<style>\n"
        "body{font-family:sans-serif;margin:1.5em;max-width:1400px;color:#222}\n"
        "table{border-collapse:collapse;margin:.5em 0 1.5em}td,th{border:1px solid #ccc;"
        "padding:2px 6px;font-size:13px;text-align:left}th{background:#f0f0f0}\n"
        "tr.povray td{background:#fafafa}code{font-size:12px}\n"
        ".scene{display:flex;flex-wrap:wrap;gap:1em;align-items:flex-start}\n"
        ".scene img{max-width:480px;border:1px solid #ccc}\n"
        "</style></head><body>\n<h1>Run time against error</h1>\n";
    if (m.contains("partial"))
        h += "<p><strong>Partial results: " + std::to_string(m["partial"].value("scenes_done", 0)) +
             " of " + std::to_string(m["partial"].value("scenes", 0)) +
             " scenes measured.</strong> The run was stopped before the last scene (or is "
             "still running); what is here is complete for the scenes shown.</p>\n";
    h += "<p>Machine: " + html_escape(m["machine"].value("cpu", "")) + ", " +
         html_escape(m["machine"].value("system", "")) + ", " +
         std::to_string(m["machine"].value("cores", 0)) + " cores. Load average before " +
         str("load_before") + ", after " + str("load_after") + ". " + str("started") + " to " +
         str("finished") + ". " + str("specula_version") + "; " + str("povray_version") +
         ". Options: <code>" + html_escape(m.value("options", nlohmann::json::object()).dump()) +
         "</code>.</p>\n"
         "<p>Each point is the median of the repetitions (bars: min to max) of the tracing "
         "time: ours as <code>specula render</code> reports it less its set-up (the scene "
         "compiled, the BVH built), POV-Ray's its own trace time, which leaves out parsing and "
         "bounding. "
         "The error is the RMSE (linear, all channels) against a native reference rendered at "
         "higher settings; its convergence is the RMSE of the level below it. Knobs vary one at "
         "a time from the scene as written at 1 spp. <em>Embree alone</em> traces the base "
         "point's ray tree with no shading: its camera rays and the shadow rays of every hit "
         "in 8-wide packets, the reflected and refracted rays the materials ask for one at a "
         "time, through the same trace limits (<code>specula render --visibility-baseline "
         "packets</code>), beside it in the same run: the floor the render's own work sits on. "
         "<em>The floor</em> is the same without the shadow rays (<code>--visibility-rays "
         "unshadowed</code>): the camera and secondary rays whose nearest hits every native "
         "render must find, so POV-Ray's time at a level over it bounds what any native "
         "render can gain there (<em>at most</em>). "
         "<em>POV-Ray adaptive</em> is POV-Ray at its own adaptive anti-aliasing (methods 1 and "
         "2, thresholds, depths, jitter) and, with area lights, its adaptive and jittered area "
         "lights (<code>--povray-front</code>); with the knobs' POV-Ray points it makes "
         "POV-Ray's best front (the pink dashed steps), and <em>time to error</em> is, at each "
         "error of that "
         "front, POV-Ray's time over the native front's time to the same error "
         "(interpolated in log-log; <em>not reached</em> when the native front stops "
         "above it); its <em>whole process</em> columns take every point by its process's "
         "wall time (start-up, parsing, tracing, the image written) instead. <em>Float vs "
         "double</em> compares the base point with the same render shaded in double (<code>"
         "--precision double</code>, the same hits and shadows): float's own shading error, "
         "also drawn as the <em>precision</em> curve.</p>\n";
    h += "<h2>Summary at 1 spp</h2>\n<table class=\"summary\"><tr><th>scene</th><th>size</th>"
         "<th>native render s</th><th>POV-Ray trace s</th><th>POV-Ray / native</th>"
         "<th>native process s</th><th>POV-Ray process s</th><th>POV-Ray / native</th>"
         "<th>native vs POV-Ray mean_abs</th><th>Embree alone s</th><th>native / Embree "
         "alone</th><th>time to error: POV-Ray's best front / native (geometric mean)</th>"
         "<th>float vs double max_abs</th><th>reference</th><th>reference "
         "convergence "
         "(rmse)</th></tr>\n" +
         summary_rows(r) + "</table>\n";
    for (const BenchSceneResult& s : r.scenes) {
        h += "<section id=\"" + html_escape(s.name) + "\"><h2>" + html_escape(s.name) +
             "</h2>\n<p>" + html_escape(s.description) + " Reference: <code>" +
             html_escape(s.ref_settings) + "</code>" + (s.ref_cached ? " (cached)" : "") + ", " +
             num(s.ref_s, "%.2f") + " s; one level below (<code>" + html_escape(s.low_settings) +
             "</code>) is RMSE " + num(s.ref_vs_low.rmse, "%.3g") +
             " from it.</p>\n<div class=\"scene\">\n" + bench_svg(s) + "<img src=\"references/" +
             html_escape(s.name) + ".png\" alt=\"the reference of " + html_escape(s.name) +
             "\">\n</div>\n<table><tr><th>renderer</th><th>knob</th><th>value</th>"
             "<th>settings</th><th>render s, median (min-max)</th><th>process s, median "
             "(min-max)</th><th>rmse</th><th>mean_abs</th><th>frac_over_1_255</th>"
             "<th>Pareto</th></tr>\n" +
             point_rows(s) + "</table>\n" + time_to_error_table(s) + "</section>\n";
    }
    h += "</body></html>\n";
    return h;
}

}  // namespace specula
