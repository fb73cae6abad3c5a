// SPDX-License-Identifier: Apache-2.0
// The report as a reader meets it: `specula validate` on a test suite with one case that
// fails on purpose (tests/report/report_suite), against a real earlier run in which it
// passed, then the page opened in headless Chromium. Checks through the DOM that every image loaded,
// every index link reaches its section, the flip control changes the image shown, filters
// hide what they should and the pointer read-out shows the pixel's linear values; also the
// JUnit file, `specula report compare` and bad baselines. One process for all (the runs are
// shared), registered as one ctest test. Skips only when POV-Ray is absent or Chromium cannot
// start, and says which.
#include <sys/wait.h>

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

#include "imaging/image_io.h"

namespace specula {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

const fs::path kOut = SPECULA_REPORT_TEST_OUT;

using testing::CmdRun;
using testing::quote;
using testing::slurp;

CmdRun sh(const std::string& cmd, const std::string& tag) {
    return testing::run_shell(kOut, cmd, tag);
}

CmdRun specula_cli(const std::string& args, const std::string& tag) {
    return sh(quote(SPECULA_CLI) + " " + args, tag);
}

// The suite as it was before the "change": broken_light's light at [1, 1, 1], the state its
// reference was rendered in, so that a real run of it passes and serves as the baseline.
void make_earlier_suite(const fs::path& to) {
    fs::remove_all(to);
    fs::copy(SPECULA_REPORT_SUITE, to, fs::copy_options::recursive);
    const fs::path scene = to / "broken_light" / "scene.json";
    json j = json::parse(slurp(scene));
    j["lights"][0]["color"] = {1, 1, 1};
    std::ofstream(scene) << j.dump(1);
}

class ReportRun : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        fs::remove_all(kOut);
        fs::create_directories(kOut);
        const std::string suite = quote(SPECULA_REPORT_SUITE);
        make_earlier_suite(kOut / "earlier-suite");
        earlier_ = specula_cli("validate --suite " + quote(kOut / "earlier-suite") + " --out " +
                                   quote(kOut / "earlier"),
                               "earlier");
        first_ =
            specula_cli("validate --suite " + suite + " --out " + quote(kOut / "first"), "first");
        run_ = specula_cli("validate --suite " + suite + " --out " + quote(kOut / "run") +
                               " --baseline " + quote(kOut / "earlier") + " --junit " +
                               quote(kOut / "run" / "junit.xml"),
                           "run");
        if (fs::exists(kOut / "run" / "report.json"))
            report_ = json::parse(slurp(kOut / "run" / "report.json"));
    }
    void SetUp() override {
        ASSERT_TRUE(report_.is_object()) << "no report.json; stderr: " << run_.err;
        if (report_["meta"]["povray_version"] == "not found")
            GTEST_SKIP() << "POV-Ray is not installed: the report's cases are all errors";
    }
    static const json& case_named(const std::string& name) {
        for (const json& c : report_["cases"])
            if (c["name"] == name) return c;
        throw std::runtime_error("no case " + name);
    }
    static inline CmdRun earlier_, first_, run_;
    static inline json report_;
};

TEST_F(ReportRun, FailingCaseIsMarkedAsARegressionWithItsMargin) {
    EXPECT_EQ(earlier_.code, 0) << earlier_.out << earlier_.err;  // the baseline passes
    EXPECT_EQ(first_.code, 1) << first_.err;                      // a case fails
    EXPECT_EQ(run_.code, 1) << run_.err;
    const json& bad = case_named("broken_light");
    EXPECT_EQ(bad["status"], "fail");
    EXPECT_EQ(bad["family"], "broken");
    // mean_abs ~7.4e-4 against 2e-4, frac ~0.074 against 0.02: the margin is the larger share.
    EXPECT_GT(bad["margin"].get<double>(), 3.0);
    EXPECT_LT(bad["margin"].get<double>(), 4.5);
    EXPECT_EQ(bad["baseline"]["change"], "regressed");
    EXPECT_EQ(bad["baseline"]["old_status"], "pass");
    EXPECT_EQ(case_named("demo_lambert")["baseline"]["change"], "unchanged");
    EXPECT_EQ(report_["meta"]["baseline"]["regressed"], 1);
    EXPECT_NE(run_.out.find("broken_light                 regressed pass -> fail"),
              std::string::npos)
        << run_.out;
    // The raw linear difference is kept beside the heat map, and holds native - reference.
    const fs::path dir = kOut / "run";
    const Image diff = read_image(
        (dir / bad["metrics"]["native_vs_reference"]["diff_exr"].get<std::string>()).string());
    const Image native = read_image((dir / bad["images"]["native"].get<std::string>()).string());
    const Image ref = read_image((dir / bad["images"]["reference"].get<std::string>()).string());
    for (std::size_t i = 0; i < diff.rgb.size(); i += 97)
        EXPECT_FLOAT_EQ(diff.rgb[i], native.rgb[i] - ref.rgb[i]) << i;
}

TEST_F(ReportRun, JunitListsEveryCase) {
    const std::string x = slurp(kOut / "run" / "junit.xml");
    EXPECT_NE(x.find("<testsuite name=\"specula.validate\" tests=\"2\" failures=\"1\" "
                     "errors=\"0\""),
              std::string::npos)
        << x;
    EXPECT_NE(x.find("<testcase classname=\"specula.validate.broken\" name=\"broken_light\""),
              std::string::npos);
    EXPECT_NE(x.find("<failure type=\"fail\" message=\"native vs reference: mean_abs"),
              std::string::npos);
    EXPECT_NE(x.find("<testcase classname=\"specula.validate.demo\" name=\"demo_lambert\""),
              std::string::npos);
    EXPECT_NE(x.find("<system-out>report.html (case demo_lambert)</system-out>"),
              std::string::npos);
}

TEST_F(ReportRun, EveryLinkAndImageIsRelativeAndExists) {
    const fs::path dir = kOut / "run";
    const std::string html = slurp(dir / "report.html");
    const std::regex attr("(?:src|href)=\"([^\"#][^\"]*)\"");
    int n = 0;
    for (auto it = std::sregex_iterator(html.begin(), html.end(), attr);
         it != std::sregex_iterator(); ++it, ++n) {
        const std::string target = (*it)[1];
        EXPECT_EQ(target.find(':'), std::string::npos) << "not relative: " << target;
        EXPECT_NE(target.front(), '/') << target;
        EXPECT_TRUE(fs::is_regular_file(dir / target)) << target;
    }
    EXPECT_GT(n, 20);
    // The viewer's pixel data is referenced too.
    EXPECT_TRUE(fs::is_regular_file(dir / case_named("broken_light")["pixels"].get<std::string>()));
}

TEST_F(ReportRun, CompareCommandMarksTheSameRegression) {
    const CmdRun r = specula_cli(
        "report compare " + quote(kOut / "earlier") + " " + quote(kOut / "first"), "compare");
    EXPECT_EQ(r.code, 1) << r.err;
    const json j = json::parse(slurp(kOut / "first" / "report.json"));
    EXPECT_EQ(j["meta"]["baseline"]["regressed"], 1);
    EXPECT_TRUE(fs::is_regular_file(kOut / "first/baseline/cases/broken_light/native.png"));
    // Against itself nothing regressed: exit 0.
    fs::remove_all(kOut / "same");
    fs::copy(kOut / "earlier", kOut / "same", fs::copy_options::recursive);
    EXPECT_EQ(specula_cli("report compare " + quote(kOut / "earlier") + " " + quote(kOut / "same"),
                          "compare-same")
                  .code,
              0);
}

TEST_F(ReportRun, BadBaselineIsExit2BeforeAnythingRuns) {
    fs::create_directories(kOut / "not-a-report");
    const CmdRun r =
        specula_cli("validate --suite " + quote(SPECULA_REPORT_SUITE) + " --out " +
                        quote(kOut / "never") + " --baseline " + quote(kOut / "not-a-report"),
                    "bad-baseline");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find((kOut / "not-a-report" / "report.json").string() +
                         ": cannot open (expected the report.json of a `specula validate` run)"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(kOut / "never"));
    const CmdRun c = specula_cli(
        "report compare " + quote(kOut / "not-a-report") + " " + quote(kOut / "first"), "bad-cmp");
    EXPECT_EQ(c.code, 2);
    EXPECT_NE(c.err.find("report.json: cannot open"), std::string::npos) << c.err;
    std::ofstream(kOut / "not-a-report" / "report.json") << "{\"meta\": {}}";
    const CmdRun m = specula_cli(
        "report compare " + quote(kOut / "not-a-report") + " " + quote(kOut / "first"), "bad-meta");
    EXPECT_EQ(m.code, 2);
    EXPECT_NE(m.err.find("report.json: /meta/specula_version: missing"), std::string::npos)
        << m.err;
}

// Chromium's command line for one page: a private profile, so parallel runs never share one.
std::string chromium(const std::string& args) {
    const char* env = std::getenv("SPECULA_CHROMIUM");
    const std::string bin = env && *env ? env : "chromium";
    return quote(bin) + " --headless --no-sandbox --disable-gpu --hide-scrollbars " +
           "--user-data-dir=" + quote(kOut / "chromium-profile") + " " + args;
}

std::string unescape_html(std::string s) {
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"&lt;", "<"},
                                   {"&gt;", ">"},
                                   {"&nbsp;", " "},
                                   {"&quot;", "\""},
                                   {"&amp;", "&"}})
        for (std::size_t p = 0; (p = s.find(from, p)) != std::string::npos; p += to.size())
            s.replace(p, from.size(), to);
    return s;
}

TEST_F(ReportRun, ChromiumSeesWhatAReaderSees) {
    const CmdRun probe = sh(chromium("--dump-dom 'data:text/html,<p id=\"ok\">ok</p>'"), "probe");
    if (probe.code != 0 || probe.out.find("id=\"ok\"") == std::string::npos)
        GTEST_SKIP() << "Chromium cannot start (set SPECULA_CHROMIUM, or install the Debian "
                        "package chromium); exit "
                     << probe.code << ": " << probe.err.substr(0, 400);

    const fs::path dir = kOut / "run";
    // The page under test plus the observer script, in the report's own folder so that
    // relative paths and file:// rules are exactly the shipped page's.
    std::string html = slurp(dir / "report.html");
    html.replace(html.rfind("</body>"), 7, "<script src=\"selftest.js\"></script></body>");
    std::ofstream(dir / "report.selftest.html") << html;
    fs::copy_file(SPECULA_REPORT_SELFTEST_JS, dir / "selftest.js",
                  fs::copy_options::overwrite_existing);

    const json& bad = case_named("broken_light");
    const json& m = bad["metrics"]["native_vs_reference"];
    const int px = m["max_x"], py = m["max_y"];
    const std::string page = "file://" + (dir / "report.selftest.html").string() +
                             "#probe=" + std::to_string(px) + "," + std::to_string(py);
    const CmdRun dom = sh(
        chromium("--virtual-time-budget=10000 --window-size=1400,2000 --dump-dom " + quote(page)),
        "dom");
    ASSERT_EQ(dom.code, 0) << dom.err;
    std::smatch sm;
    const std::regex result("<pre id=\"selftest-result\">([^<]*)</pre>");
    ASSERT_TRUE(std::regex_search(dom.out, sm, result))
        << "the self-test did not finish; stderr: " << dom.err.substr(0, 2000);
    const json seen = json::parse(unescape_html(sm[1]));
    SCOPED_TRACE(seen.dump(1));

    // Every image loaded; every index link reaches its section.
    EXPECT_GE(seen["images"].get<int>(), 16);
    EXPECT_EQ(seen["broken_images"], json::array());
    EXPECT_EQ(seen["fragment_links"], 2);
    EXPECT_EQ(seen["dangling_links"], json::array());
    EXPECT_EQ(seen["index_rows"], 2);
    EXPECT_EQ(seen["sections"], 2);
    // The deliberately failing case comes first, opened on a visible heat map, with its margin.
    EXPECT_EQ(seen["first_case"], "broken_light");
    EXPECT_EQ(seen["first_index_case"], "broken_light");
    const std::string margin = seen["first_index_margin"];
    EXPECT_TRUE(std::regex_match(margin, std::regex("3[0-9][0-9](\\.[0-9])?\\s%"))) << margin;
    EXPECT_EQ(seen["first_shown"]["kind"], "heat");
    EXPECT_EQ(seen["first_shown"]["src"], m["heatmap"]);
    EXPECT_EQ(seen["first_shown"]["loaded"], true);
    EXPECT_GT(seen["first_shown"]["width"].get<double>(), 0);
    EXPECT_NE(seen["first_legend"].get<std::string>().find("0.02"), std::string::npos);
    // The flip control changes the image shown, in place; the key flips back; zoom is exact.
    EXPECT_EQ(seen["flip_button"]["src"], bad["previews"]["native"]);
    EXPECT_EQ(seen["flip_button"]["shown_count"], 1);
    EXPECT_GT(seen["flip_button"]["width"].get<double>(), 0);
    EXPECT_EQ(seen["flip_key"], m["heatmap"]);
    EXPECT_EQ(seen["zoom4"]["width"].get<double>(), 4 * seen["zoom4"]["natural"].get<double>());
    // Filters.
    EXPECT_EQ(seen["filter_family_demo"], json::array({"demo_lambert"}));
    EXPECT_EQ(seen["filter_no_fail"], json::array({"demo_lambert"}));
    EXPECT_EQ(seen["filter_all"], json::array({"broken_light", "demo_lambert"}));
    // The read-out shows the linear values of the pixel pointed at, as stored in the EXRs.
    EXPECT_EQ(seen["probe"]["at"],
              "pixel (" + std::to_string(px) + ", " + std::to_string(py) + ")");
    const Image native = read_image((dir / bad["images"]["native"].get<std::string>()).string());
    const Image ref = read_image((dir / bad["images"]["reference"].get<std::string>()).string());
    const std::size_t i = native.index(px, py);
    for (int c = 0; c < 3; ++c) {
        const double shown = std::stod(seen["probe"]["native"][c].get<std::string>());
        EXPECT_NEAR(shown, native.rgb[i + c], 1e-5 + 1e-4 * std::abs(native.rgb[i + c])) << c;
        const double d = std::stod(seen["probe"]["native_minus_reference"][c].get<std::string>());
        EXPECT_NEAR(d, native.rgb[i + c] - ref.rgb[i + c], 1e-6 + 1e-3 * std::abs(d)) << c;
    }
    // Each value under the pointer (its cell's title) is the float in the EXR, bit for bit,
    // through pixels.js's compression: a 1e-8 difference reads as written.
    const Image pov = read_image((dir / bad["images"]["povray"].get<std::string>()).string());
    for (const auto& [name, img] : {std::pair<std::string, const Image*>{"native", &native},
                                    {"povray", &pov},
                                    {"reference", &ref}})
        for (int c = 0; c < 3; ++c) {
            const std::string t = seen["probe"]["exact"][name][c];
            EXPECT_EQ(std::stof(t), img->rgb[i + c]) << name << " channel " << c << ": " << t;
        }

    // A screenshot of the real page (not the self-test copy), as a reader first sees it.
    const fs::path shot = kOut / "report.png";
    const CmdRun s = sh(
        chromium("--virtual-time-budget=5000 --window-size=1400,2000 --screenshot=" + quote(shot) +
                 " " + quote("file://" + (dir / "report.html").string())),
        "screenshot");
    ASSERT_EQ(s.code, 0) << s.err;
    const Image png = read_image(shot.string());
    EXPECT_EQ(png.width, 1400);
    EXPECT_EQ(png.height, 2000);
    std::set<float> reds;
    for (std::size_t k = 0; k < png.rgb.size() && reds.size() < 50; k += 3 * 7)
        reds.insert(png.rgb[k]);
    EXPECT_GE(reds.size(), 50u) << "the screenshot looks blank";
}

}  // namespace
}  // namespace specula
