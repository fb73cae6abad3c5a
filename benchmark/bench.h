// SPDX-License-Identifier: Apache-2.0
// `specula bench`: run time against error. For each benchmark scene (bench/scenes/<name>/,
// docs/benchmark.md) and each quality knob its manifest lists, the native renderer and
// POV-Ray at its matching settings render every knob value several times in the same run;
// each point records the in-render time (ours from `specula render`, POV-Ray's "Trace Time")
// beside the whole-process time (median, min, max) and the error against a converged native
// reference, computed with the validation metrics. Written as bench.json, a terminal table
// and bench.html (log-log plots of error against time, the Pareto fronts marked).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "sceneio/scene_overrides.h"
#include "validation/metrics.h"

namespace specula {

/// What a knob turns. Spp: the native renderer's samples per pixel (perfect squares n^2,
/// matched by POV-Ray's `+A0.0 +AM1 +Rn -J`, which traces an n x n grid plus the centre);
/// AreaSamples: samples1 = samples2 = N on every area light (the same in both renderers);
/// Parameter: scene values set through JSON pointers (a texture filter, a mesh's shading);
/// ErrorTarget: the native renderer's adaptive sampling (`render --error-target E`), no
/// POV-Ray match.
/// Float against double (`specula render --precision double`) is not a manifest knob: every
/// scene's base point is also rendered in double, a native-only "precision" series, and
/// BenchSceneResult::float_vs_double compares the two images.
enum class KnobKind { Spp, AreaSamples, ErrorTarget, Parameter };

struct BenchKnob {
    std::string name;  // "spp", "area_samples", "error_target", or a parameter knob's name
    KnobKind kind = KnobKind::Spp;
    std::vector<nlohmann::json> values;
    std::vector<std::string> pointers;  // Parameter: each set to the value
    bool povray = true;                 // POV-Ray has a matching setting
};

/// bench/scenes/<name>/bench.json (docs/benchmark.md).
struct BenchSceneSpec {
    std::string name, dir, description;
    std::string manifest, scene_file;      // absolute
    int width = 0, height = 0;             // the scene's image size
    std::vector<std::string> area_lights;  // JSON pointers of its area lights
    std::vector<BenchKnob> knobs;
    int ref_spp = 64;
    int ref_area_samples = 0;                  // 0: the scene's own
    std::vector<SceneOverride> ref_overrides;  // reference.set
};

/// Reads every <dir>/<name>/bench.json, sorted by name; `only` (names) selects. InputError
/// naming the file and JSON pointer on any problem, and for a name in `only` not found.
std::vector<BenchSceneSpec> load_bench_suite(const std::string& dir,
                                             const std::vector<std::string>& only = {});

/// Which of POV-Ray's own adaptive settings each scene is also measured at (its best front,
/// docs/benchmark.md): none, a compact set chosen to cover that front, or every combination.
enum class PovrayFront { None, Quick, Full };

/// "none", "quick", "full" -> the front; InputError otherwise.
PovrayFront parse_povray_front(const std::string& name);

/// One POV-Ray-only point of the front: its anti-aliasing flags and, on scenes with area
/// lights, the samples per axis (0: the scene's) and what `area_modifiers` adds to each area
/// light ("adaptive 1", "jitter", both, or "").
struct PovrayFrontPoint {
    std::string value;  // a short label ("AM2 A0.1 R3 -J; area 9 adaptive 1")
    std::vector<std::string> aa;
    int area_samples = 0;
    std::string area_modifiers;
};

/// The front's points for a scene: anti-aliasing methods 1 and 2, thresholds 0.0 to 0.3,
/// depths 1 to 4, jitter off and on (Full: every combination; Quick: those that reach the
/// front on the benchmark's scenes); with area lights, also `adaptive` 0 to 2 and `jitter` on
/// 5, 9 and 17 samples per axis, without and with anti-aliasing.
std::vector<PovrayFrontPoint> povray_front_points(PovrayFront mode, bool area_lights);

/// The exported scene with `modifiers` added to every area light (a line of its own after each
/// `area_light` line, which the area template writes first): POV-Ray's adaptive and jitter
/// settings, which have no native counterpart. Unchanged when `modifiers` is empty.
std::string with_area_light_modifiers(const std::string& pov, const std::string& modifiers);

/// A point of a front: its tracing seconds and its error.
struct TimeError {
    double seconds = 0, error = 0;
};

/// The Pareto front of `points` (time against error, lower is better in both), sorted by
/// time: each point faster than the next, and more wrong. Points with a time or an error
/// that is not positive and finite are left out.
std::vector<TimeError> pareto_front(std::vector<TimeError> points);

/// The time `front` (pareto_front's order) needs to reach `error`, interpolated linearly in
/// log time against log error between the two points around it; its fastest point's time
/// when that point is already at most `error` (the front reaches it no later); -1 when no
/// point of it reaches `error` (not reached).
double time_to_error(const std::vector<TimeError>& front, double error);

struct BenchOptions {
    std::string suite_dir, out_dir;
    std::vector<std::string> only;
    /// Quick looks: only these knobs (names); the spp knob's values replaced (each a square);
    /// the references' samples per pixel replaced (>= 4; the level below is a quarter).
    std::vector<std::string> knobs;
    std::vector<int> spp;
    int ref_spp = 0;
    int repetitions = 3;
    int width = 0, height = 0;  // > 0: every scene at this size (a quick look)
    int threads = 0;            // 0: all cores; passed to both renderers explicitly
    bool povray = true;         // false: native rows only
    PovrayFront povray_front = PovrayFront::Quick;
    std::string specula_binary;  // the `specula` that renders the native points
    std::string povray_binary;   // "" = $SPECULA_POVRAY, then PATH
    double povray_timeout_s = 600;
    std::string ocio_config;
    /// (renders done, renders total, what starts now).
    std::function<void(int, int, const std::string&)> progress;
};

/// Several repetitions of one time: median (the mean of the middle two for an even count),
/// min, max, and every run in order.
struct Timing {
    double median = 0, min = 0, max = 0;
    std::vector<double> runs;
};
Timing timing_of(std::vector<double> runs);

/// The tracing seconds of `specula render`'s summary line: in-render time less the set-up
/// ("out.exr: 1920x1080, 16 spp, 2.345 s (4.567 s CPU; set-up 0.045 s), ..." -> 2.300), the
/// counterpart of POV-Ray's trace time; the in-render time when no set-up is stated; -1 when
/// the line is absent.
double parse_render_seconds(const std::string& out);

/// The seconds of `specula render --visibility-baseline`'s line ("visibility baseline (packets
/// rays): 0.187 s (...)"): the same camera and shadow rays through Embree alone, no shading;
/// -1 when the line is absent.
double parse_visibility_seconds(const std::string& out);

/// The secondary (reflected, refracted, continued) rays of `specula render`'s summary line;
/// -1 when it states none. A render with none is a primary-ray one: the visibility baseline
/// then traces every ray it traces.
long long parse_secondary_rays(const std::string& out);

struct BenchPoint {
    std::string value;     // the knob's value as text ("16", "mipmap")
    std::string settings;  // what the renderer was given ("--spp 16", "+A0.0 +AM1 +R4 -J")
    Timing render_s;       // tracing: ours after the set-up (parse_render_seconds), POV-Ray's trace
    Timing process_s;      // the whole process
    Metrics error;         // against the reference
    bool pareto = false;   // on its renderer's Pareto front in this scene
    std::string image;     // the last repetition's image, relative to the out folder
    std::string message;   // why the point has no result, else ""
    bool ok() const { return message.empty(); }
};

/// One error level of POV-Ray's best front (a point of it) and the native front's time to it.
struct ErrorLevel {
    double error = 0;          // RMSE
    double povray_s = 0;       // POV-Ray's tracing at it
    std::string povray_value;  // which POV-Ray point
    double native_s = -1;      // time_to_error on the native front; -1: not reached
    double ratio = -1;         // povray_s / native_s; -1: not reached
    /// povray_s / the scene's floor (BenchSceneResult::floor_s): no native render reaches
    /// this level sooner than the floor, so no ratio above this one; -1 without a floor.
    double bound = -1;
    /// The same level on the whole processes' fronts (every point, by process time): each
    /// renderer's time to it, and POV-Ray / native; -1: not reached.
    double povray_process_s = -1, native_process_s = -1, process_ratio = -1;
};

struct BenchSeries {
    std::string renderer;  // "native" or "povray"
    std::string knob;
    std::vector<BenchPoint> points;
};

struct BenchSceneResult {
    std::string name, description;
    int width = 0, height = 0;
    std::string reference;  // relative to the out folder
    std::string ref_settings;
    double ref_s = 0;  // its in-render time (when rendered in this run or recorded)
    bool ref_cached = false;
    /// Convergence: the reference against the one a level below (spp / 4, area samples / 2).
    std::string low_settings;
    Metrics ref_vs_low;
    /// The base point (knobs at the scene's values, 1 spp): native against POV-Ray's image,
    /// and the trace-time ratio POV-Ray / native; ratio < 0 when either is missing.
    Metrics native_vs_povray;
    double trace_ratio = -1, process_ratio = -1;
    /// The base point's rays through Embree alone (8-wide packets, no shading; `specula render
    /// --visibility-baseline packets`), measured beside the native base point in the same run,
    /// and native tracing / that time; ratio < 0 when either is missing. The baseline traces
    /// the render's ray tree: camera rays, the secondary rays its materials ask for, and the
    /// shadow rays of every hit (`primary_only`: the render has no secondary rays).
    Timing visibility_s;
    double visibility_ratio = -1;
    bool primary_only = false;
    std::string visibility_message;  // why there is no baseline, else ""
    /// The floor: the base point's camera and secondary rays alone through Embree
    /// (`--visibility-rays unshadowed`), the rays whose nearest hit every render must find at
    /// one sample per pixel; no native point is faster. Empty runs when not measured.
    Timing floor_s;
    std::string floor_message;  // why there is no floor, else ""
    double bound_geomean = -1;  // of the levels' bounds, -1 when there are none""
    /// The base point with its local shading in double (`--precision double`, the reference
    /// of docs/architecture.md "Precision"; also the "precision" series' second point) against the
    /// float one: float's shading error in this scene, the hits and shadows being the same.
    Metrics float_vs_double;
    bool has_double = false;
    std::vector<BenchSeries> series;
    /// Every error level of POV-Ray's best front (its Pareto front over all its points), with
    /// the native front's time to it (set_time_to_error); the geometric mean of the ratios of
    /// the levels reached, -1 when none is.
    std::vector<ErrorLevel> time_to_error;
    double time_to_error_geomean = -1;
    double process_geomean = -1;  // of the levels' process ratios reached, -1 when none is
};

/// Fills scene.time_to_error from its points marked on their fronts (mark_pareto).
void set_time_to_error(BenchSceneResult& scene);

struct BenchResult {
    nlohmann::json meta;  // machine, load, versions, options
    std::vector<BenchSceneResult> scenes;
    std::string json_path, html_path;
};

/// Runs the benchmark and writes bench.json and bench.html (and one SVG per scene) into
/// opts.out_dir. References are cached there (references/), keyed by the scene text and the
/// settings. A failing render is recorded in its point; bad options or manifests throw.
BenchResult run_bench(const BenchOptions& opts);

/// Marks each series' points on their renderer's Pareto front within each scene: no point of
/// the same renderer is at most as slow and at most as wrong, and better in one of the two.
void mark_pareto(BenchSceneResult& scene);

nlohmann::json to_json(const BenchResult& r);

/// The terminal table: one line per point, then the per-scene ratios and their geometric mean.
std::string bench_table(const BenchResult& r);

/// The plot of one scene: log-log RMSE against in-render time, one curve per renderer and
/// knob, the Pareto fronts drawn as steps and their points ringed. Self-contained SVG.
std::string bench_svg(const BenchSceneResult& s);

/// bench.html: the machine, the summary table, each scene's plot and table; no script, no
/// network, every image relative.
std::string bench_html(const BenchResult& r);

}  // namespace specula
