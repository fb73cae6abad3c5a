// SPDX-License-Identifier: Apache-2.0
// POV-Ray's best front and the time to error (benchmark/bench_front.cpp): the settings each
// front measures, the area-light modifiers in the exported scene, the Pareto front, the native
// time to an error level interpolated in log-log, and the levels it does not reach.
#include <cmath>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "benchmark/bench.h"
#include "imaging/error.h"

namespace specula {
namespace {

TEST(BenchFront, ParsesItsOption) {
    EXPECT_EQ(parse_povray_front("none"), PovrayFront::None);
    EXPECT_EQ(parse_povray_front("quick"), PovrayFront::Quick);
    EXPECT_EQ(parse_povray_front("full"), PovrayFront::Full);
    try {
        parse_povray_front("fast");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "--povray-front fast: expected none, quick or full");
    }
}

// Full: methods 1 and 2 x thresholds 0.0-0.3 x depths 1-4 x jitter, and with area lights 3
// sample counts x adaptive 0-2 x jitter, each without anti-aliasing and with two settings of
// it; quick: a subset of full. No setting twice.
TEST(BenchFront, FullIsEveryCombinationAndQuickASubset) {
    EXPECT_TRUE(povray_front_points(PovrayFront::None, true).empty());
    const auto full = povray_front_points(PovrayFront::Full, false);
    EXPECT_EQ(full.size(), 64u);
    const auto full_area = povray_front_points(PovrayFront::Full, true);
    EXPECT_EQ(full_area.size(), 64u + 3 * 3 * 3 * 2);
    std::set<std::string> all;
    for (const PovrayFrontPoint& p : full_area) {
        std::string key = p.value;
        EXPECT_TRUE(all.insert(key).second) << key;
        ASSERT_FALSE(p.aa.empty());
    }
    EXPECT_EQ(full[0].value, "AM1 A0.0 R1 -J");
    EXPECT_EQ(full[0].aa, (std::vector<std::string>{"+A0.0", "+AM1", "+R1", "-J"}));
    for (bool area : {false, true}) {
        const auto quick = povray_front_points(PovrayFront::Quick, area);
        EXPECT_LT(quick.size(), area ? 20u : 10u);
        for (const PovrayFrontPoint& p : quick)
            EXPECT_TRUE(all.count(p.value)) << p.value;
        bool with_area = false;
        for (const PovrayFrontPoint& p : quick)
            with_area |= p.area_samples > 0 && !p.area_modifiers.empty();
        EXPECT_EQ(with_area, area);
    }
}

TEST(BenchFront, AreaLightModifiersFollowEachAreaLight) {
    const std::string pov =
        "light_source {\n  <0, 5, 0>\n  color rgb <1, 1, 1>\n  area_light <1, 0, 0>, <0, 0, 1>, "
        "9, 9 fade_distance 2\n}\nsphere { 0, 1 }\n";
    EXPECT_EQ(with_area_light_modifiers(pov, ""), pov);
    EXPECT_EQ(with_area_light_modifiers(pov, "adaptive 1 jitter"),
              "light_source {\n  <0, 5, 0>\n  color rgb <1, 1, 1>\n  area_light <1, 0, 0>, <0, 0, "
              "1>, 9, 9 fade_distance 2\n  adaptive 1 jitter\n}\nsphere { 0, 1 }\n");
}

TEST(BenchFront, ParetoFrontIsSortedAndDominatedPointsLeave) {
    const auto f = pareto_front({{2.0, 0.01},
                                 {1.0, 0.02},
                                 {3.0, 0.015},
                                 {4.0, 0.005},
                                 {0.5, 0.05},
                                 {1.0, 0.03},
                                 {0.0, 0.1},
                                 {1.0, NAN}});
    ASSERT_EQ(f.size(), 4u);
    EXPECT_EQ(f[0].seconds, 0.5);
    EXPECT_EQ(f[1].seconds, 1.0);
    EXPECT_EQ(f[1].error, 0.02);
    EXPECT_EQ(f[2].seconds, 2.0);
    EXPECT_EQ(f[3].seconds, 4.0);
    EXPECT_TRUE(pareto_front({}).empty());
}

TEST(BenchFront, TimeToErrorInterpolatesInLogLog) {
    const std::vector<TimeError> front = {{1.0, 0.04}, {4.0, 0.01}, {16.0, 0.005}};
    // Between 1 s and 4 s the error falls as t^-1: 0.02 at 2 s.
    EXPECT_NEAR(time_to_error(front, 0.02), 2.0, 1e-12);
    EXPECT_NEAR(time_to_error(front, 0.01), 4.0, 1e-12);
    // Between 4 s and 16 s as t^-0.5: 0.01/sqrt(2) at 8 s.
    EXPECT_NEAR(time_to_error(front, 0.01 / std::sqrt(2.0)), 8.0, 1e-9);
    // Coarser than the fastest point: reached by it.
    EXPECT_EQ(time_to_error(front, 0.1), 1.0);
    // Finer than the finest: not reached.
    EXPECT_EQ(time_to_error(front, 0.004), -1);
    EXPECT_EQ(time_to_error({}, 0.01), -1);
}

BenchPoint point(double seconds, double rmse, const std::string& value) {
    BenchPoint p;
    p.value = value;
    p.render_s.median = seconds;
    p.error.rmse = rmse;
    return p;
}

// Each point of POV-Ray's front is a level; the native front's time to it, its ratio, and the
// geometric mean of the ratios over the levels reached.
TEST(BenchFront, TimeToErrorPerScene) {
    BenchSceneResult s;
    s.series.push_back({"native", "spp", {point(1, 0.04, "1"), point(4, 0.01, "4")}});
    s.series.push_back({"povray", "spp", {point(3, 0.04, "1"), point(12, 0.01, "4")}});
    s.series.push_back({"povray",
                        "adaptive",
                        {point(4, 0.02, "AM2 A0.3 R2 -J"), point(8, 0.002, "AM2 A0.0 R4 -J"),
                         point(20, 0.03, "slow and wrong")}});
    mark_pareto(s);
    set_time_to_error(s);
    // 12 s at 0.01 is dominated by 8 s at 0.002, and 20 s at 0.03 by 4 s at 0.02.
    ASSERT_EQ(s.time_to_error.size(), 3u);
    EXPECT_EQ(s.time_to_error[0].povray_value, "spp 1");
    EXPECT_NEAR(s.time_to_error[0].native_s, 1.0, 1e-12);
    EXPECT_NEAR(s.time_to_error[0].ratio, 3.0, 1e-12);
    EXPECT_EQ(s.time_to_error[1].povray_value, "AM2 A0.3 R2 -J");
    EXPECT_NEAR(s.time_to_error[1].native_s, 2.0, 1e-12);
    EXPECT_NEAR(s.time_to_error[1].ratio, 2.0, 1e-12);
    EXPECT_EQ(s.time_to_error[2].povray_value, "AM2 A0.0 R4 -J");
    EXPECT_EQ(s.time_to_error[2].native_s, -1);  // not reached
    EXPECT_EQ(s.time_to_error[2].ratio, -1);
    EXPECT_NEAR(s.time_to_error_geomean, std::sqrt(3.0 * 2.0), 1e-12);
    // Without a floor measured there is no bound.
    EXPECT_EQ(s.time_to_error[0].bound, -1);
    EXPECT_EQ(s.bound_geomean, -1);
}

// The floor bounds each level's ratio: POV-Ray's time over it. The whole processes' fronts
// take every point by its process time, Pareto or not by tracing time.
TEST(BenchFront, TheFloorBoundsEachLevelAndTheProcessesHaveTheirOwnFronts) {
    const auto with_process = [](BenchPoint p, double process) {
        p.process_s.median = process;
        return p;
    };
    BenchSceneResult s;
    // The native 1-spp point: 1 s of tracing in a 3 s process; the 4-spp one 4 s in 5 s.
    s.series.push_back(
        {"native",
         "spp",
         {with_process(point(1, 0.04, "1"), 3), with_process(point(4, 0.01, "4"), 5)}});
    // POV-Ray: 3 s in 6 s at 0.04; 8 s in 20 s at 0.01.
    s.series.push_back(
        {"povray",
         "spp",
         {with_process(point(3, 0.04, "1"), 6), with_process(point(8, 0.01, "4"), 20)}});
    s.floor_s = timing_of({0.5, 0.75, 0.6});
    mark_pareto(s);
    set_time_to_error(s);
    ASSERT_EQ(s.time_to_error.size(), 2u);
    const ErrorLevel &coarse = s.time_to_error[0], &fine = s.time_to_error[1];
    EXPECT_NEAR(coarse.ratio, 3.0, 1e-12);
    EXPECT_NEAR(coarse.bound, 3.0 / 0.6, 1e-12);  // the floor's median
    EXPECT_NEAR(fine.ratio, 2.0, 1e-12);
    EXPECT_NEAR(fine.bound, 8.0 / 0.6, 1e-12);
    EXPECT_NEAR(s.bound_geomean, std::sqrt(5.0 * 8.0 / 0.6), 1e-9);
    EXPECT_NEAR(coarse.povray_process_s, 6.0, 1e-12);
    EXPECT_NEAR(coarse.native_process_s, 3.0, 1e-12);
    EXPECT_NEAR(coarse.process_ratio, 2.0, 1e-12);
    EXPECT_NEAR(fine.process_ratio, 20.0 / 5.0, 1e-12);
    EXPECT_NEAR(s.process_geomean, std::sqrt(2.0 * 4.0), 1e-12);

    // A native point slower to trace but with less set-up sits on the process front alone:
    // 0.01 in 4.5 s of tracing, a 4.6 s process.
    s.series[0].points.push_back(with_process(point(4.5, 0.01, "lean"), 4.6));
    mark_pareto(s);
    set_time_to_error(s);
    ASSERT_EQ(s.time_to_error.size(), 2u);
    EXPECT_NEAR(s.time_to_error[1].native_s, 4.0, 1e-12);
    EXPECT_NEAR(s.time_to_error[1].native_process_s, 4.6, 1e-12);
    EXPECT_NEAR(s.time_to_error[1].process_ratio, 20.0 / 4.6, 1e-12);
}

}  // namespace
}  // namespace specula
