// SPDX-License-Identifier: Apache-2.0
// Running `specula bench` (benchmark/bench.h): the manifests' knobs turned into settings, each
// distinct setting measured once per renderer (bench_points.cpp) against the scene's reference
// (bench_references.cpp), the machine and its load recorded, and bench.json and bench.html
// rewritten after every scene.
#include <sys/utsname.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include <nlohmann/json.hpp>

#include "benchmark/bench.h"
#include "benchmark/bench_points.h"
#include "imaging/color.h"
#include "imaging/error.h"
#include "imaging/image_io.h"
#include "materials/params/format.h"

#ifndef SPECULA_VERSION
#define SPECULA_VERSION "unknown"
#endif

namespace specula {

namespace fs = std::filesystem;
using bench::Reference;
using bench::Runner;
using bench::Setting;
using nlohmann::json;

namespace {

std::string first_line_with(const std::string& file, const std::string& key) {
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);)
        if (line.rfind(key, 0) == 0) return line;
    return "";
}

// The machine as the figures need it: CPU, cores, load before and after (other work shares
// a VM; the load says how noisy the times are).
json machine() {
    json m;
    const std::string cpu = first_line_with("/proc/cpuinfo", "model name");
    m["cpu"] = cpu.empty() ? "unknown" : cpu.substr(cpu.find(':') + 2);
    m["cores"] = std::max(1u, std::thread::hardware_concurrency());
    utsname u{};
    if (uname(&u) == 0) m["system"] = std::string(u.sysname) + " " + u.release + " " + u.machine;
    return m;
}

std::string loadavg() {
    std::string s = bench::slurp("/proc/loadavg");
    while (!s.empty() && (s.back() == '\n'))
        s.pop_back();
    return s;
}

std::string utc_now() {
    const std::time_t t = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
    return buf;
}

// A knob's value as the tables and plots name it: an error target given with a first net or
// an area light's samples, as "0.002 spp 4 area 8".
std::string value_text(const json& v) {
    if (v.is_string()) return v.get<std::string>();
    if (!v.is_object() || !v.contains("target")) return v.dump();
    std::string t = v["target"].dump();
    if (v.contains("spp")) t += " spp " + v["spp"].dump();
    if (v.contains("area_samples")) t += " area " + v["area_samples"].dump();
    return t;
}

std::vector<SceneOverride> area_overrides(const BenchSceneSpec& s, int n) {
    std::vector<SceneOverride> out;
    for (const std::string& l : s.area_lights) {
        out.push_back({l + "/samples1", n});
        out.push_back({l + "/samples2", n});
    }
    return out;
}

// The base setting: the scene as written at 1 spp (the resolution override only).
Setting base_setting(const std::vector<SceneOverride>& size) {
    Setting s;
    s.overrides = size;
    return s;
}

Setting knob_setting(const BenchSceneSpec& s, const BenchKnob& k, const json& v,
                     const std::vector<SceneOverride>& size) {
    Setting set = base_setting(size);
    switch (k.kind) {
        case KnobKind::Spp:
            set.spp = v.get<int>();
            break;
        case KnobKind::ErrorTarget:
            if (!v.is_object()) {
                set.error_target = v.get<double>();
                break;
            }
            set.error_target = v["target"].get<double>();
            set.spp = v.value("spp", 1);
            if (v.contains("area_samples"))
                for (SceneOverride& o : area_overrides(s, v["area_samples"].get<int>()))
                    set.overrides.push_back(o);
            break;
        case KnobKind::AreaSamples:
            for (SceneOverride& o : area_overrides(s, v.get<int>()))
                set.overrides.push_back(o);
            break;
        case KnobKind::Parameter:
            for (const std::string& p : k.pointers)
                set.overrides.push_back({p, v});
            break;
    }
    return set;
}

std::string native_settings(const Setting& set, const std::vector<SceneOverride>& size) {
    std::string t = "--spp " + std::to_string(set.spp);
    for (const std::string& a : set.native_args())
        t += " " + a;
    for (std::size_t i = size.size(); i < set.overrides.size(); ++i)
        t += " --set " + override_text(set.overrides[i]);
    return t;
}

}  // namespace

// The samples a render takes (renderer/render.cpp), and so what a point or a reference may ask:
// beyond it every child render would fail.
constexpr int kMaxBenchSpp = 65536;

BenchResult run_bench(const BenchOptions& opts) {
    if (opts.repetitions < 1) throw InputError("--repetitions: expected at least 1");
    if (opts.specula_binary.empty()) throw InputError("specula bench: no specula binary to run");
    std::vector<BenchSceneSpec> specs = load_bench_suite(opts.suite_dir, opts.only);
    for (int n : opts.spp) {
        const int r = int(std::lround(std::sqrt(double(n))));
        if (n < 1 || r * r != n || n > kMaxBenchSpp)
            throw InputError("--spp " + std::to_string(n) +
                             ": expected perfect squares (1, 4, 9, 16, ...) up to " +
                             std::to_string(kMaxBenchSpp) +
                             ", as render takes: POV-Ray's match is an n x n grid");
    }
    if (opts.ref_spp != 0 && (opts.ref_spp < 4 || opts.ref_spp > kMaxBenchSpp))
        throw InputError("--ref-spp " + std::to_string(opts.ref_spp) +
                         ": expected at least 4 (its convergence check is a quarter of it) and at "
                         "most " +
                         std::to_string(kMaxBenchSpp) + ", as render takes");
    const auto named = [&](const std::string& knob) {
        return std::find(opts.knobs.begin(), opts.knobs.end(), knob) != opts.knobs.end();
    };
    // Float against the double-precision reference: a render option, not a manifest knob, so
    // every scene has it; `--knob` leaves it out unless named.
    const bool with_precision = opts.knobs.empty() || named("precision");
    std::vector<std::string> known = {"precision"};
    for (const BenchSceneSpec& s : specs)
        for (const BenchKnob& k : s.knobs)
            if (std::find(known.begin(), known.end(), k.name) == known.end())
                known.push_back(k.name);
    for (const std::string& name : opts.knobs) {
        if (std::find(known.begin(), known.end(), name) != known.end()) continue;
        std::string list;
        for (const std::string& k : known)
            list += (list.empty() ? "" : ", ") + k;
        throw InputError("--knob " + printable(name) + ": expected one of " + list +
                         " (the knobs of the scenes selected)");
    }
    for (BenchSceneSpec& s : specs) {
        if (opts.ref_spp > 0) s.ref_spp = opts.ref_spp;
        std::vector<BenchKnob> kept;
        for (BenchKnob& k : s.knobs) {
            if (!opts.knobs.empty() && !named(k.name)) {
                // The precision pair is the base point's: 1 spp stays measured for it.
                if (k.kind != KnobKind::Spp || !with_precision) continue;
                k.values = {1};
            } else if (k.kind == KnobKind::Spp && !opts.spp.empty()) {
                k.values.assign(opts.spp.begin(), opts.spp.end());
            }
            kept.push_back(std::move(k));
        }
        s.knobs = std::move(kept);
    }
    const ColorManager cm = opts.ocio_config.empty()
                                ? ColorManager::from_environment(SPECULA_DEFAULT_OCIO_CONFIG)
                                : ColorManager(opts.ocio_config);
    const int threads =
        opts.threads > 0 ? opts.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    const fs::path out = fs::absolute(opts.out_dir).lexically_normal();
    fs::create_directories(out);
    Runner run(opts, cm, threads);
    const bool with_povray = opts.povray && !run.povray().binary().empty();

    BenchResult res;
    json& meta = res.meta;
    meta["machine"] = machine();
    meta["started"] = utc_now();
    meta["load_before"] = loadavg();
    meta["specula_version"] = SPECULA_VERSION;
    meta["povray_version"] = with_povray ? run.povray().version() : "not run";
    meta["options"] = {{"suite", fs::absolute(opts.suite_dir).lexically_normal().string()},
                       {"repetitions", opts.repetitions},
                       {"threads", threads},
                       {"resolution", opts.width > 0 ? std::to_string(opts.width) + "x" +
                                                           std::to_string(opts.height)
                                                     : "as each scene"},
                       {"povray", with_povray},
                       {"povray_front", opts.povray_front == PovrayFront::None    ? "none"
                                        : opts.povray_front == PovrayFront::Quick ? "quick"
                                                                                  : "full"}};

    // Renders in all, for progress: each distinct setting per renderer, plus per scene the two
    // references, the visibility baseline and floor, and the double render.
    int total = 0, done = 0;
    std::map<std::string, std::vector<PovrayFrontPoint>> front_points;
    for (const BenchSceneSpec& s : specs) {
        if (with_povray)
            front_points[s.name] = povray_front_points(opts.povray_front, !s.area_lights.empty());
        total += 4 + with_precision + int(front_points[s.name].size());
        for (const BenchKnob& k : s.knobs)
            total += int(k.values.size()) * (with_povray && k.povray ? 2 : 1);
    }
    const auto step = [&](const std::string& what) {
        if (opts.progress) opts.progress(done, total, what);
        ++done;
    };

    res.json_path = (out / "bench.json").string();
    res.html_path = (out / "bench.html").string();
    // Written after every scene, so a long run that is stopped keeps what it measured.
    // Until the last scene is in, the files say how far the run got: a run stopped midway
    // (Ctrl-C, a CI timeout) leaves them marked partial.
    const auto write_outputs = [&] {
        if (res.scenes.size() < specs.size())
            meta["partial"] = {{"scenes_done", res.scenes.size()}, {"scenes", specs.size()}};
        else
            meta.erase("partial");
        meta["finished"] = utc_now();
        meta["load_after"] = loadavg();
        for (const BenchSceneResult& s : res.scenes)
            std::ofstream(out / ("plot_" + s.name + ".svg")) << bench_svg(s);
        std::ofstream(res.json_path) << to_json(res).dump(1) << "\n";
        std::ofstream(res.html_path) << bench_html(res);
    };

    for (const BenchSceneSpec& s : specs) {
        BenchSceneResult sr;
        sr.name = s.name;
        sr.description = s.description;
        std::vector<SceneOverride> size;
        sr.width = s.width;
        sr.height = s.height;
        if (opts.width > 0) {
            size = {{"/image/width", opts.width}, {"/image/height", opts.height}};
            sr.width = opts.width;
            sr.height = opts.height;
            // A description names the scene's own size ("at 1920x1080"); the page states the
            // size this run measured.
            const std::string own = std::to_string(s.width) + "x" + std::to_string(s.height);
            const std::string run = std::to_string(opts.width) + "x" + std::to_string(opts.height);
            if (const std::size_t at = sr.description.find("at " + own); at != std::string::npos)
                sr.description.replace(
                    at, 3 + own.size(),
                    "at " + run + " (--resolution; its own size is " + own + ")");
        }
        const fs::path work = out / "work" / s.name;
        fs::create_directories(work);

        // The reference and the level below it (a quarter of the samples per pixel, half the
        // area-light samples per axis): their distance bounds how far the reference is from
        // converged.
        // Each of its own seed, so that neither shares a sample with the other or with a point
        // (the pixels' samples are one sequence per seed: renderer/sampler.h).
        Setting ref = base_setting(size);
        ref.spp = s.ref_spp;
        ref.seed = 1;
        ref.full_area_rays = true;
        Setting low = ref;
        low.spp = s.ref_spp / 4;
        low.seed = 2;
        if (s.ref_area_samples > 0) {
            for (SceneOverride& o : area_overrides(s, s.ref_area_samples))
                ref.overrides.push_back(o);
            for (SceneOverride& o : area_overrides(s, std::max(1, s.ref_area_samples / 2)))
                low.overrides.push_back(o);
        }
        for (const SceneOverride& o : s.ref_overrides) {
            ref.overrides.push_back(o);
            low.overrides.push_back(o);
        }
        step(s.name + ": reference");
        const Reference rimg = bench::reference(run, s, ref, out, "ref");
        step(s.name + ": reference, one level below");
        const Reference limg = bench::reference(run, s, low, out, "low");
        sr.reference = rimg.file;
        sr.ref_settings = native_settings(ref, size);
        sr.low_settings = native_settings(low, size);
        sr.ref_s = rimg.seconds;
        sr.ref_cached = rimg.cached;
        sr.ref_vs_low = compare_images(limg.image, rimg.image, cm);
        write_png8((out / ("references/" + s.name + ".png")).string(), cm.to_display(rimg.image));

        // Points with the same setting (a knob at the scene's own value) are measured once.
        std::map<std::string, BenchPoint> native_done, povray_done;
        std::map<std::string, Image> base_images;
        BenchSeries precision{"native", "precision", {}};
        for (const BenchKnob& k : s.knobs) {
            BenchSeries nat{"native", k.name, {}}, pov{"povray", k.name, {}};
            for (const json& v : k.values) {
                const Setting set = knob_setting(s, k, v, size);
                const std::string key = set.key();
                const bool is_base = key == base_setting(size).key();
                const std::string label = s.name + ": " + k.name + " " + value_text(v);
                if (!native_done.count(key)) {
                    step(label + " (native)");
                    BenchPoint p;
                    p.value = value_text(v);
                    p.settings = native_settings(set, size);
                    Runner::Native n = run.native(s, set, opts.repetitions, work / "native.exr");
                    bench::measured(p, n, rimg.image, cm);
                    if (p.ok() && is_base) {
                        base_images["native"] = std::move(n.image);
                        sr.primary_only = n.secondary_rays == 0;
                    }
                    native_done[key] = p;
                    // Embree alone on the base point's rays, right after it: the same minutes.
                    if (is_base && p.ok()) {
                        step(s.name + ": visibility baseline");
                        auto [seconds, why] =
                            run.visibility(s, set, opts.repetitions, work / "visibility.exr");
                        sr.visibility_message = why;
                        if (why.empty()) {
                            sr.visibility_s = timing_of(seconds);
                            if (sr.visibility_s.median > 0)
                                sr.visibility_ratio = p.render_s.median / sr.visibility_s.median;
                        }
                        step(s.name + ": visibility floor");
                        auto [floor_runs, fwhy] = run.visibility(
                            s, set, opts.repetitions, work / "visibility.exr", "unshadowed");
                        sr.floor_message = fwhy;
                        if (fwhy.empty()) sr.floor_s = timing_of(floor_runs);
                    }
                    // The same point with the local shading in double: float's own error.
                    if (is_base && p.ok() && with_precision) {
                        step(s.name + ": precision double (native)");
                        BenchPoint f = p, d;
                        f.value = "float";
                        d.value = "double";
                        d.settings = p.settings + " --precision double";
                        Runner::Native dn =
                            run.native(s, set, opts.repetitions, work / "double.exr",
                                       {"--precision", "double"});
                        bench::measured(d, dn, rimg.image, cm);
                        if (d.ok()) {
                            sr.float_vs_double =
                                compare_images(base_images["native"], dn.image, cm);
                            sr.has_double = true;
                        }
                        precision.points = {f, d};
                        fs::remove(work / "double.exr");
                    }
                } else {
                    --total;
                }
                BenchPoint np = native_done[key];
                np.value = value_text(v);
                nat.points.push_back(np);
                if (!with_povray || !k.povray) continue;
                if (!povray_done.count(key)) {
                    step(label + " (POV-Ray)");
                    BenchPoint p;
                    p.value = value_text(v);
                    Runner::Pov r = run.povray_point(s, set, opts.repetitions, work / "povray");
                    p.settings = r.args;
                    bench::measured(p, r, rimg.image, cm);
                    if (p.ok() && is_base) base_images["povray"] = std::move(r.image);
                    povray_done[key] = p;
                } else {
                    --total;
                }
                BenchPoint pp = povray_done[key];
                pp.value = value_text(v);
                pov.points.push_back(pp);
            }
            sr.series.push_back(std::move(nat));
            if (!pov.points.empty()) sr.series.push_back(std::move(pov));
        }
        if (!precision.points.empty()) sr.series.push_back(std::move(precision));
        // POV-Ray's own adaptive settings: points of its front with no native counterpart.
        BenchSeries front{"povray", "adaptive", {}};
        for (const PovrayFrontPoint& f : front_points[s.name]) {
            Setting set = base_setting(size);
            set.povray_args = f.aa;
            set.area_modifiers = f.area_modifiers;
            if (f.area_samples > 0)
                for (SceneOverride& o : area_overrides(s, f.area_samples))
                    set.overrides.push_back(o);
            step(s.name + ": POV-Ray " + f.value);
            BenchPoint p;
            p.value = f.value;
            Runner::Pov r = run.povray_point(s, set, opts.repetitions, work / "povray");
            p.settings =
                r.args + (f.area_modifiers.empty()
                              ? ""
                              : "; area_light " + std::to_string(f.area_samples) + "x" +
                                    std::to_string(f.area_samples) + " " + f.area_modifiers);
            bench::measured(p, r, rimg.image, cm);
            front.points.push_back(std::move(p));
        }
        if (!front.points.empty()) sr.series.push_back(std::move(front));
        if (sr.visibility_s.runs.empty() && sr.visibility_message.empty())
            total -= 2 + with_precision;  // no base point measured: no baseline, floor or double
        // The base point side by side: the images must agree, then the ratios mean something.
        const std::string base = base_setting(size).key();
        if (native_done.count(base) && povray_done.count(base) && base_images.count("native") &&
            base_images.count("povray")) {
            const BenchPoint &n = native_done[base], &p = povray_done[base];
            sr.native_vs_povray = compare_images(base_images["native"], base_images["povray"], cm);
            // POV-Ray states its trace time in milliseconds: a trace it reports as 0 s is below
            // that resolution, and the ratio stays unknown rather than becoming 0.
            if (n.render_s.median > 0 && p.render_s.median > 0)
                sr.trace_ratio = p.render_s.median / n.render_s.median;
            if (n.process_s.median > 0) sr.process_ratio = p.process_s.median / n.process_s.median;
        }
        mark_pareto(sr);
        set_time_to_error(sr);
        res.scenes.push_back(std::move(sr));
        fs::remove(work / "native.exr");
        write_outputs();
    }
    write_outputs();
    return res;
}

void mark_pareto(BenchSceneResult& scene) {
    for (BenchSeries& a : scene.series)
        for (BenchPoint& p : a.points) {
            if (!p.ok()) continue;
            p.pareto = true;
            for (const BenchSeries& b : scene.series) {
                if (b.renderer != a.renderer) continue;
                for (const BenchPoint& q : b.points) {
                    if (!q.ok()) continue;
                    const double pt = p.render_s.median, qt = q.render_s.median;
                    const double pe = p.error.rmse, qe = q.error.rmse;
                    if (qt <= pt && qe <= pe && (qt < pt || qe < pe)) p.pareto = false;
                }
            }
        }
}

}  // namespace specula
