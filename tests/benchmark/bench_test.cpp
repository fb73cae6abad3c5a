// SPDX-License-Identifier: Apache-2.0
// `specula bench` exercised for real on a tiny configuration (two benchmark scenes at 48x27,
// 1 and 4 spp, one repetition: seconds, and no threshold on any time), then bench.html opened in headless
// Chromium to find the plots; plus the pieces that need no run (medians, Pareto fronts,
// manifest errors, scene overrides). One ctest test: the cases share the run. The POV-Ray
// and Chromium checks skip, saying why, when either is missing.
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/shell.h"

#include "benchmark/bench.h"
#include "imaging/error.h"
#include "sceneio/scene_json.h"
#include "sceneio/scene_overrides.h"

namespace specula {
namespace {

namespace fs = std::filesystem;

// The summary line as `specula render` prints it: tracing is the in-render time less the set-up.
TEST(Bench, ParsesTheRenderersTracingSeconds) {
    EXPECT_DOUBLE_EQ(parse_render_seconds("o.exr: 1920x1080, 16 spp, 2.345 s (4.567 s CPU; "
                                          "set-up 0.045 s), 9 camera rays, 0 shadow rays\n"),
                     2.345 - 0.045);
    EXPECT_DOUBLE_EQ(parse_render_seconds("o.exr: 1920x1080, 16 spp, 2.345 s (4.567 s CPU), 9 "
                                          "camera rays, 0 shadow rays\n"),
                     2.345);
    EXPECT_DOUBLE_EQ(parse_render_seconds("o.exr: 8x8, 1 spp, 0.5 s, 64 camera rays"), 0.5);
    // A small render's tracing, in the four significant digits it is printed with.
    EXPECT_DOUBLE_EQ(parse_render_seconds("o.exr: 48x27, 1 spp, 0.006243 s (0.009 s CPU; "
                                          "set-up 0.005289 s), 1296 camera rays\n"),
                     0.006243 - 0.005289);
    EXPECT_EQ(parse_render_seconds("specula: scene.json: /image: bad"), -1);
}

// The visibility baseline's line, and the secondary rays that say whether it covers them all.
TEST(Bench, ParsesTheBaselineAndTheSecondaryRays) {
    EXPECT_DOUBLE_EQ(parse_visibility_seconds("visibility baseline (packets rays): 0.1874 s "
                                              "(0.371 s CPU), 2073600 camera rays, 3 shadow "
                                              "rays\n"),
                     0.1874);
    EXPECT_EQ(parse_visibility_seconds("o.exr: 8x8, 1 spp, 0.5 s, 64 camera rays"), -1);
    EXPECT_EQ(parse_visibility_seconds("visibility baseline (packets rays): n/a"), -1);
    EXPECT_EQ(parse_secondary_rays("o.exr: 8x8, 1 spp, 0.5 s (0.9 s CPU; set-up 0.1 s), 64 "
                                   "camera rays, 12 shadow rays, 0 secondary rays\n"),
              0);
    EXPECT_EQ(parse_secondary_rays("o.exr: 8x8, 4 spp, 0.5 s, 256 camera rays, 12 shadow rays, "
                                   "918 secondary rays\n"),
              918);
    EXPECT_EQ(parse_secondary_rays("o.exr: 8x8, 1 spp, 0.5 s, 64 camera rays, 0 shadow rays\n"),
              -1);
}
using json = nlohmann::json;

const fs::path kOut = SPECULA_BENCH_TEST_OUT;

using testing::CmdRun;
using testing::quote;
using testing::slurp;

CmdRun sh(const std::string& cmd, const std::string& tag) {
    return testing::run_shell(kOut, cmd, tag);
}

TEST(BenchPieces, MedianMinMax) {
    const Timing odd = timing_of({3, 1, 2});
    EXPECT_EQ(odd.median, 2);
    EXPECT_EQ(odd.min, 1);
    EXPECT_EQ(odd.max, 3);
    EXPECT_EQ(odd.runs, (std::vector<double>{3, 1, 2}));  // in the order run
    EXPECT_EQ(timing_of({4, 1, 2, 3}).median, 2.5);
}

BenchPoint point(double t, double rmse) {
    BenchPoint p;
    p.render_s = timing_of({t});
    p.error.rmse = rmse;
    return p;
}

TEST(BenchPieces, ParetoFrontPerRenderer) {
    BenchSceneResult s;
    s.series = {{"native", "spp", {point(1, 0.1), point(2, 0.05), point(3, 0.07)}},
                {"native", "area_samples", {point(1.5, 0.2), point(4, 0.01)}},
                {"povray", "spp", {point(2.5, 0.2)}}};
    mark_pareto(s);
    EXPECT_TRUE(s.series[0].points[0].pareto);
    EXPECT_TRUE(s.series[0].points[1].pareto);
    EXPECT_FALSE(s.series[0].points[2].pareto);  // slower and worse than (2, 0.05)
    EXPECT_FALSE(s.series[1].points[0].pareto);  // beaten by (1, 0.1) of another knob
    EXPECT_TRUE(s.series[1].points[1].pareto);
    // Beaten by native points, but fronts are per renderer.
    EXPECT_TRUE(s.series[2].points[0].pareto);
}

void write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
}

std::string input_error(const fs::path& suite) {
    try {
        load_bench_suite(suite.string());
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

TEST(BenchPieces, ManifestErrorsNameFileAndPointer) {
    const fs::path d = kOut / "bad-suite";
    fs::remove_all(d);
    write(d / "a" / "scene.json", R"({"image": {"width": 8, "height": 6}})");
    write(d / "a" / "bench.json", R"({"scene": "scene.json", "knobs": {"spp": [1, 2]}})");
    const std::string m = (d / "a" / "bench.json").lexically_normal().string();
    EXPECT_EQ(input_error(d), m + ": /knobs/spp/1: expected a perfect square (1, 4, 9, 16, ...)");
    write(d / "a" / "bench.json", R"({"scene": "scene.json", "knobs": {"area_samples": [2]}})");
    EXPECT_NE(input_error(d).find(m + ": /knobs/area_samples: expected a scene with an area"),
              std::string::npos);
    write(d / "a" / "bench.json", R"({"scene": "scene.json", "knobs": {"spp": [1]},
        "parameters": [{"name": "f", "set": ["/materials/x"], "values": [1]}]})");
    EXPECT_NE(input_error(d).find(m + ": /parameters/0/set/0: expected a value of"),
              std::string::npos);
    // An error target with a first net and an area light's samples: each key checked.
    write(d / "a" / "bench.json", R"({"scene": "scene.json", "knobs": {"error_target":
        [0.01, {"target": 0.005, "spp": 4}, {"target": 0.002, "spp": 0}]}})");
    EXPECT_EQ(input_error(d), m + ": /knobs/error_target/2/spp: expected an integer in [1, 65536]");
    write(d / "a" / "bench.json", R"({"scene": "scene.json", "knobs": {"error_target":
        [{"spp": 4}]}})");
    EXPECT_NE(input_error(d).find(m + ": /knobs/error_target/0/target: expected a number"),
              std::string::npos);
    write(d / "a" / "bench.json", R"({"scene": "scene.json", "knobs": {"error_target":
        [{"target": 0.01, "area_samples": 4}]}})");
    EXPECT_NE(input_error(d).find(m + ": /knobs/error_target/0/area_samples: expected a scene "
                                      "with an area light"),
              std::string::npos);
    write(d / "a" / "bench.json", R"({"scene": "scene.json", "knobs": {"error_target":
        [{"target": 0.01, "first": 4}]}})");
    EXPECT_NE(input_error(d).find(m + ": /knobs/error_target/0/first: expected one of"),
              std::string::npos);
    write(d / "a" / "bench.json", R"({"scene": "scene.json", "knob": {}})");
    EXPECT_NE(input_error(d).find(m + ": /knob: expected one of"), std::string::npos);
    EXPECT_THROW(load_bench_suite(d.string(), {"nope"}), InputError);
}

// Every shipped benchmark scene loads, also at every value of its parameter knobs and its
// reference settings: a typo there would stop a long run at that scene.
TEST(BenchPieces, EveryBenchmarkSceneLoadsAtEveryKnobValue) {
    const std::vector<BenchSceneSpec> specs = load_bench_suite(SPECULA_BENCH_SUITE);
    EXPECT_EQ(specs.size(), 7u);
    for (const BenchSceneSpec& s : specs) {
        SCOPED_TRACE(s.name);
        EXPECT_EQ(s.width, 1920);
        EXPECT_EQ(s.height, 1080);
        EXPECT_NO_THROW(load_scene_file(s.scene_file));
        EXPECT_NO_THROW(
            load_scene_text(scene_text_with(s.scene_file, s.ref_overrides), s.scene_file));
        for (const BenchKnob& k : s.knobs)
            for (const json& v : k.values) {
                std::vector<SceneOverride> set;
                for (const std::string& p : k.pointers)
                    set.push_back({p, v});
                // An area light's samples: the knob's value, or an error target's own.
                const json n = k.kind == KnobKind::AreaSamples ? v
                               : v.is_object()                 ? v.value("area_samples", json())
                                                               : json();
                for (const std::string& l : s.area_lights)
                    if (!n.is_null())
                        set.push_back({l + "/samples1", n}), set.push_back({l + "/samples2", n});
                EXPECT_NO_THROW(load_scene_text(scene_text_with(s.scene_file, set), s.scene_file))
                    << k.name << " " << v.dump();
            }
    }
}

TEST(BenchPieces, SceneOverrides) {
    const SceneOverride n = parse_override("/lights/0/samples1=8", "--set");
    EXPECT_EQ(n.pointer, "/lights/0/samples1");
    EXPECT_EQ(n.value, 8);
    EXPECT_EQ(parse_override("/m/filter=mipmap", "--set").value, "mipmap");
    EXPECT_EQ(parse_override("/c=[1, 0, 0]", "--set").value, json::array({1, 0, 0}));
    EXPECT_EQ(override_text(parse_override("/m/filter=mipmap", "--set")), "/m/filter=\"mipmap\"");
    EXPECT_THROW(parse_override("no-equals", "--set"), InputError);
    EXPECT_THROW(parse_override("bad=1", "--set"), InputError);
    // Values nest as deep as a scene file may, and no deeper: refused before being parsed.
    const auto nested = [](int n) { return std::string(n, '[') + std::string(n, ']'); };
    EXPECT_NO_THROW(parse_override("/c=" + nested(64), "--set"));
    try {
        parse_override("/c=" + nested(60000), "--set");
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "--set /c=...: the value is nested deeper than 64 levels, as no scene file "
                     "may be");
    }
    json scene = {{"lights", json::array({json::object()})}, {"image", {{"width", 4}}}};
    apply_overrides(scene, {{"/lights/0/samples1", 8}, {"/image/height", 3}}, "s.json");
    EXPECT_EQ(scene["lights"][0]["samples1"], 8);
    EXPECT_EQ(scene["image"]["height"], 3);
    try {
        apply_overrides(scene, {{"/lights/3/samples1", 8}}, "s.json");
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "s.json: /lights/3/samples1: no object or array at /lights/3 to "
                     "set it in");
    }
}

// The real command on two benchmark scenes: a primary-ray one and one with an area light.
class BenchRun : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        fs::remove_all(kOut / "run");
        fs::create_directories(kOut);
        run_ = sh(quote(SPECULA_CLI) + " bench --suite " + quote(SPECULA_BENCH_SUITE) +
                      " --scene nine_spheres --scene area_soft_shadows --resolution 48x27"
                      " --spp 1,4 --ref-spp 16 --repetitions 1 --threads 2 --out " +
                      quote(kOut / "run"),
                  "bench");
        if (fs::exists(kOut / "run" / "bench.json"))
            bench_ = json::parse(slurp(kOut / "run" / "bench.json"));
    }
    void SetUp() override {
        ASSERT_EQ(run_.code, 0) << run_.out << run_.err;
        ASSERT_TRUE(bench_.is_object());
    }
    static inline CmdRun run_;
    static inline json bench_;
};

TEST_F(BenchRun, EveryPointIsMeasuredAndTheErrorFallsWithSamples) {
    ASSERT_EQ(bench_["scenes"].size(), 2u);
    const bool povray = bench_["meta"]["options"]["povray"];
    for (const json& s : bench_["scenes"]) {
        SCOPED_TRACE(s["name"].get<std::string>());
        EXPECT_EQ(s["width"], 48);
        EXPECT_EQ(s["height"], 27);
        EXPECT_TRUE(fs::is_regular_file(kOut / "run" / s["reference"]["file"].get<std::string>()));
        // The reference is closer to converged than the coarsest point is to it.
        const double conv = s["reference"]["convergence"]["lower_vs_reference"]["rmse"];
        for (const json& se : s["series"]) {
            if (!povray) {
                EXPECT_EQ(se["renderer"], "native");
            }
            for (const json& p : se["points"]) {
                ASSERT_FALSE(p.contains("message")) << p.dump();
                EXPECT_EQ(p["render_s"]["runs"].size(), 1u);
                EXPECT_GT(p["process_s"]["median"].get<double>(),
                          p["render_s"]["median"].get<double>());
            }
            if (se["knob"] == "error_target") {
                // Adaptive sampling is the native renderer's alone.
                EXPECT_EQ(se["renderer"], "native");
                EXPECT_NE(se["points"][0]["settings"].get<std::string>().find("--error-target"),
                          std::string::npos);
                // A target given with an area light's samples renders with them.
                bool with_area = false;
                for (const json& p : se["points"])
                    if (p["value"] == "0.004 area 8") {
                        with_area = true;
                        EXPECT_NE(p["settings"].get<std::string>().find(
                                      "--error-target 0.004 --set /lights/0/samples1=8"),
                                  std::string::npos)
                            << p["settings"];
                    }
                EXPECT_EQ(with_area, s["name"] == "area_soft_shadows");
            }
            if (se["knob"] == "spp") {
                const auto& pts = se["points"];
                EXPECT_EQ(pts.front()["value"], "1");
                EXPECT_LT(pts.back()["error"]["rmse"].get<double>(),
                          pts.front()["error"]["rmse"].get<double>());
                EXPECT_LT(conv, pts.front()["error"]["rmse"].get<double>());
            }
        }
        // Embree alone on the base point's rays, measured in the same run: both scenes are
        // primary-ray ones, so the baseline traces every ray the render traces.
        const json& vis = s["visibility_baseline"];
        ASSERT_FALSE(vis.contains("message")) << vis.dump();
        EXPECT_TRUE(vis["primary_only"].get<bool>());
        EXPECT_EQ(vis["seconds"]["runs"].size(), 1u);
        EXPECT_GT(vis["seconds"]["median"].get<double>(), 0);
        EXPECT_GT(vis["native_over_visibility"].get<double>(), 0);
        // The floor beside it: the same camera rays without their shadow rays.
        ASSERT_TRUE(vis.contains("floor")) << vis.dump();
        ASSERT_FALSE(vis["floor"].contains("message")) << vis.dump();
        EXPECT_GT(vis["floor"]["seconds"]["median"].get<double>(), 0);
        // The base point shaded in double beside it: float's shading error, far below the
        // 1e-2 of a lost shadow or term (its own bounds: tests/precision).
        ASSERT_TRUE(s.contains("float_vs_double")) << s.dump();
        EXPECT_LT(s["float_vs_double"]["max_abs"].get<double>(), 1e-4);
        const json* precision = nullptr;
        for (const json& se : s["series"])
            if (se["knob"] == "precision") precision = &se;
        ASSERT_NE(precision, nullptr);
        EXPECT_EQ((*precision)["renderer"], "native");
        ASSERT_EQ((*precision)["points"].size(), 2u);
        EXPECT_EQ((*precision)["points"][0]["value"], "float");
        EXPECT_EQ((*precision)["points"][1]["value"], "double");
        EXPECT_NE(
            (*precision)["points"][1]["settings"].get<std::string>().find("--precision double"),
            std::string::npos);
        if (povray) {
            // At 1 spp both trace pixel centres: the suite's agreement, so the ratio is fair.
            EXPECT_LT(s["native_vs_povray_base"]["mean_abs"].get<double>(), 1e-3);
            // Unknown (-1) only when POV-Ray's trace fell below its millisecond resolution.
            const double ratio = s["povray_over_native_render"].get<double>();
            EXPECT_TRUE(ratio > 0 || ratio == -1) << ratio;
            // POV-Ray's adaptive settings (the quick front) and, at each level of its best
            // front, the native time to it or "not reached".
            bool adaptive = false;
            for (const json& se : s["series"])
                adaptive |=
                    se["knob"] == "adaptive" && se["renderer"] == "povray" && !se["points"].empty();
            EXPECT_TRUE(adaptive);
            ASSERT_TRUE(s.contains("time_to_error")) << s.dump();
            const json& tte = s["time_to_error"];
            ASSERT_FALSE(tte["levels"].empty());
            for (const json& l : tte["levels"]) {
                EXPECT_GT(l["rmse"].get<double>(), 0);
                EXPECT_GT(l["povray_s"].get<double>(), 0);
                if (l["native_s"].is_string())
                    EXPECT_EQ(l["native_s"], "not reached");
                else
                    EXPECT_GT(l["povray_over_native"].get<double>(), 0);
                // Every level has a bound from the floor and a POV-Ray process time.
                EXPECT_GT(l["bound_povray_over_floor"].get<double>(), 0) << l.dump();
                if (l.contains("process")) {
                    EXPECT_GT(l["process"]["povray_over_native"].get<double>(), 0);
                }
            }
            EXPECT_EQ(tte["reached"].get<int>() + tte["not_reached"].get<int>(),
                      int(tte["levels"].size()));
        }
    }
    EXPECT_NE(run_.out.find("nine_spheres"), std::string::npos);
    EXPECT_NE(run_.out.find("rmse"), std::string::npos);
    EXPECT_NE(run_.out.find("native / Embree alone"), std::string::npos) << run_.out;
    // A second run with the same references reuses them (in its own folder: the page of the
    // first run is the browser test's).
    fs::remove_all(kOut / "again");
    fs::create_directories(kOut / "again");
    fs::copy(kOut / "run" / "references", kOut / "again" / "references");
    const CmdRun again = sh(quote(SPECULA_CLI) + " bench --suite " + quote(SPECULA_BENCH_SUITE) +
                                " --scene nine_spheres --resolution 48x27 --spp 1 --ref-spp 16"
                                " --repetitions 1 --no-povray --out " +
                                quote(kOut / "again"),
                            "again");
    ASSERT_EQ(again.code, 0) << again.err;
    EXPECT_NE(again.out.find("cached"), std::string::npos) << again.out;
}

// A finished run says nothing of being partial; the page states the size measured, not the
// scene's own; a log that is not a terminal gets a line per render.
TEST_F(BenchRun, AFinishedRunIsWholeAndStatesItsSize) {
    EXPECT_FALSE(bench_["meta"].contains("partial")) << bench_["meta"].dump();
    const std::string html = slurp(kOut / "run" / "bench.html");
    EXPECT_EQ(html.find("Partial results"), std::string::npos);
    EXPECT_NE(html.find("at 48x27 (--resolution; its own size is 1920x1080)"), std::string::npos);
    EXPECT_EQ(html.find("at 1920x1080:"), std::string::npos);
    EXPECT_NE(run_.err.find("bench: renders 1/"), std::string::npos) << run_.err;
}

// What a run stopped after its first scene leaves: marked partial, in the JSON and on the page.
TEST(BenchPieces, PartialResultsAreMarked) {
    BenchResult r;
    r.meta = {{"machine", nlohmann::json::object()},
              {"partial", {{"scenes_done", 1}, {"scenes", 2}}}};
    EXPECT_NE(bench_html(r).find("Partial results: 1 of 2 scenes measured."), std::string::npos);
    EXPECT_EQ(to_json(r)["meta"]["partial"]["scenes"], 2);
}

TEST_F(BenchRun, BadResolutionIsExit2) {
    const CmdRun r =
        sh(quote(SPECULA_CLI) + " bench --resolution 48by27 --out " + quote(kOut / "never"),
           "bad-res");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--resolution 48by27: expected WxH"), std::string::npos) << r.err;
}

// Sample counts beyond what render takes are refused before anything runs.
TEST_F(BenchRun, SampleCountsBeyondRendersAreExit2) {
    for (const char* option : {" --spp 1048576", " --ref-spp 65537"}) {
        const CmdRun r =
            sh(quote(SPECULA_CLI) + " bench --suite " + quote(SPECULA_BENCH_SUITE) +
                   " --scene nine_spheres --no-povray" + option + " --out " + quote(kOut / "never"),
               "spp");
        EXPECT_EQ(r.code, 2) << option << ": " << r.err;
        EXPECT_NE(r.err.find("65536, as render takes"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(kOut / "never" / "bench.json"));
    }
}

// A reference the child render refuses (its first light's colour made a pattern, which only the
// loader checks) is one line: the child's lines folded into it.
TEST_F(BenchRun, AFailedChildRenderIsOneLine) {
    const fs::path suite = kOut / "broken-suite";
    fs::remove_all(suite);
    fs::create_directories(suite);
    fs::copy(fs::path(SPECULA_BENCH_SUITE) / "nine_spheres", suite / "nine_spheres");
    std::string scene = slurp(suite / "nine_spheres" / "scene.json");
    const std::size_t colour = scene.find("\"color\": [");
    ASSERT_NE(colour, std::string::npos);
    const std::size_t end = scene.find(']', colour);
    scene.replace(colour, end + 1 - colour,
                  R"("color": {"pattern": "image", "file": "missing.png"})");
    std::ofstream(suite / "nine_spheres" / "scene.json") << scene;
    const CmdRun r = sh(quote(SPECULA_CLI) + " bench --suite " + quote(suite) +
                            " --scene nine_spheres --resolution 8x6 --spp 1 --ref-spp 4"
                            " --repetitions 1 --no-povray --out " +
                            quote(kOut / "broken"),
                        "broken");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("the reference did not render: specula render failed (exit 2)"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find(": specula: "), std::string::npos) << "the child's message: " << r.err;
    EXPECT_NE(r.err.find("a light's parameters cannot follow a pattern"), std::string::npos)
        << r.err;
    // One line of message, after the progress lines a run prints when not on a terminal.
    const std::size_t at = r.err.find("specula: ");
    ASSERT_NE(at, std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin() + std::ptrdiff_t(at), r.err.end(), '\n'), 1) << r.err;
    for (std::size_t line = 0; line < at; line = r.err.find('\n', line) + 1)
        EXPECT_EQ(r.err.compare(line, 7, "bench: "), 0) << r.err;
}

TEST_F(BenchRun, UnknownKnobIsExit2) {
    const CmdRun r = sh(quote(SPECULA_CLI) + " bench --suite " + quote(SPECULA_BENCH_SUITE) +
                            " --scene nine_spheres --knob sppp --out " + quote(kOut / "never"),
                        "bad-knob");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--knob sppp: expected one of precision, spp"), std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(kOut / "never" / "bench.json"));
}

std::string chromium(const std::string& args) {
    const char* env = std::getenv("SPECULA_CHROMIUM");
    const std::string bin = env && *env ? env : "chromium";
    return quote(bin) + " --headless --no-sandbox --disable-gpu --hide-scrollbars " +
           "--user-data-dir=" + quote(kOut / "chromium-profile") + " " + args;
}

// Observes the page as drawn: each plot's size on screen, its curves, points and fronts.
const char* kObserver = R"(<script>
window.addEventListener("load", function () {
  const plots = Array.from(document.querySelectorAll("svg.bench-plot")).map(function (svg) {
    const box = svg.getBoundingClientRect();
    return { scene: svg.dataset.scene, width: box.width, height: box.height,
             curves: Array.from(svg.querySelectorAll("g.curve")).map(function (g) {
               return g.dataset.renderer + ":" + g.dataset.knob; }),
             points: svg.querySelectorAll(".point").length,
             on_front: svg.querySelectorAll(".point.on-front").length,
             fronts: svg.querySelectorAll("path.pareto").length };
  });
  const pre = document.createElement("pre");
  pre.id = "observed";
  pre.textContent = JSON.stringify({ plots: plots,
    images: Array.from(document.images).filter(function (i) { return i.naturalWidth > 0; }).length,
    sections: document.querySelectorAll("section").length });
  document.body.appendChild(pre);
});
</script>)";

TEST_F(BenchRun, ChromiumFindsThePlots) {
    const CmdRun probe = sh(chromium("--dump-dom 'data:text/html,<p id=\"ok\">ok</p>'"), "probe");
    if (probe.code != 0 || probe.out.find("id=\"ok\"") == std::string::npos)
        GTEST_SKIP() << "Chromium cannot start (set SPECULA_CHROMIUM, or install the Debian "
                        "package chromium); exit "
                     << probe.code << ": " << probe.err.substr(0, 400);
    const fs::path dir = kOut / "run";
    std::string html = slurp(dir / "bench.html");
    ASSERT_EQ(html.find("<script"), std::string::npos) << "the page itself has no script";
    html.replace(html.rfind("</body>"), 7, std::string(kObserver) + "</body>");
    std::ofstream(dir / "bench.observed.html") << html;
    const CmdRun dom =
        sh(chromium("--virtual-time-budget=5000 --window-size=1400,2000 --dump-dom " +
                    quote("file://" + (dir / "bench.observed.html").string())),
           "dom");
    ASSERT_EQ(dom.code, 0) << dom.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(dom.out, m, std::regex("<pre id=\"observed\">([^<]*)</pre>")))
        << dom.err.substr(0, 2000);
    std::string text = m[1];
    for (std::size_t p = 0; (p = text.find("&quot;", p)) != std::string::npos;)
        text.replace(p, 6, "\"");
    const json seen = json::parse(text);
    SCOPED_TRACE(seen.dump(1));
    ASSERT_EQ(seen["plots"].size(), bench_["scenes"].size());
    EXPECT_EQ(seen["sections"], bench_["scenes"].size());
    EXPECT_EQ(seen["images"], bench_["scenes"].size());  // each scene's reference
    for (std::size_t i = 0; i < seen["plots"].size(); ++i) {
        const json& p = seen["plots"][i];
        const json& s = bench_["scenes"][i];
        EXPECT_EQ(p["scene"], s["name"]);
        EXPECT_GT(p["width"].get<double>(), 300);
        EXPECT_GT(p["height"].get<double>(), 200);
        std::size_t points = 0, on_front = 0;
        std::vector<std::string> curves;
        std::set<std::string> renderers;
        for (const json& se : s["series"]) {
            curves.push_back(se["renderer"].get<std::string>() + ":" +
                             se["knob"].get<std::string>());
            renderers.insert(se["renderer"].get<std::string>());
            // The plot's time axis is logarithmic: a point timed at 0 (POV-Ray prints its
            // render time to the millisecond, and a 48x27 render may take less) has no place on
            // it and is left off, as bench_svg leaves it.
            for (const json& pt : se["points"])
                if (pt["render_s"]["median"].get<double>() > 0)
                    ++points, on_front += pt["pareto"].get<bool>();
        }
        EXPECT_EQ(p["curves"], curves);  // one per renderer and knob
        EXPECT_EQ(p["points"], points);
        EXPECT_EQ(p["on_front"], on_front);
        EXPECT_GE(on_front, renderers.size());
        EXPECT_EQ(p["fronts"], renderers.size());
    }
    // The plot files written beside the page are the same drawings.
    for (const json& s : bench_["scenes"])
        EXPECT_NE(slurp(dir / ("plot_" + s["name"].get<std::string>() + ".svg"))
                      .find("class=\"bench-plot\""),
                  std::string::npos);
}

}  // namespace
}  // namespace specula
