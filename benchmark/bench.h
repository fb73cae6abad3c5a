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

struct BenchOptions {
    std::string suite_dir, out_dir;
    std::vector<std::string> only;
    /// Quick looks: only these knobs (names); the spp knob's values replaced (each a square);
    /// the references' samples per pixel replaced (>= 4; the level below is a quarter).
    std::vector<std::string> knobs;
    std::vector<int> spp;
    int ref_spp = 0;
    int repetitions = 3;
    int width = 0, height = 0;   // > 0: every scene at this size (a quick look)
    int threads = 0;             // 0: all cores; passed to both renderers explicitly
    bool povray = true;          // false: native rows only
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
    /// camera rays and the shadow rays of their hits: every ray of the render only when the
    /// render has no secondary rays (`primary_only`).
    Timing visibility_s;
    double visibility_ratio = -1;
    bool primary_only = false;
    std::string visibility_message;  // why there is no baseline, else ""
    /// The base point with its local shading in double (`--precision double`, the reference
    /// of docs/architecture.md "Precision"; also the "precision" series' second point) against the
    /// float one: float's shading error in this scene, the hits and shadows being the same.
    Metrics float_vs_double;
    bool has_double = false;
    std::vector<BenchSeries> series;
};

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
