// SPDX-License-Identifier: Apache-2.0
// `specula bench`: run time against error, native and POV-Ray in the same run
// (benchmark/bench.h, docs/benchmark.md).
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <CLI/CLI.hpp>

#include "apps/specula/commands.h"
#include "apps/specula/number_checks.h"
#include "apps/specula/progress.h"
#include "apps/specula/resources.h"
#include "benchmark/bench.h"
#include "imaging/error.h"
#include "materials/params/format.h"

namespace specula {

void add_bench_command(CLI::App& app, BenchArgs& a) {
    CLI::App* c = app.add_subcommand(
        "bench",
        "Run time against error for each benchmark scene and quality knob, native and "
        "POV-Ray (bench.json, bench.html, a table)");
    a.suite = resource_path("bench", SPECULA_DEFAULT_BENCH_SUITE);
    c->add_option("--suite", a.suite, "Benchmark folder (one sub-folder per scene, bench.json)")
        ->capture_default_str();
    c->add_option("--out", a.out, "Output folder (references are cached here)")
        ->capture_default_str();
    c->add_option("--scene", a.scenes, "Run only this scene (repeatable)");
    c->add_option("--repetitions,-n", a.repetitions, "Renders per point (median, min, max)")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    c->add_option("--resolution", a.resolution,
                  "WxH: every scene at this size instead of its own (e.g. 320x180 for a quick "
                  "look)");
    c->add_option("--knob", a.knobs,
                  "Measure only this knob (repeatable: spp, area_samples, a parameter knob's "
                  "name, or precision: the base point shaded in float and in double)");
    c->add_option("--spp", a.spp, "Replace the spp knob's values (perfect squares), e.g. --spp 1,4")
        ->delimiter(',');
    c->add_option("--ref-spp", a.ref_spp,
                  "Replace the references' samples per pixel (>= 4; the level below is a quarter)");
    c->add_option("--threads", a.threads, "Threads for both renderers (0 = all cores)")
        ->check(CLI::Range(0, 1024));
    c->add_flag("--no-povray", a.no_povray, "Native points only");
    c->add_option("--povray-front", a.povray_front,
                  "POV-Ray's own adaptive settings measured too (anti-aliasing methods, "
                  "thresholds, depths, jitter; area-light adaptive and jitter): none, quick (a "
                  "compact set that covers its front) or full (every combination)")
        ->check(CLI::IsMember({"none", "quick", "full"}))
        ->capture_default_str();
    c->add_option("--povray", a.povray, "POV-Ray binary (default: $SPECULA_POVRAY, then PATH)");
    c->add_option("--timeout", a.timeout, "Seconds before one render is killed")
        ->check(kFinitePositive)
        ->capture_default_str();
}

int run_bench(const BenchArgs& a) {
    BenchOptions o;
    o.suite_dir = a.suite;
    o.out_dir = a.out;
    o.only = a.scenes;
    o.knobs = a.knobs;
    o.spp = a.spp;
    o.ref_spp = a.ref_spp;
    o.repetitions = a.repetitions;
    o.threads = a.threads;
    o.povray = !a.no_povray;
    o.povray_front = parse_povray_front(a.povray_front);
    o.povray_binary = a.povray;
    o.povray_timeout_s = a.timeout;
    o.ocio_config = std::getenv("OCIO") && *std::getenv("OCIO") ? "" : default_ocio_config();
    if (!a.resolution.empty()) {
        // from_chars, not sscanf: "%d" wraps 4294967297 to 1 where from_chars says it overflows.
        const std::string& text = a.resolution;
        const std::size_t x = text.find('x');
        int w = 0, h = 0;
        const auto whole = [&](std::size_t from, std::size_t to, int& v) {
            const auto [end, ec] = std::from_chars(text.data() + from, text.data() + to, v);
            return ec == std::errc() && end == text.data() + to && to > from;
        };
        if (x == std::string::npos || !whole(0, x, w) || !whole(x + 1, text.size(), h) || w < 1 ||
            h < 1 || w > 16384 || h > 16384)
            throw InputError("--resolution " + printable(text) +
                             ": expected WxH, e.g. 320x180 (each in [1, 16384])");
        o.width = w;
        o.height = h;
    }
    std::error_code ec;
    o.specula_binary = std::filesystem::read_symlink("/proc/self/exe", ec).string();
    if (ec) throw InputError("specula bench: cannot find its own binary (/proc/self/exe)");
    Progress progress("bench: renders", Progress::Piped::Lines);
    o.progress = [&](int done, int total, const std::string& what) {
        progress.update(done, total, what);
    };
    const BenchResult r = specula::run_bench(o);
    progress.finish();
    std::fputs(bench_table(r).c_str(), stdout);
    std::printf("bench.json: %s\nbench.html: %s\n", r.json_path.c_str(), r.html_path.c_str());
    return kExitOk;
}

}  // namespace specula
