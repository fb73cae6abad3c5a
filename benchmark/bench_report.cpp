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

// A ratio as the table prints it: "2.35x", or "-" when it is unknown (not positive).
std::string times(double ratio) {
    return ratio > 0 ? fmt("%.2fx", ratio) : "-";
}

// The geometric means over the scenes of their per-scene ratios, for bench.json's summary
// and the table's last lines.
struct Summary {
    double trace, process, time_to_error, bound, time_to_error_process;
};

Summary summary(const BenchResult& r) {
    std::vector<double> trace, process, tte, bound, tte_process;
    for (const BenchSceneResult& s : r.scenes) {
        trace.push_back(s.trace_ratio);
        process.push_back(s.process_ratio);
        tte.push_back(s.time_to_error_geomean);
        bound.push_back(s.bound_geomean);
        tte_process.push_back(s.process_geomean);
    }
    return {geomean(trace), geomean(process), geomean(tte), geomean(bound), geomean(tte_process)};
}

json visibility_json(const BenchSceneResult& s) {
    json v = {{"what",
               "the base point's ray tree through Embree alone, no shading: camera rays and "
               "the shadow rays of every hit in 8-wide packets, the reflected and refracted "
               "rays one at a time"},
              {"primary_only", s.primary_only}};
    if (!s.visibility_message.empty()) {
        v["message"] = s.visibility_message;
    } else if (!s.visibility_s.runs.empty()) {
        v["seconds"] = timing_json(s.visibility_s);
        v["native_over_visibility"] = s.visibility_ratio;
    }
    json f = {{"what",
               "the floor: the base point's camera and secondary rays alone through Embree "
               "(no shadow rays, no shading), which every native render traces; POV-Ray's "
               "time at a level over it bounds POV-Ray / native there"}};
    if (!s.floor_message.empty())
        f["message"] = s.floor_message;
    else if (!s.floor_s.runs.empty())
        f["seconds"] = timing_json(s.floor_s);
    v["floor"] = f;
    return v;
}

json time_to_error_json(const BenchSceneResult& s) {
    json levels = json::array();
    int reached = 0;
    for (const ErrorLevel& e : s.time_to_error) {
        json l = {{"rmse", e.error}, {"povray_s", e.povray_s}, {"povray_point", e.povray_value}};
        if (e.native_s > 0) {
            l["native_s"] = e.native_s;
            l["povray_over_native"] = e.ratio;
            ++reached;
        } else {
            l["native_s"] = "not reached";
        }
        if (e.bound > 0) l["bound_povray_over_floor"] = e.bound;
        if (e.process_ratio > 0)
            l["process"] = {{"povray_s", e.povray_process_s},
                            {"native_s", e.native_process_s},
                            {"povray_over_native", e.process_ratio}};
        levels.push_back(l);
    }
    return {{"what",
             "each point of POV-Ray's best front (its Pareto front over all its points): the "
             "native front's tracing time to the same RMSE, interpolated in log-log; the "
             "bound POV-Ray / the floor that no native render beats; the whole processes' "
             "fronts (every point by process time) at the same RMSE"},
            {"levels", levels},
            {"reached", reached},
            {"not_reached", int(s.time_to_error.size()) - reached},
            {"geomean_povray_over_native", s.time_to_error_geomean},
            {"geomean_bound", s.bound_geomean},
            {"geomean_process_povray_over_native", s.process_geomean}};
}

std::string time_to_error_lines(const BenchSceneResult& s) {
    std::string t;
    char line[512];
    int reached = 0;
    for (const ErrorLevel& e : s.time_to_error) {
        if (e.native_s > 0) {
            ++reached;
            std::snprintf(line, sizeof line,
                          "%-18s time to rmse %-9.3g POV-Ray %.3f s (%s), native %.3f s: %.2fx",
                          s.name.c_str(), e.error, e.povray_s, e.povray_value.c_str(), e.native_s,
                          e.ratio);
        } else {
            std::snprintf(line, sizeof line,
                          "%-18s time to rmse %-9.3g POV-Ray %.3f s (%s), native: not reached",
                          s.name.c_str(), e.error, e.povray_s, e.povray_value.c_str());
        }
        t += line;
        if (e.bound > 0) t += fmt(" (at most %.2fx)", e.bound);
        if (e.process_ratio > 0) t += fmt("; whole process %.2fx", e.process_ratio);
        t += "\n";
    }
    if (!s.time_to_error.empty()) {
        std::snprintf(line, sizeof line,
                      "%-18s time to error, POV-Ray / native: geometric mean %s over %d of %zu "
                      "levels of POV-Ray's best front (the others not reached)\n",
                      s.name.c_str(), times(s.time_to_error_geomean).c_str(), reached,
                      s.time_to_error.size());
        t += line;
        if (s.bound_geomean > 0 || s.process_geomean > 0) {
            std::snprintf(line, sizeof line,
                          "%-18s at most %s over the levels (POV-Ray / the floor, %s s: camera "
                          "and secondary rays through Embree alone); whole process %s\n",
                          s.name.c_str(), times(s.bound_geomean).c_str(),
                          s.floor_s.runs.empty() ? "-" : fmt("%.3f", s.floor_s.median).c_str(),
                          times(s.process_geomean).c_str());
            t += line;
        }
    }
    return t;
}

}  // namespace

json to_json(const BenchResult& r) {
    json j;
    j["meta"] = r.meta;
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
        if (!s.time_to_error.empty()) sj["time_to_error"] = time_to_error_json(s);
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
        j["scenes"].push_back(sj);
    }
    const Summary m = summary(r);
    j["summary"] = {{"geomean_povray_over_native_render", m.trace},
                    {"geomean_povray_over_native_process", m.process},
                    {"geomean_time_to_error_povray_over_native", m.time_to_error},
                    {"geomean_time_to_error_bound", m.bound},
                    {"geomean_time_to_error_process_povray_over_native", m.time_to_error_process}};
    return j;
}

std::string bench_table(const BenchResult& r) {
    std::string t;
    char line[512];
    std::snprintf(line, sizeof line, "%-18s %-8s %-14s %-10s %-24s %-24s %-10s %s\n", "scene",
                  "renderer", "knob", "value", "render s (med min-max)", "process s (med min-max)",
                  "rmse", "pareto");
    t += line;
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
                          "%-18s native / Embree alone (the same ray tree, no shading): "
                          "%.2fx (%.3f s against %.3f s)\n",
                          s.name.c_str(), s.visibility_ratio,
                          s.visibility_ratio * s.visibility_s.median, s.visibility_s.median);
            t += line;
        } else if (!s.visibility_message.empty()) {
            std::snprintf(line, sizeof line, "%-18s visibility baseline failed: %.200s\n",
                          s.name.c_str(), s.visibility_message.c_str());
            t += line;
        }
        if (!s.floor_message.empty()) {
            std::snprintf(line, sizeof line, "%-18s visibility floor failed: %.200s\n",
                          s.name.c_str(), s.floor_message.c_str());
            t += line;
        }
        if (s.has_double) {
            std::snprintf(line, sizeof line,
                          "%-18s float / double shading (the reference, same hits): rmse %.3g, "
                          "max_abs %.3g\n",
                          s.name.c_str(), s.float_vs_double.rmse, s.float_vs_double.max_abs);
            t += line;
        }
        t += time_to_error_lines(s);
    }
    const Summary m = summary(r);
    if (m.time_to_error > 0) {
        std::snprintf(line, sizeof line,
                      "geometric mean over the scenes of time to error, POV-Ray's best front / "
                      "native: %.2fx (at most %s: POV-Ray / the floor); whole process %s\n",
                      m.time_to_error, times(m.bound).c_str(),
                      times(m.time_to_error_process).c_str());
        t += line;
    }
    if (m.trace > 0) {
        std::snprintf(line, sizeof line,
                      "geometric mean POV-Ray / native: render %.2fx, whole process %.2fx\n",
                      m.trace, m.process);
        t += line;
    }
    return t;
}

}  // namespace specula
