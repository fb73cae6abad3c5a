// SPDX-License-Identifier: Apache-2.0
// POV-Ray's best front in `specula bench` (benchmark/bench.h): the adaptive settings it is
// measured at beyond the knobs' fixed grids, the Pareto front of a renderer's points, and the
// native front's time to each error level POV-Ray's front reaches.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "benchmark/bench.h"
#include "imaging/error.h"

namespace specula {

namespace {

struct Aa {
    int method;
    double threshold;
    int depth;
    bool jitter;
};

PovrayFrontPoint aa_point(const Aa& a) {
    char t[16];
    std::snprintf(t, sizeof t, "%.1f", a.threshold);
    PovrayFrontPoint p;
    p.aa = {"+A" + std::string(t), "+AM" + std::to_string(a.method), "+R" + std::to_string(a.depth),
            a.jitter ? "+J" : "-J"};
    p.value = "AM" + std::to_string(a.method) + " A" + t + " R" + std::to_string(a.depth) +
              (a.jitter ? " +J" : " -J");
    return p;
}

// An area-light setting on top of an anti-aliasing one (or none: `aa` null, POV-Ray's -A).
PovrayFrontPoint area_point(const Aa* aa, int samples, int adaptive, bool jitter) {
    PovrayFrontPoint p = aa ? aa_point(*aa) : PovrayFrontPoint{"-A", {"-A"}, 0, ""};
    p.area_samples = samples;
    p.area_modifiers = "adaptive " + std::to_string(adaptive) + (jitter ? " jitter" : "");
    p.value += "; area " + std::to_string(samples) + " " + p.area_modifiers;
    return p;
}

// What the quick front keeps: the settings on POV-Ray's best front of two or more benchmark
// scenes in a full run at 480x270 (docs/benchmark.md, "POV-Ray's best front"), from the coarse
// end (one level deep, jittered) to the fine one (four levels deep), less threshold 0 at depth
// 4, whose slightly lower error takes ten to forty times as long.
constexpr Aa kQuickAa[] = {
    {2, 0.2, 1, true},  {2, 0.3, 2, true},  {1, 0.1, 2, false},
    {2, 0.3, 3, false}, {2, 0.2, 3, true},  {2, 0.3, 4, false},
    {2, 0.2, 4, false}, {2, 0.1, 4, false}, {1, 0.1, 4, false},
};
// The area-light settings kept, likewise: few samples subdivided from their corners (adaptive
// 0 and 1), with no anti-aliasing, the coarse one (index 0 of `with` below) or the fine one (1).
constexpr struct {
    int aa, samples, adaptive;
    bool jitter;
} kQuickArea[] = {{-1, 5, 0, false}, {0, 5, 1, false}, {0, 9, 0, false},
                  {1, 5, 0, false},  {1, 5, 0, true},  {1, 5, 1, true}};

}  // namespace

PovrayFront parse_povray_front(const std::string& name) {
    if (name == "none") return PovrayFront::None;
    if (name == "quick") return PovrayFront::Quick;
    if (name == "full") return PovrayFront::Full;
    throw InputError("--povray-front " + name + ": expected none, quick or full");
}

std::vector<PovrayFrontPoint> povray_front_points(PovrayFront mode, bool area_lights) {
    std::vector<PovrayFrontPoint> out;
    if (mode == PovrayFront::None) return out;
    std::vector<Aa> aa;
    if (mode == PovrayFront::Full) {
        for (int method : {1, 2})
            for (double threshold : {0.0, 0.1, 0.2, 0.3})
                for (int depth = 1; depth <= 4; ++depth)
                    for (bool jitter : {false, true})
                        aa.push_back({method, threshold, depth, jitter});
    } else {
        aa.assign(std::begin(kQuickAa), std::end(kQuickAa));
    }
    for (const Aa& a : aa)
        out.push_back(aa_point(a));
    if (!area_lights) return out;
    // Area lights: with no anti-aliasing and with two settings of it (coarse, fine).
    const Aa with[] = {{2, 0.3, 2, false}, {2, 0.1, 3, false}};
    const std::vector<const Aa*> aas = {nullptr, &with[0], &with[1]};
    if (mode == PovrayFront::Full) {
        for (const Aa* a : aas)
            for (int samples : {5, 9, 17})
                for (int adaptive = 0; adaptive <= 2; ++adaptive)
                    for (bool jitter : {false, true})
                        out.push_back(area_point(a, samples, adaptive, jitter));
    } else {
        for (const auto& q : kQuickArea)
            out.push_back(area_point(aas[std::size_t(q.aa + 1)], q.samples, q.adaptive, q.jitter));
    }
    return out;
}

std::string with_area_light_modifiers(const std::string& pov, const std::string& modifiers) {
    if (modifiers.empty()) return pov;
    std::istringstream in(pov);
    std::string out;
    for (std::string line; std::getline(in, line);) {
        out += line + "\n";
        const std::size_t a = line.find_first_not_of(" \t");
        if (a != std::string::npos && line.compare(a, 11, "area_light ") == 0)
            out += line.substr(0, a) + modifiers + "\n";
    }
    return out;
}

std::vector<TimeError> pareto_front(std::vector<TimeError> points) {
    const auto usable = [](const TimeError& p) {
        return std::isfinite(p.seconds) && std::isfinite(p.error) && p.seconds > 0 && p.error > 0;
    };
    points.erase(std::remove_if(points.begin(), points.end(),
                                [&](const TimeError& p) { return !usable(p); }),
                 points.end());
    std::sort(points.begin(), points.end(), [](const TimeError& a, const TimeError& b) {
        return a.seconds != b.seconds ? a.seconds < b.seconds : a.error < b.error;
    });
    std::vector<TimeError> front;
    for (const TimeError& p : points)
        if (front.empty() || p.error < front.back().error) front.push_back(p);
    return front;
}

double time_to_error(const std::vector<TimeError>& front, double error) {
    if (front.empty() || !(error > 0)) return -1;
    if (front.front().error <= error) return front.front().seconds;
    for (std::size_t i = 1; i < front.size(); ++i) {
        const TimeError &a = front[i - 1], &b = front[i];
        if (b.error > error) continue;
        // Error falls as a power of time between two points: a line in log-log.
        const double f =
            (std::log(error) - std::log(a.error)) / (std::log(b.error) - std::log(a.error));
        return std::exp(std::log(a.seconds) + f * (std::log(b.seconds) - std::log(a.seconds)));
    }
    return -1;
}

void set_time_to_error(BenchSceneResult& scene) {
    std::vector<TimeError> native, native_process, povray_process;
    struct Level {
        TimeError at;
        std::string value;
    };
    std::vector<Level> povray;
    for (const BenchSeries& se : scene.series)
        for (const BenchPoint& p : se.points) {
            if (!p.ok()) continue;
            const bool ours = se.renderer == "native";
            // Whole processes: every point, pareto_front picks its own front.
            (ours ? native_process : povray_process).push_back({p.process_s.median, p.error.rmse});
            if (!p.pareto) continue;
            const TimeError te{p.render_s.median, p.error.rmse};
            if (ours)
                native.push_back(te);
            else
                // A knob's point says which knob ("spp 4"); an adaptive one is its own label.
                povray.push_back({te, se.knob == "adaptive" ? p.value : se.knob + " " + p.value});
        }
    native = pareto_front(native);
    native_process = pareto_front(native_process);
    povray_process = pareto_front(povray_process);
    std::sort(povray.begin(), povray.end(),
              [](const Level& a, const Level& b) { return a.at.seconds < b.at.seconds; });
    const double floor_s = scene.floor_s.runs.empty() ? -1 : scene.floor_s.median;
    scene.time_to_error.clear();
    struct Mean {
        double logs = 0;
        int n = 0;
        void add(double ratio) {
            if (!(ratio > 0)) return;
            logs += std::log(ratio);
            ++n;
        }
        double value() const { return n ? std::exp(logs / n) : -1; }
    } ratios, bounds, processes;
    for (const Level& l : povray) {
        // The same point met by two series (a knob at the scene's value) is one level.
        if (!scene.time_to_error.empty() && scene.time_to_error.back().error == l.at.error &&
            scene.time_to_error.back().povray_s == l.at.seconds)
            continue;
        if (!(l.at.seconds > 0 && l.at.error > 0)) continue;
        ErrorLevel e;
        e.error = l.at.error;
        e.povray_s = l.at.seconds;
        e.povray_value = l.value;
        e.native_s = time_to_error(native, e.error);
        if (e.native_s > 0) e.ratio = e.povray_s / e.native_s;
        if (floor_s > 0) e.bound = e.povray_s / floor_s;
        e.povray_process_s = time_to_error(povray_process, e.error);
        e.native_process_s = time_to_error(native_process, e.error);
        if (e.povray_process_s > 0 && e.native_process_s > 0)
            e.process_ratio = e.povray_process_s / e.native_process_s;
        ratios.add(e.ratio);
        bounds.add(e.bound);
        processes.add(e.process_ratio);
        scene.time_to_error.push_back(e);
    }
    scene.time_to_error_geomean = ratios.value();
    scene.bound_geomean = bounds.value();
    scene.process_geomean = processes.value();
}

}  // namespace specula
