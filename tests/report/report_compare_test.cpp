// SPDX-License-Identifier: Apache-2.0
// report.json read back, the baseline comparison's rules and the JUnit XML.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "imaging/error.h"
#include "report/junit.h"
#include "report/report_compare.h"
#include "support/shell.h"
#include "support/temp_dir.h"
#include "validation/study.h"

namespace specula {
namespace {

namespace fs = std::filesystem;
using test_util::TempDir;
using testing::slurp;

CaseReport make_case(const std::string& name, const std::string& status, double mean) {
    CaseReport c;
    c.name = name;
    c.status = status;
    c.native_vs_povray.present = true;
    c.native_vs_povray.pass = status == "pass";
    c.native_vs_povray.metrics.mean_abs = mean;
    c.native_vs_povray.thresholds = {1e-3, 1e-3, "why"};
    c.native_vs_povray.heatmap = "cases/" + name + "/heatmap_povray.png";
    c.native_vs_povray.heatmap_scale = 0.02;
    c.preview_native = "cases/" + name + "/native.png";
    return c;
}

TEST(ReadReport, RoundTripsWhatWriteReportWrote) {
    TempDir tmp("roundtrip");
    ReportMeta meta;
    meta.specula_version = "0.1.0";
    meta.created_utc = "2024-01-01T00:00:00Z";
    std::vector<CaseReport> cases = {make_case("a_one", "pass", 1e-4),
                                     make_case("b_two", "fail", 0.5)};
    cases[0].native_vs_povray.metrics.psnr = std::numeric_limits<double>::infinity();
    cases[1].native_vs_povray.metrics.nonfinite = 2;
    cases[1].native_vs_povray.metrics.mean_abs = std::numeric_limits<double>::infinity();
    cases[1].native_vs_povray.metrics.psnr = -std::numeric_limits<double>::infinity();
    cases[1].messages = {"too far"};
    cases[1].povray_trace_s = -1;
    // A study (validation/study.h) survives the round trip too.
    StudyResult& st = cases[0].study;
    st.present = true;
    st.parameter = "/materials/floor/color/filter";
    st.truth_value = "nearest";
    st.truth_spp = 256;
    st.truth_preview = "cases/a_one/truth.png";
    StudyRow row;
    row.name = "mipmap";
    row.vs_truth.mean_abs = 0.01;
    row.bound = 0.04;
    row.bound_min = 0.005;
    row.preview = "cases/a_one/mipmap.png";
    st.rows = {row};
    write_report(tmp.path().string(), meta, cases);
    const LoadedReport r = read_report(tmp.path().string());
    EXPECT_EQ(r.meta.created_utc, meta.created_utc);
    ASSERT_EQ(r.cases.size(), 2u);
    EXPECT_EQ(r.cases[0].name, "a_one");
    EXPECT_DOUBLE_EQ(r.cases[0].native_vs_povray.metrics.mean_abs, 1e-4);
    EXPECT_EQ(r.cases[0].native_vs_povray.heatmap, "cases/a_one/heatmap_povray.png");
    EXPECT_DOUBLE_EQ(r.cases[0].native_vs_povray.heatmap_scale, 0.02);
    EXPECT_FALSE(r.cases[0].native_vs_reference.present);
    // Nulls come back as what they stood for.
    EXPECT_TRUE(std::isinf(r.cases[1].native_vs_povray.metrics.mean_abs));
    EXPECT_LT(r.cases[1].native_vs_povray.metrics.psnr, 0);
    EXPECT_TRUE(std::isinf(r.cases[0].native_vs_povray.metrics.psnr));  // identical: +inf
    EXPECT_EQ(r.cases[1].messages, std::vector<std::string>{"too far"});
    EXPECT_EQ(r.cases[1].povray_trace_s, -1);
    ASSERT_TRUE(r.cases[0].study.present);
    ASSERT_EQ(r.cases[0].study.rows.size(), 1u);
    EXPECT_DOUBLE_EQ(r.cases[0].study.rows[0].vs_truth.mean_abs, 0.01);
    EXPECT_DOUBLE_EQ(r.cases[0].study.rows[0].bound, 0.04);
    EXPECT_DOUBLE_EQ(r.cases[0].study.rows[0].bound_min, 0.005);
    EXPECT_FALSE(r.cases[1].study.present);
    // And the rewritten report is the same document.
    TempDir again("roundtrip-again");
    write_report(again.path().string(), r.meta, r.cases);
    auto slurp = [](const fs::path& p) {
        std::ifstream in(p);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    EXPECT_EQ(slurp(again.path() / "report.json"), slurp(tmp.path() / "report.json"));
}

// A comparison judged on statistics (validation/thresholds.h): only the statistical pair
// in its thresholds, the statistics beside the metrics.
void make_statistical(Comparison& c, double mean_difference, bool with_pixelwise = false) {
    c.thresholds.pixelwise = with_pixelwise;
    c.thresholds.statistical = true;
    c.thresholds.max_mean_difference = 0.005;
    c.thresholds.max_std_ratio_error = 0.05;
    c.statistics.mean_a = {0.5, 0.25, 0.125};
    c.statistics.std_a = {0.0575, 0.03, 0};
    c.statistics.mean_b = {0.5004, 0.25, 0.125};
    c.statistics.std_b = {0.0577, 0.03, 0};
    c.statistics.mean_difference = mean_difference;
    c.statistics.std_ratio_error = 0.012;
}

TEST(ReadReport, RoundTripsStatisticalThresholdsAndStatistics) {
    TempDir tmp("roundtrip-stats");
    std::vector<CaseReport> cases = {make_case("finish_crand", "pass", 0.06),
                                     make_case("lambert", "pass", 1e-4)};
    make_statistical(cases[0].native_vs_povray, 4e-4);
    Comparison& both = cases[0].native_vs_reference = cases[0].native_vs_povray;
    make_statistical(both, 1e-3, true);
    both.statistics.std_ratio_error = std::numeric_limits<double>::infinity();  // flat other
    write_report(tmp.path().string(), ReportMeta{}, cases);
    const auto j = nlohmann::json::parse(slurp(tmp.path() / "report.json"));
    const auto& pov = j["cases"][0]["metrics"]["native_vs_povray"];
    // Only the pair the case gave: a limit that does not apply is not written.
    EXPECT_EQ(pov["thresholds"], nlohmann::json::parse(R"({"max_mean_difference": 0.005,
        "max_std_ratio_error": 0.05, "reason": "why"})"));
    EXPECT_DOUBLE_EQ(pov["statistics"]["mean_b"][0].get<double>(), 0.5004);
    EXPECT_DOUBLE_EQ(pov["threshold_use"].get<double>(), 0.012 / 0.05);
    EXPECT_EQ(j["cases"][0]["metrics"]["native_vs_reference"]["thresholds"].size(), 5u);
    EXPECT_TRUE(
        j["cases"][0]["metrics"]["native_vs_reference"]["statistics"]["std_ratio_error"].is_null());
    EXPECT_TRUE(j["cases"][1]["metrics"]["native_vs_povray"]["statistics"].is_null());
    EXPECT_FALSE(
        j["cases"][1]["metrics"]["native_vs_povray"]["thresholds"].contains("max_mean_difference"));

    const LoadedReport r = read_report(tmp.path().string());
    const Comparison& p = r.cases[0].native_vs_povray;
    EXPECT_FALSE(p.thresholds.pixelwise);
    EXPECT_TRUE(p.thresholds.statistical);
    EXPECT_DOUBLE_EQ(p.thresholds.max_mean_difference, 0.005);
    EXPECT_DOUBLE_EQ(p.thresholds.max_std_ratio_error, 0.05);
    EXPECT_DOUBLE_EQ(p.statistics.mean_difference, 4e-4);
    EXPECT_DOUBLE_EQ(p.statistics.std_ratio_error, 0.012);
    EXPECT_DOUBLE_EQ(p.statistics.std_a[0], 0.0575);
    EXPECT_DOUBLE_EQ(p.statistics.mean_b[0], 0.5004);
    const Comparison& b = r.cases[0].native_vs_reference;
    EXPECT_TRUE(b.thresholds.pixelwise && b.thresholds.statistical);
    EXPECT_TRUE(std::isinf(b.statistics.std_ratio_error));  // null comes back as +inf
    const Comparison& plain = r.cases[1].native_vs_povray;
    EXPECT_TRUE(plain.thresholds.pixelwise);
    EXPECT_FALSE(plain.thresholds.statistical);
    TempDir again("roundtrip-stats-again");
    write_report(again.path().string(), r.meta, r.cases);
    EXPECT_EQ(slurp(again.path() / "report.json"), slurp(tmp.path() / "report.json"));
}

// report.json is read from wherever a run left it: the statistical half is checked as
// strictly as case.json is.
TEST(ReadReport, RefusesMalformedStatisticalThresholdsAndStatistics) {
    TempDir tmp("bad-stats");
    std::vector<CaseReport> cases = {make_case("finish_crand", "pass", 0.06)};
    make_statistical(cases[0].native_vs_povray, 4e-4);
    write_report(tmp.path().string(), ReportMeta{}, cases);
    const auto good = nlohmann::json::parse(slurp(tmp.path() / "report.json"));
    const std::string at = "/cases/0/metrics/native_vs_povray";
    const auto refused = [&](const std::function<void(nlohmann::json&)>& edit,
                             const std::string& message) {
        nlohmann::json j = good;
        edit(j["cases"][0]["metrics"]["native_vs_povray"]);
        std::ofstream(tmp.path() / "report.json") << j.dump();
        try {
            read_report(tmp.path().string());
            ADD_FAILURE() << "accepted: " << message;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("report.json: " + at + message), std::string::npos)
                << e.what();
        }
    };
    refused([](auto& c) { c["thresholds"].erase("max_std_ratio_error"); },
            "/thresholds/max_std_ratio_error: missing");
    refused([](auto& c) { c["thresholds"]["max_mean_difference"] = -1; },
            "/thresholds/max_mean_difference: expected a number >= 0");
    refused([](auto& c) { c["thresholds"]["max_mean_difference"] = nullptr; },
            "/thresholds/max_mean_difference: expected a number >= 0");
    refused([](auto& c) { c["thresholds"]["max_mean_abs"] = 0.1; },
            "/thresholds/max_frac_over_1_255: missing");
    refused([](auto& c) { c["thresholds"]["max_ratio"] = 0.1; },
            "/thresholds/max_ratio: unknown key");
    refused(
        [](auto& c) {
            c["thresholds"] = {{"reason", "r"}};
        },
        "/thresholds: expected max_mean_abs and max_frac_over_1_255, or max_mean_difference "
        "and max_std_ratio_error, or both pairs");
    refused([](auto& c) { c.erase("statistics"); }, "/statistics: missing");
    refused([](auto& c) { c["statistics"] = nullptr; },
            "/statistics: expected an object (the thresholds are statistical)");
    refused(
        [](auto& c) {
            c["statistics"]["mean_a"] = {0.5, 0.25};
        },
        "/statistics/mean_a: expected [R, G, B]");
    refused([](auto& c) { c["statistics"]["std_b"][1] = -0.1; },
            "/statistics/std_b/1: expected a number >= 0 or null");
    refused([](auto& c) { c["statistics"]["mean_b"][2] = "0.1"; },
            "/statistics/mean_b/2: expected a number or null");
    refused([](auto& c) { c["statistics"]["mean_difference"] = -0.001; },
            "/statistics/mean_difference: expected a number >= 0 or null");
    refused([](auto& c) { c["statistics"].erase("std_ratio_error"); },
            "/statistics/std_ratio_error: missing");
    refused(
        [](auto& c) {
            c["thresholds"] = {
                {"max_mean_abs", 0.1}, {"max_frac_over_1_255", 0.1}, {"reason", "r"}};
        },
        "/statistics: expected null (the thresholds are not statistical)");
}

// A study's bounds: both ends read, each row bound named, and a lower bound above the upper
// one refused (a row that could never pass).
TEST(ReadStudy, BoundsAreRowsWithAReasonAndOrdered) {
    const auto spec = [](const std::string& bounds) {
        return nlohmann::json::parse(
            R"({"parameter": "/objects/0/material", "values": ["seed"],
                "ground_truth": {"value": "povray", "spp": 1}, "reason": "why")" +
            bounds + "}");
    };
    const StudySpec s = read_study(spec(R"(, "min_mean_abs_vs_truth": {"seed": 0.04},
                  "max_mean_abs_vs_truth": {"seed": 0.08, "povray": 0.001})"),
                                   "c.json", "/study");
    EXPECT_DOUBLE_EQ(s.min_mean_abs.at("seed"), 0.04);
    EXPECT_DOUBLE_EQ(s.max_mean_abs.at("seed"), 0.08);
    const auto refused = [&](const std::string& bounds, const std::string& message) {
        try {
            read_study(spec(bounds), "c.json", "/study");
            ADD_FAILURE() << "accepted: " << bounds;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
        }
    };
    refused(R"(, "min_mean_abs_vs_truth": {"seed": 0.09}, "max_mean_abs_vs_truth": {"seed": 0.08})",
            "c.json: /study/min_mean_abs_vs_truth/seed: expected a bound <= max_mean_abs_vs_truth");
    refused(R"(, "min_mean_abs_vs_truth": {"bicubic": 0.01})",
            "c.json: /study/min_mean_abs_vs_truth/bicubic: not a row");
    refused(R"(, "min_mean_abs_vs_truth": {"seed": -1})",
            "c.json: /study/min_mean_abs_vs_truth/seed: expected a number >= 0");
}

TEST(ReadReport, NamesTheFileAndPointer) {
    TempDir tmp("bad-report");
    try {
        read_report(tmp.path().string());
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), (tmp.path() / "report.json").string() +
                                             ": cannot open (expected the report.json of a "
                                             "`specula validate` run)");
    }
    std::ofstream(tmp.path() / "report.json") << R"({"meta": {"specula_version": "1",
      "povray_version": "", "povray_command": "", "ocio_config": "", "suite_dir": "",
      "created_utc": ""}, "cases": [{"name": "x", "status": "maybe"}]})";
    try {
        read_report(tmp.path().string());
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("report.json: /cases/0/description: missing"),
                  std::string::npos)
            << e.what();
    }
    std::ofstream(tmp.path() / "report.json") << "{not json";
    EXPECT_THROW(read_report(tmp.path().string()), InputError);
    // A number beyond a double is nlohmann's out_of_range, not a parse_error: it escaped as an
    // internal error (the case reader had the same hole, found by its fuzzer's regression).
    std::ofstream(tmp.path() / "report.json") << R"({"meta": 1e999})";
    EXPECT_THROW(read_report(tmp.path().string()), InputError);
}

TEST(Baseline, MarksRegressionsImprovementsNewAndMissing) {
    TempDir tmp("baseline");
    const fs::path old_dir = tmp.path() / "old", new_dir = tmp.path() / "new";
    LoadedReport old;
    old.cases = {make_case("same", "pass", 1e-4),     make_case("worse", "pass", 1e-4),
                 make_case("slightly", "pass", 1e-4), make_case("broke", "pass", 1e-4),
                 make_case("better", "fail", 5e-3),   make_case("gone", "pass", 0)};
    fs::create_directories(old_dir / "cases/worse");
    std::ofstream(old_dir / "cases/worse/native.png") << "png";
    std::vector<CaseReport> now = {make_case("same", "pass", 1e-4),
                                   make_case("worse", "pass", 3e-4),       // +0.2 of threshold
                                   make_case("slightly", "pass", 1.5e-4),  // +0.05: within
                                   make_case("broke", "error", 1e-4),
                                   make_case("better", "pass", 5e-4),
                                   make_case("fresh", "pass", 0)};
    ReportMeta meta;
    compare_with_baseline(meta, now, old, old_dir.string(), new_dir.string(), 0.1);
    EXPECT_EQ(now[0].baseline.change, "unchanged");
    EXPECT_EQ(now[1].baseline.change, "regressed");
    EXPECT_EQ(now[2].baseline.change, "unchanged");
    EXPECT_EQ(now[3].baseline.change, "regressed");  // status only
    EXPECT_EQ(now[4].baseline.change, "improved");
    EXPECT_EQ(now[5].baseline.change, "new");
    EXPECT_EQ(meta.baseline.regressed, 2);
    EXPECT_EQ(meta.baseline.improved, 1);
    EXPECT_EQ(meta.baseline.missing, std::vector<std::string>{"gone"});
    ASSERT_EQ(now[1].baseline.metrics.size(), 2u);
    EXPECT_TRUE(now[1].baseline.metrics[0].worse);
    EXPECT_DOUBLE_EQ(now[1].baseline.metrics[0].old_value, 1e-4);
    // The old picture is copied in, so the new report links nothing outside its folder.
    EXPECT_EQ(now[1].baseline.preview_native, "baseline/cases/worse/native.png");
    EXPECT_TRUE(fs::is_regular_file(new_dir / "baseline/cases/worse/native.png"));
    EXPECT_EQ(now[0].baseline.preview_native, "");  // not on disk: not shown

    // A tighter tolerance catches the small growth too.
    compare_with_baseline(meta, now, old, old_dir.string(), new_dir.string(), 0.01);
    EXPECT_EQ(now[2].baseline.change, "regressed");
    EXPECT_THROW(compare_with_baseline(meta, now, old, old_dir.string(), new_dir.string(), -1),
                 InputError);
    EXPECT_THROW(check_distinct_folders(old_dir.string(), (old_dir / ".").string()), InputError);
    EXPECT_NO_THROW(check_distinct_folders(old_dir.string(), new_dir.string()));
}

// A baseline read from disk is untrusted: an old report naming a file outside its folder,
// as written or through a symbolic link, is refused and nothing is copied from it.
TEST(Baseline, CopiesNothingFromOutsideTheOldFolder) {
    TempDir tmp("baseline-escape");
    const fs::path old_dir = tmp.path() / "old", new_dir = tmp.path() / "new";
    const fs::path secret = tmp.path() / "secret.png";
    std::ofstream(secret) << "secret";
    fs::create_directories(old_dir / "cases/x");
    CaseReport o = make_case("x", "pass", 1e-4);
    o.preview_native = secret.string();
    write_report(old_dir.string(), ReportMeta{}, {o});
    try {
        read_report(old_dir.string());
        ADD_FAILURE() << "read a report linking " << secret;
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("outside its folder cases/x/"), std::string::npos)
            << e.what();
    }
    // The copy checks again what each link resolves to.
    for (const std::string& rel : {secret.string(), std::string("../secret.png")}) {
        LoadedReport old;
        old.cases = {make_case("x", "pass", 1e-4)};
        old.cases[0].preview_native = rel;
        std::vector<CaseReport> now = {make_case("x", "pass", 1e-4)};
        ReportMeta meta;
        EXPECT_THROW(compare_with_baseline(meta, now, old, old_dir.string(), new_dir.string(), 0.1),
                     InputError)
            << rel;
    }
    fs::create_symlink(secret, old_dir / "cases/x/native.png");
    LoadedReport old;
    old.cases = {make_case("x", "pass", 1e-4)};
    std::vector<CaseReport> now = {make_case("x", "pass", 1e-4)};
    ReportMeta meta;
    try {
        compare_with_baseline(meta, now, old, old_dir.string(), new_dir.string(), 0.1);
        ADD_FAILURE() << "followed a link out of the baseline folder";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("outside the report folder"), std::string::npos)
            << e.what();
    }
    EXPECT_FALSE(fs::exists(new_dir / "baseline/cases/x/native.png"));

    // A link where the copy goes is replaced, not written through.
    fs::remove(old_dir / "cases/x/native.png");
    std::ofstream(old_dir / "cases/x/native.png") << "old picture";
    fs::create_directories(new_dir / "baseline/cases/x");
    fs::create_symlink(secret, new_dir / "baseline/cases/x/native.png");
    compare_with_baseline(meta, now, old, old_dir.string(), new_dir.string(), 0.1);
    EXPECT_FALSE(fs::is_symlink(new_dir / "baseline/cases/x/native.png"));
    EXPECT_EQ(slurp(new_dir / "baseline/cases/x/native.png"), "old picture");
    EXPECT_EQ(slurp(secret), "secret");
}

// A statistical comparison regresses on the statistics it is judged by, not on the pixel-wise
// metrics it ignores (they measure the noise).
TEST(Baseline, StatisticalComparisonsAreComparedOnTheirStatistics) {
    TempDir tmp("baseline-stats");
    LoadedReport old;
    old.cases = {make_case("crand", "pass", 0.06), make_case("was_pixelwise", "pass", 0.06)};
    make_statistical(old.cases[0].native_vs_povray, 1e-3);
    std::vector<CaseReport> now = {make_case("crand", "pass", 0.2),  // noise: not judged
                                   make_case("was_pixelwise", "pass", 0.06)};
    make_statistical(now[0].native_vs_povray, 2e-3);  // +0.2 of its threshold
    make_statistical(now[1].native_vs_povray, 1e-3);
    ReportMeta meta;
    compare_with_baseline(meta, now, old, (tmp.path() / "old").string(),
                          (tmp.path() / "new").string(), 0.1);
    EXPECT_EQ(now[0].baseline.change, "regressed");
    ASSERT_EQ(now[0].baseline.metrics.size(), 2u);
    EXPECT_EQ(now[0].baseline.metrics[0].metric, "mean_difference");
    EXPECT_TRUE(now[0].baseline.metrics[0].worse);
    EXPECT_DOUBLE_EQ(now[0].baseline.metrics[0].old_value, 1e-3);
    EXPECT_DOUBLE_EQ(now[0].baseline.metrics[0].limit, 0.005);
    EXPECT_EQ(now[0].baseline.metrics[1].metric, "std_ratio_error");
    EXPECT_FALSE(now[0].baseline.metrics[1].worse);
    // The baseline had no statistics: nothing to compare but the status.
    EXPECT_EQ(now[1].baseline.change, "unchanged");
    EXPECT_TRUE(now[1].baseline.metrics.empty());
}

TEST(Junit, OneTestcasePerCaseEscaped) {
    ReportMeta meta;
    meta.created_utc = "2024-01-01T00:00:00Z";
    std::vector<CaseReport> cases = {make_case("tex_a<b>", "fail", 1), make_case("e", "error", 0),
                                     make_case("mesh_ok", "pass", 0),
                                     make_case("mesh_reg", "pass", 0)};
    cases[0].messages = {"mean \"too\" high & wide"};
    cases[0].native_s = 0.25;
    cases[0].povray_s = 1.0;
    cases[1].messages = {"POV-Ray\x01 failed"};
    cases[3].baseline.change = "regressed";
    cases[3].baseline.metrics = {{"native_vs_povray", "mean_abs", 0, 1e-3, 1e-3, true}};
    const std::string x = junit_xml(meta, cases, "../out/report.html");
    EXPECT_NE(x.find("tests=\"4\" failures=\"2\" errors=\"1\""), std::string::npos) << x;
    EXPECT_NE(x.find("<testcase classname=\"specula.validate.tex\" name=\"tex_a&lt;b&gt;\" "
                     "time=\"1.250\">"),
              std::string::npos)
        << x;
    EXPECT_NE(x.find("message=\"mean &quot;too&quot; high &amp; wide\""), std::string::npos);
    EXPECT_NE(x.find("<error type=\"error\" message=\"POV-Ray  failed\">"), std::string::npos);
    EXPECT_NE(x.find("<failure type=\"regression\""), std::string::npos);
    EXPECT_NE(x.find("<system-out>../out/report.html (case mesh_ok)</system-out>"),
              std::string::npos);
    EXPECT_EQ(x.find("\x01"), std::string::npos);
}

}  // namespace
}  // namespace specula
