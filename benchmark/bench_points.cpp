// SPDX-License-Identifier: Apache-2.0
// One point of `specula bench` measured (benchmark/bench_points.h): every point rendered by the
// real programs, so the whole-process time is what a user waits for. The native renderer runs
// as `specula render SCENE --set ... --spp N --threads T` and prints its in-render time and
// set-up, whose difference is its tracing; POV-Ray renders the exported scene through
// PovrayRunner, whose log gives its trace time.
#include "benchmark/bench_points.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "imaging/color.h"
#include "imaging/image_io.h"
#include "imaging/texture_cache.h"
#include "materials/params/format.h"
#include "sceneio/scene_json.h"
#include "translator/povray_writer.h"
#include "validation/pov_bakes.h"

extern char** environ;

namespace specula {

namespace bench {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> povray_aa(int spp) {
    if (spp <= 1) return {"-A"};
    const int n = int(std::lround(std::sqrt(double(spp))));
    return {"+A0.0", "+AM1", "+R" + std::to_string(n), "-J"};
}

std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& a : v)
        s += (s.empty() ? "" : " ") + a;
    return s;
}

Runner::Runner(const BenchOptions& o, const ColorManager& cm, int threads)
    : o_(o), cm_(cm), threads_(threads), pov_(povray_options(o, threads)) {
    for (char** e = environ; *e; ++e)
        env_.emplace_back(*e);
}

namespace {

// A child's output as one line of a message: its lines joined with "; ", blank ones dropped,
// control characters escaped.
std::string one_line(const std::string& log) {
    std::string out;
    std::istringstream in(log);
    for (std::string line; std::getline(in, line);) {
        const std::size_t a = line.find_first_not_of(" \t\r");
        if (a == std::string::npos) continue;
        const std::size_t b = line.find_last_not_of(" \t\r");
        out += (out.empty() ? "" : "; ") + printable(line.substr(a, b - a + 1), 2000);
    }
    return out;
}

}  // namespace

template <class Each>
std::string Runner::repeat(const detail::ProcessSpec& p, int reps, Each each) {
    for (int i = 0; i < reps; ++i) {
        const detail::ProcessResult pr = detail::run_process(p);
        const std::string log = slurp(p.output);
        if (!pr.started || pr.timed_out || pr.exit_code != 0)
            return "specula render failed (" +
                   (pr.started ? "exit " + std::to_string(pr.exit_code) : pr.start_error) +
                   "): " + detail::shell_quote(p.binary) + " " + joined(p.args) + ": " +
                   one_line(log.substr(0, 2000));
        each(pr, log);
    }
    return "";
}

Runner::Native Runner::native(const BenchSceneSpec& s, const Setting& set, int reps,
                              const fs::path& exr, const std::vector<std::string>& extra) {
    Native r;
    const detail::ProcessSpec p = render_process(s, set, exr, extra);
    r.message = repeat(p, reps, [&](const detail::ProcessResult& pr, const std::string& log) {
        r.process_s.push_back(pr.wall_s);
        r.render_s.push_back(parse_render_seconds(log));
        r.secondary_rays = parse_secondary_rays(log);
    });
    if (r.message.empty()) r.image = read_image(exr.string());
    return r;
}

std::pair<std::vector<double>, std::string> Runner::visibility(const BenchSceneSpec& s,
                                                               const Setting& set, int reps,
                                                               const fs::path& exr,
                                                               const std::string& rays) {
    std::vector<double> seconds;
    const detail::ProcessSpec p = render_process(
        s, set, exr, {"--visibility-baseline", "packets", "--visibility-rays", rays});
    std::string message =
        repeat(p, reps, [&](const detail::ProcessResult&, const std::string& log) {
            seconds.push_back(parse_visibility_seconds(log));
        });
    if (message.empty() && std::find(seconds.begin(), seconds.end(), -1.0) != seconds.end())
        message = "no visibility baseline line in the output of " + detail::shell_quote(p.binary) +
                  " " + joined(p.args);
    return {seconds, message};
}

Runner::Pov Runner::povray_point(const BenchSceneSpec& s, const Setting& set, int reps,
                                 const fs::path& dir) {
    Pov r;
    const Scene scene = load_scene_text(scene_text_with(s.scene_file, set.overrides), s.scene_file);
    const PovExport pex = export_povray_to(scene, dir.string());
    if (!pex.bakes.empty()) {
        TextureCache cache(cm_);
        write_pov_bakes(cache, pex.bakes);
    }
    const std::string text = with_area_light_modifiers(pex.text, set.area_modifiers);
    const std::vector<std::string> aa =
        set.povray_args.empty() ? povray_aa(set.spp) : set.povray_args;
    r.args = joined(aa);
    PovrayOptions po = povray_options(o_, threads_);
    po.extra_args = aa;
    const PovrayRunner runner(po);
    for (int i = 0; i < reps; ++i) {
        PovrayResult pr = runner.render(text, scene.width, scene.height, dir.string());
        if (!pr.ok) {
            r.message = pr.error;
            return r;
        }
        r.process_s.push_back(pr.wall_s);
        r.render_s.push_back(pr.trace_s);
        if (i + 1 == reps) {
            r.image = std::move(pr.image);
            cm_.to_scene_linear(r.image, "lin_rec709");
        }
    }
    return r;
}

detail::ProcessSpec Runner::render_process(const BenchSceneSpec& s, const Setting& set,
                                           const fs::path& exr,
                                           const std::vector<std::string>& extra) const {
    detail::ProcessSpec p;
    p.binary = o_.specula_binary;
    p.args = {"render",    s.scene_file,
              "-o",        exr.string(),
              "--spp",     std::to_string(set.spp),
              "--threads", std::to_string(threads_)};
    for (const SceneOverride& ov : set.overrides) {
        p.args.push_back("--set");
        p.args.push_back(override_text(ov));
    }
    const std::vector<std::string> own = set.native_args();
    p.args.insert(p.args.end(), own.begin(), own.end());
    p.args.insert(p.args.end(), extra.begin(), extra.end());
    p.env = env_;
    p.output = exr.string() + ".log";
    p.timeout_s = o_.povray_timeout_s;
    return p;
}

PovrayOptions Runner::povray_options(const BenchOptions& o, int threads) {
    PovrayOptions po;
    po.binary = o.povray_binary;
    po.timeout_s = o.povray_timeout_s;
    po.threads = threads;
    return po;
}

}  // namespace bench

double parse_visibility_seconds(const std::string& out) {
    const std::string key = "visibility baseline (";
    const auto at = out.find(key);
    if (at == std::string::npos) return -1;
    const auto colon = out.find("): ", at);
    if (colon == std::string::npos) return -1;
    try {
        return std::stod(out.substr(colon + 3));
    } catch (const std::exception&) {
        return -1;
    }
}

long long parse_secondary_rays(const std::string& out) {
    const auto spp = out.find(" spp, ");
    if (spp == std::string::npos) return -1;
    const auto end = out.find(" secondary rays", spp);
    if (end == std::string::npos) return -1;
    const auto start = out.rfind(", ", end);  // found: the " spp, " itself is before end
    try {
        return std::stoll(out.substr(start + 2, end - start - 2));
    } catch (const std::exception&) {
        return -1;
    }
}

double parse_render_seconds(const std::string& out) {
    const auto spp = out.find(" spp, ");
    if (spp == std::string::npos) return -1;
    const auto s = out.find(" s", spp + 6);
    if (s == std::string::npos) return -1;
    const auto eol = out.find('\n', spp);
    const auto setup = out.find("; set-up ", s);
    try {
        const double in_render = std::stod(out.substr(spp + 6, s - spp - 6));
        if (setup == std::string::npos || setup > eol) return in_render;
        return in_render - std::stod(out.substr(setup + 9));
    } catch (const std::exception&) {
        return -1;
    }
}

Timing timing_of(std::vector<double> runs) {
    Timing t;
    t.runs = runs;
    if (runs.empty()) return t;
    std::sort(runs.begin(), runs.end());
    const std::size_t n = runs.size();
    t.min = runs.front();
    t.max = runs.back();
    t.median = n % 2 ? runs[n / 2] : 0.5 * (runs[n / 2 - 1] + runs[n / 2]);
    return t;
}

}  // namespace specula
