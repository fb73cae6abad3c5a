// SPDX-License-Identifier: Apache-2.0
// write_report: JSON keys and nulls, HTML order (failures first), escaping, atomic writes.
#include "report/report.h"

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <gtest/gtest.h>

#include "imaging/error.h"
#include "support/shell.h"
#include "support/temp_dir.h"

namespace specula {
namespace {

namespace fs = std::filesystem;
using test_util::TempDir;

using testing::slurp;

std::vector<CaseReport> two_cases() {
    CaseReport good;
    good.name = "lambert_sphere";
    good.description = "One Lambert sphere under a point light";
    good.status = "pass";
    good.native_vs_povray.present = true;
    good.native_vs_povray.pass = true;
    good.native_vs_povray.metrics.psnr = std::numeric_limits<double>::infinity();
    good.native_vs_povray.heatmap = "lambert_sphere/heat_povray.png";
    good.native_vs_povray.thresholds.reason = "deterministic, half quantisation only";
    good.native_s = 0.01;
    good.povray_s = 0.8;
    good.povray_trace_s = 0.002;
    good.image_native = "lambert_sphere/native.exr";
    good.image_povray = "lambert_sphere/povray.exr";
    good.pov = "lambert_sphere/scene.pov";
    good.povray_log = "lambert_sphere/povray.log";
    good.preview_native = "lambert_sphere/native.png";

    CaseReport bad;
    bad.name = "phong <highlight> & \"friends\"";
    bad.status = "fail";
    bad.messages = {"mean_abs 0.02 > 0.001 against POV-Ray"};
    bad.native_vs_povray.present = true;
    bad.native_vs_povray.metrics.mean_abs = 0.02;
    bad.native_vs_povray.metrics.max_abs = 0.3;
    bad.native_vs_povray.metrics.rmse = 0.05;
    bad.native_vs_povray.metrics.psnr = 26.0;
    bad.native_vs_povray.metrics.frac_over_1_255 = 0.4;
    bad.native_vs_povray.metrics.de2000_mean = 1.25;
    bad.native_vs_povray.metrics.de2000_p95 = 3.5;
    bad.native_vs_povray.metrics.de2000_max = 7.75;
    bad.native_vs_reference.present = true;
    bad.native_vs_reference.pass = true;
    bad.image_reference = "phong/ref dir/reference.exr";
    bad.reference_colorspace = "lin_rec709";
    return {good, bad};
}

ReportMeta meta() {
    ReportMeta m;
    m.specula_version = "0.1.0";
    m.povray_version = "POV-Ray 3.7.0.10.unofficial";
    m.povray_command = "povray +Iscene.pov";
    m.ocio_config = "imaging/config.ocio";
    m.suite_dir = "validation/suite";
    m.created_utc = "2024-01-01T00:00:00Z";
    return m;
}

TEST(Report, JsonHasTheDocumentedShape) {
    TempDir tmp("report-json");
    const std::string dir = tmp.file("out/report");  // created by write_report
    write_report(dir, meta(), two_cases());
    const auto j = nlohmann::json::parse(slurp(fs::path(dir) / "report.json"));

    EXPECT_EQ(j["meta"]["povray_version"], "POV-Ray 3.7.0.10.unofficial");
    EXPECT_EQ(j["summary"]["total"], 2);
    EXPECT_EQ(j["summary"]["pass"], 1);
    EXPECT_EQ(j["summary"]["fail"], 1);
    EXPECT_EQ(j["summary"]["error"], 0);
    ASSERT_EQ(j["cases"].size(), 2u);

    const auto& good = j["cases"][0];
    EXPECT_EQ(good["name"], "lambert_sphere");
    EXPECT_EQ(good["status"], "pass");
    const auto& nvp = good["metrics"]["native_vs_povray"];
    for (const char* k : {"mean_abs", "max_abs", "rmse", "psnr", "frac_over_1_255", "nonfinite",
                          "de2000_mean", "de2000_p95", "de2000_max", "thresholds", "pass"})
        EXPECT_TRUE(nvp.contains(k)) << k;
    EXPECT_TRUE(nvp["psnr"].is_null());  // identical images
    EXPECT_EQ(nvp["pass"], true);
    EXPECT_EQ(nvp["thresholds"]["max_mean_abs"], 1e-3);
    EXPECT_FALSE(nvp["thresholds"].contains("max_mean_difference"));  // not given
    EXPECT_TRUE(nvp["statistics"].is_null());
    EXPECT_EQ(nvp["thresholds"]["reason"], "deterministic, half quantisation only");
    EXPECT_TRUE(good["metrics"]["native_vs_reference"].is_null());
    EXPECT_EQ(good["images"]["native"], "lambert_sphere/native.exr");
    EXPECT_EQ(good["images"]["povray"], "lambert_sphere/povray.exr");
    EXPECT_TRUE(good["images"]["reference"].is_null());
    EXPECT_EQ(good["images"]["heatmap"], "lambert_sphere/heat_povray.png");
    EXPECT_EQ(good["pov"], "lambert_sphere/scene.pov");
    EXPECT_EQ(good["povray_log"], "lambert_sphere/povray.log");
    EXPECT_DOUBLE_EQ(good["timings"]["povray_trace_s"].get<double>(), 0.002);

    const auto& bad = j["cases"][1];
    EXPECT_EQ(bad["messages"][0], "mean_abs 0.02 > 0.001 against POV-Ray");
    EXPECT_DOUBLE_EQ(bad["metrics"]["native_vs_povray"]["mean_abs"].get<double>(), 0.02);
    EXPECT_DOUBLE_EQ(bad["metrics"]["native_vs_povray"]["de2000_p95"].get<double>(), 3.5);
    EXPECT_EQ(bad["metrics"]["native_vs_povray"]["pass"], false);
    for (const char* k : {"mean_abs", "max_abs", "rmse", "psnr", "frac_over_1_255"})
        EXPECT_TRUE(bad["metrics"]["native_vs_reference"][k].is_number()) << k;
    EXPECT_TRUE(bad["timings"]["povray_trace_s"].is_null());  // -1: unknown
    EXPECT_EQ(bad["reference_colorspace"], "lin_rec709");
}

TEST(Report, HtmlPutsFailuresFirstAndEscapes) {
    TempDir tmp("report-html");
    write_report(tmp.path().string(), meta(), two_cases());
    const std::string html = slurp(tmp.path() / "report.html");
    const auto bad = html.find("<h2>phong &lt;highlight&gt; &amp; &quot;friends&quot;");
    const auto good = html.find("<h2>lambert_sphere");
    ASSERT_NE(bad, std::string::npos) << html;
    ASSERT_NE(good, std::string::npos);
    EXPECT_LT(bad, good);
    EXPECT_EQ(html.find("<highlight>"), std::string::npos);
    EXPECT_NE(html.find("2 cases: 1 passed, 1 failed, 0 errors."), std::string::npos);
    EXPECT_NE(html.find("src=\"lambert_sphere/native.png\""), std::string::npos);
    EXPECT_NE(html.find("href=\"phong/ref%20dir/reference.exr\""), std::string::npos);
    EXPECT_NE(html.find("href=\"lambert_sphere/scene.pov\""), std::string::npos);
    EXPECT_NE(html.find("mean_abs 0.02 &gt; 0.001 against POV-Ray"), std::string::npos);
    EXPECT_NE(html.find("class=\"fail\">fail"), std::string::npos);  // a failing metric row
    EXPECT_NE(html.find("<td>CIEDE2000 mean / p95 / max</td><td>1.25 / 3.5 / 7.75</td>"),
              std::string::npos);
    // Self-contained: the script is inline, nothing is fetched from elsewhere.
    EXPECT_NE(html.find("<script>"), std::string::npos);
    EXPECT_EQ(html.find("<script src"), std::string::npos);
    EXPECT_EQ(html.find("http://"), std::string::npos);
    EXPECT_EQ(html.find("https://"), std::string::npos);
    // Only the two reports and the shared colour bar, no temporary files.
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(tmp.path()))
        names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"colorbar.png", "report.html", "report.json"}));
}

TEST(Report, ErrorsComeFirstTooAndOrderIsStable) {
    std::vector<CaseReport> cases(4);
    const char* names[] = {"p1", "e1", "p2", "f1"};
    const char* status[] = {"pass", "error", "pass", "fail"};
    for (int i = 0; i < 4; ++i)
        cases[i].name = names[i], cases[i].status = status[i];
    const std::string html = report_html(meta(), cases);
    const auto at = [&](const char* n) { return html.find(std::string("<h2>") + n + " "); };
    EXPECT_LT(at("e1"), at("f1"));
    EXPECT_LT(at("f1"), at("p1"));
    EXPECT_LT(at("p1"), at("p2"));
}

TEST(Report, HtmlStatesScalesMarginsAndFamilies) {
    std::vector<CaseReport> cases = two_cases();
    Comparison& c = cases[1].native_vs_povray;
    c.thresholds.max_mean_abs = 0.01;
    c.thresholds.max_frac_over_1_255 = 0.1;
    c.heatmap = "phong/heatmap_povray.png";
    c.mask = "phong/mask_povray.png";
    c.diff_exr = "phong/diff_povray.exr";
    c.heatmap_scale = 0.5;
    cases[1].preview_native = "phong/native.png";
    const std::string html = report_html(meta(), cases);
    // frac 0.4 of 0.1 is the worst share: 400 %.
    EXPECT_NE(html.find("<td class=\"margin\">400&nbsp;%</td>"), std::string::npos) << html;
    // The failing case opens on its heat map, whose legend states the scale.
    EXPECT_NE(html.find("<img src=\"phong/heatmap_povray.png\" alt=\"|native - POV-Ray|\" "
                        "data-kind=\"heat\" class=\"shown\">"),
              std::string::npos);
    EXPECT_NE(html.find("<span>0.5</span>"), std::string::npos);
    EXPECT_NE(html.find("src=\"phong/mask_povray.png\""), std::string::npos);
    EXPECT_NE(html.find("href=\"phong/diff_povray.exr\""), std::string::npos);
    // Families for the filter: "lambert" and the whole odd name (no underscore).
    EXPECT_NE(html.find("data-family=\"lambert\""), std::string::npos);
    EXPECT_NE(html.find("<option value=\"lambert\">lambert_ (1)</option>"), std::string::npos);
    // Index links point at ids that exist.
    EXPECT_NE(html.find("href=\"#case-lambert_sphere\""), std::string::npos);
    EXPECT_NE(html.find("id=\"case-lambert_sphere\""), std::string::npos);
}

// A comparison judged on statistics shows them in one line; the pixel-wise metrics stay, as
// information, and the margin comes from the statistics.
TEST(Report, HtmlShowsTheStatisticsOfAStatisticalComparison) {
    std::vector<CaseReport> cases = two_cases();
    Comparison& c = cases[0].native_vs_povray;
    c.metrics.mean_abs = 0.06;  // the noise, which a pixel-wise threshold would fail
    c.metrics.frac_over_1_255 = 0.9;
    c.thresholds.pixelwise = false;
    c.thresholds.statistical = true;
    c.thresholds.max_mean_difference = 0.005;
    c.thresholds.max_std_ratio_error = 0.05;
    c.statistics.mean_a = {0.5, 0.25, 0.125};
    c.statistics.mean_b = {0.5004, 0.25, 0.125};
    c.statistics.std_a = {0.058, 0.03, 0.01};
    c.statistics.std_b = {0.057, 0.03, 0.01};
    c.statistics.mean_difference = 0.0004;
    c.statistics.std_ratio_error = 0.012;
    const std::string html = report_html(meta(), cases);
    EXPECT_NE(html.find("<p class=\"statistics\">statistics: mean difference <span "
                        "class=\"pass\">0.0004</span> (max 0.005), std ratio error <span "
                        "class=\"pass\">0.012</span> (max 0.05)"),
              std::string::npos)
        << html;
    EXPECT_NE(html.find("mean 0.5 / 0.25 / 0.125 (native), 0.5004 / 0.25 / 0.125 (POV-Ray)"),
              std::string::npos);
    EXPECT_NE(html.find("<tr><td>mean |a-b|</td><td>0.06</td><td>not judged</td>"),
              std::string::npos);
    EXPECT_NE(html.find("<td class=\"margin\">24&nbsp;%</td>"), std::string::npos);  // 0.012/0.05
    // The pixel-wise comparisons show no statistics.
    EXPECT_EQ(html.find("statistics:"), html.rfind("statistics:"));
    c.statistics.std_ratio_error = 0.5;
    EXPECT_NE(report_html(meta(), cases)
                  .find("std ratio error <span class=\"fail\">0.5</span> (max 0.05)"),
              std::string::npos);
}

// The index shows the pair that fails: a case off against its reference alone shows that
// share, not POV-Ray's 0; a metric over a zero threshold is said in words, not as infinity.
TEST(Report, IndexShowsTheWorstPairAndNoInfiniteMargin) {
    std::vector<CaseReport> cases = two_cases();
    CaseReport& good = cases[0];
    good.status = "fail";
    good.native_vs_reference.present = true;
    good.native_vs_reference.metrics.frac_over_1_255 = 0.25;
    good.native_vs_reference.metrics.mean_abs = 0.003;
    good.native_vs_reference.thresholds.max_mean_abs = 0;
    const std::string html = report_html(meta(), cases);
    const std::size_t row = html.find("<a href=\"#case-lambert_sphere\">");
    ASSERT_NE(row, std::string::npos);
    const std::string line = html.substr(row, html.find("</tr>", row) - row);
    EXPECT_NE(line.find("<td>0.25</td>"), std::string::npos) << line;
    EXPECT_NE(line.find("over a 0 limit"), std::string::npos) << line;
    EXPECT_EQ(html.find("&infin;"), std::string::npos);
}

TEST(Report, AnInterruptedRunSaysSo) {
    ReportMeta m = meta();
    m.run.present = true;
    m.run.selection = {"lambert_sphere", "phong", "other"};
    EXPECT_EQ(report_html(m, two_cases()).find("interrupted"), std::string::npos);
    m.run.interrupted = true;
    EXPECT_NE(report_html(m, two_cases()).find("<strong>interrupted</strong>"), std::string::npos);
    EXPECT_EQ(report_json(m, two_cases())["meta"]["run"]["interrupted"], true);
}

TEST(Report, UnwritableFolderIsInputError) {
    TempDir tmp("report-bad");
    std::ofstream(tmp.file("file")) << "x";
    EXPECT_THROW(write_report(tmp.file("file/sub"), meta(), two_cases()), InputError);
}

}  // namespace
}  // namespace specula
