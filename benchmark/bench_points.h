// SPDX-License-Identifier: Apache-2.0
// What the files of `specula bench` share among themselves (benchmark/bench.h is what programs
// use): the setting one point renders, the Runner that renders it with the real programs
// (bench_points.cpp) and the cached native references (bench_references.cpp), which
// bench_run.cpp puts together into the run.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "benchmark/bench.h"
#include "imaging/image.h"
#include "validation/povray_runner.h"
#include "validation/process.h"

namespace specula {

class ColorManager;

namespace bench {

std::string slurp(const std::filesystem::path& p);

std::string joined(const std::vector<std::string>& v);

// What one point renders: the scene's overrides, samples per pixel, the native renderer's
// own options (render's --error-target and --seed; 0 = not given: a reference has a seed of
// its own, so that it shares no sample with the points it judges), and POV-Ray's own
// anti-aliasing flags (empty: povray_aa(spp)) and area-light modifiers, for the points of its
// front.
struct Setting {
    std::vector<SceneOverride> overrides;
    int spp = 1;
    double error_target = 0;
    std::uint32_t seed = 0;
    std::vector<std::string> povray_args;
    std::string area_modifiers;
    // Every sample traces every ray of an area light (render --area-light-rays full): the
    // references' setting, the best image per sample.
    bool full_area_rays = false;
    std::string key() const {
        std::string k = "spp=" + std::to_string(spp);
        if (full_area_rays) k += " area_light_rays=full";
        if (error_target > 0) k += " error_target=" + number_text(error_target);
        if (seed) k += " seed=" + std::to_string(seed);
        for (const SceneOverride& o : overrides)
            k += " " + override_text(o);
        for (const std::string& a : povray_args)
            k += " " + a;
        if (!area_modifiers.empty()) k += " area: " + area_modifiers;
        return k;
    }
    // render's arguments for the options above that are given.
    std::vector<std::string> native_args() const {
        std::vector<std::string> a;
        if (error_target > 0) a.insert(a.end(), {"--error-target", number_text(error_target)});
        if (seed) a.insert(a.end(), {"--seed", std::to_string(seed)});
        if (full_area_rays) a.insert(a.end(), {"--area-light-rays", "full"});
        return a;
    }
    // The shortest text that reads back as `v` (JSON's number form).
    static std::string number_text(double v) { return nlohmann::json(v).dump(); }
};

// POV-Ray's supersampling matching `spp` = n^2: every pixel (threshold 0), an n x n grid plus
// the centre (method 1, tracetask.cpp SupersampleOnePixel), no jitter. 1: no anti-aliasing.
std::vector<std::string> povray_aa(int spp);

// Renders the points: the native renderer as `specula render` processes, POV-Ray through
// PovrayRunner, each `reps` times.
class Runner {
  public:
    Runner(const BenchOptions& o, const ColorManager& cm, int threads);

    const PovrayRunner& povray() const { return pov_; }

    struct Native {
        std::vector<double> render_s, process_s;
        long long secondary_rays = -1;  // the last repetition's
        Image image;
        std::string message;
    };

    // `specula render` of `set`, `reps` times, writing `exr` (kept by the caller or not).
    // `extra`: more arguments (a render option such as `--precision double`).
    Native native(const BenchSceneSpec& s, const Setting& set, int reps,
                  const std::filesystem::path& exr, const std::vector<std::string>& extra = {});

    // The same rays as `native` at `set`, through Embree alone in packets, `reps` times: their
    // seconds, or why there are none. `rays`: `specula render --visibility-rays` (all of them,
    // or "unshadowed": the floor).
    std::pair<std::vector<double>, std::string> visibility(const BenchSceneSpec& s,
                                                           const Setting& set, int reps,
                                                           const std::filesystem::path& exr,
                                                           const std::string& rays = "all");

    struct Pov {
        std::vector<double> render_s, process_s;
        Image image;
        std::string message;
        std::string args;
    };

    Pov povray_point(const BenchSceneSpec& s, const Setting& set, int reps,
                     const std::filesystem::path& dir);

  private:
    detail::ProcessSpec render_process(const BenchSceneSpec& s, const Setting& set,
                                       const std::filesystem::path& exr,
                                       const std::vector<std::string>& extra) const;

    // Runs `p` `reps` times, handing each run and its output to `each`; "" or why it failed.
    template <class Each>
    static std::string repeat(const detail::ProcessSpec& p, int reps, Each each);

    static PovrayOptions povray_options(const BenchOptions& o, int threads);

    const BenchOptions& o_;
    const ColorManager& cm_;
    int threads_;
    PovrayRunner pov_;
    std::vector<std::string> env_;
};

// A point from one renderer's repetitions (Runner::Native or Runner::Pov): its times, and
// the error of its last image against the reference; or why it has none.
template <class Run>
void measured(BenchPoint& p, const Run& r, const Image& reference, const ColorManager& cm) {
    p.message = r.message;
    if (!p.ok()) return;
    p.render_s = timing_of(r.render_s);
    p.process_s = timing_of(r.process_s);
    p.error = compare_images(r.image, reference, cm);
}

struct Reference {
    Image image;
    double seconds = 0;
    bool cached = false;
    std::string file;  // relative to the out folder
};

// The native render of `set`, cached in <out>/references/ by the scene text with the overrides,
// the samples and the version: a second run (or a larger --repetitions) reuses it.
Reference reference(Runner& run, const BenchSceneSpec& s, const Setting& set,
                    const std::filesystem::path& out, const std::string& tag);

}  // namespace bench

}  // namespace specula
