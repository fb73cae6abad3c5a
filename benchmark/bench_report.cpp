// SPDX-License-Identifier: Apache-2.0
// bench.json and the terminal table of `specula bench` (benchmark/bench.h).
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "benchmark/bench.h"

namespace specula {

using nlohmann::json;

namespace {

json timing_json(const Timing& t) {
    return {{"median", t.median}, {"min", t.min}, {"max", t.max}, {"runs", t.runs}};
}

json error_json(const Metrics& m) {
    return to_json(m);
}

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

// The geometric mean of the positive ratios; -1 when there is none.
double geomean(const std::vector<double>& v) {
    double s = 0;
    int n = 0;
    for (double x : v)
        if (x > 0) s += std::log(x), ++n;
    return n ? std::exp(s / n) : -1;
}

json visibility_json(const BenchSceneResult& s) {
    json v = {{"what",
               "the base point's camera rays and the shadow rays of their hits through "
               "Embree alone, 8-wide packets, no shading"},
              {"primary_only", s.primary_only}};
    if (!s.visibility_message.empty()) {
        v["message"] = s.visibility_message;
    } else if (!s.visibility_s.runs.empty()) {
        v["seconds"] = timing_json(s.visibility_s);
        v["native_over_visibility"] = s.visibility_ratio;
    }
    return v;
}

}  // namespace

json to_json(const BenchResult& r) {
    json j;
    j["meta"] = r.meta;
    std::vector<double> trace, process;
    for (const BenchSceneResult& s : r.scenes) {
        json sj = {{"name", s.name},
                   {"description", s.description},
                   {"width", s.width},
                   {"height", s.height},
                   {"reference",
                    {{"file", s.reference},
                     {"settings", s.ref_settings},
                     {"render_s", s.ref_s},
                     {"cached", s.ref_cached},
                     {"convergence",
                      {{"lower_level", s.low_settings},
                       {"lower_vs_reference", error_json(s.ref_vs_low)}}}}},
                   {"native_vs_povray_base", error_json(s.native_vs_povray)},
                   {"povray_over_native_render", s.trace_ratio},
                   {"povray_over_native_process", s.process_ratio},
                   {"visibility_baseline", visibility_json(s)}};
        if (s.has_double) sj["float_vs_double"] = error_json(s.float_vs_double);
        for (const BenchSeries& se : s.series) {
            json pj = json::array();
            for (const BenchPoint& p : se.points) {
                json x = {{"value", p.value}, {"settings", p.settings}};
                if (p.ok()) {
                    x["render_s"] = timing_json(p.render_s);
                    x["process_s"] = timing_json(p.process_s);
                    x["error"] = error_json(p.error);
                    x["pareto"] = p.pareto;
                } else {
                    x["message"] = p.message;
                }
                pj.push_back(x);
            }
            sj["series"].push_back({{"renderer", se.renderer}, {"knob", se.knob}, {"points", pj}});
        }
        trace.push_back(s.trace_ratio);
        process.push_back(s.process_ratio);
        j["scenes"].push_back(sj);
    }
    j["summary"] = {{"geomean_povray_over_native_render", geomean(trace)},
                    {"geomean_povray_over_native_process", geomean(process)}};
    return j;
}

std::string bench_table(const BenchResult& r) {
    std::string t;
    char line[512];
    std::snprintf(line, sizeof line, "%-18s %-8s %-14s %-10s %-24s %-24s %-10s %s\n", "scene",
                  "renderer", "knob", "value", "render s (med min-max)", "process s (med min-max)",
                  "rmse", "pareto");
    t += line;
    std::vector<double> trace, process;
    for (const BenchSceneResult& s : r.scenes) {
        for (const BenchSeries& se : s.series)
            for (const BenchPoint& p : se.points) {
                if (!p.ok()) {
                    std::snprintf(line, sizeof line, "%-18s %-8s %-14s %-10s failed: %.200s\n",
                                  s.name.c_str(), se.renderer.c_str(), se.knob.c_str(),
                                  p.value.c_str(), p.message.c_str());
                    t += line;
                    continue;
                }
                const std::string rs = fmt("%.3f", p.render_s.median) + " " +
                                       fmt("%.3f", p.render_s.min) + "-" +
                                       fmt("%.3f", p.render_s.max);
                const std::string ps = fmt("%.3f", p.process_s.median) + " " +
                                       fmt("%.3f", p.process_s.min) + "-" +
                                       fmt("%.3f", p.process_s.max);
                std::snprintf(line, sizeof line, "%-18s %-8s %-14s %-10s %-24s %-24s %-10.3g %s\n",
                              s.name.c_str(), se.renderer.c_str(), se.knob.c_str(), p.value.c_str(),
                              rs.c_str(), ps.c_str(), p.error.rmse, p.pareto ? "*" : "");
                t += line;
            }
        std::snprintf(line, sizeof line,
                      "%-18s %dx%d; reference %s (%.2f s%s); one level below (%s) is rmse %.3g "
                      "from it\n",
                      s.name.c_str(), s.width, s.height, s.ref_settings.c_str(), s.ref_s,
                      s.ref_cached ? ", cached" : "", s.low_settings.c_str(), s.ref_vs_low.rmse);
        t += line;
        if (s.trace_ratio > 0) {
            std::snprintf(line, sizeof line,
                          "%-18s POV-Ray / native at 1 spp: render %.2fx, whole process %.2fx; "
                          "images differ by mean_abs %.2g\n",
                          s.name.c_str(), s.trace_ratio, s.process_ratio,
                          s.native_vs_povray.mean_abs);
            t += line;
        }
        if (s.visibility_ratio > 0) {
            std::snprintf(line, sizeof line,
                          "%-18s native / Embree alone (the same rays, packets, no shading): "
                          "%.2fx (%.3f s against %.3f s)%s\n",
                          s.name.c_str(), s.visibility_ratio,
                          s.visibility_ratio * s.visibility_s.median, s.visibility_s.median,
                          s.primary_only ? "" : "; the baseline has no secondary rays");
            t += line;
        } else if (!s.visibility_message.empty()) {
            std::snprintf(line, sizeof line, "%-18s visibility baseline failed: %.200s\n",
                          s.name.c_str(), s.visibility_message.c_str());
            t += line;
        }
        if (s.has_double) {
            std::snprintf(line, sizeof line,
                          "%-18s float / double shading (the reference, same hits): rmse %.3g, "
                          "max_abs %.3g\n",
                          s.name.c_str(), s.float_vs_double.rmse, s.float_vs_double.max_abs);
            t += line;
        }
        trace.push_back(s.trace_ratio);
        process.push_back(s.process_ratio);
    }
    if (geomean(trace) > 0) {
        std::snprintf(line, sizeof line,
                      "geometric mean POV-Ray / native: render %.2fx, whole process %.2fx\n",
                      geomean(trace), geomean(process));
        t += line;
    }
    return t;
}

}  // namespace specula
