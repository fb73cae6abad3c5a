// SPDX-License-Identifier: Apache-2.0
// Shard arithmetic (--shard K/N) and `specula report merge`'s checks on synthesized shard
// reports; the end-to-end equality with a single run is tests/report/shard_merge_test.cpp.
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "imaging/error.h"
#include "report/report_merge.h"
#include "support/temp_dir.h"
#include "validation/shard.h"

namespace specula {
namespace {

namespace fs = std::filesystem;
using test_util::TempDir;

TEST(Shard, ParsesKOverN) {
    EXPECT_EQ(parse_shard("1/1").index, 1);
    const Shard s = parse_shard("3/4");
    EXPECT_EQ(s.index, 3);
    EXPECT_EQ(s.count, 4);
    EXPECT_EQ(s.str(), "3/4");
    EXPECT_FALSE(s.whole());
    EXPECT_TRUE(parse_shard("1/1").whole());
}

TEST(Shard, RejectsWhatIsNotKOverN) {
    for (const char* bad : {"", "2", "0/2", "3/2", "-1/2", "1/0", "1/-2", "a/2", "1/b", "1/2/3",
                            " 1/2", "1/2 ", "1.5/2", "1/99999999999999999999"}) {
        try {
            parse_shard(bad);
            ADD_FAILURE() << "accepted '" << bad << "'";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("--shard: expected K/N"), std::string::npos)
                << e.what();
            EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos)
                << e.what();
        }
    }
}

TEST(Shard, ShowsAValueWithControlCharactersEscaped) {
    try {
        parse_shard("1/\n2\x1b[2J");
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("got '1/\\u000a2\\u001b[2J'"), std::string::npos)
            << e.what();
    }
}

TEST(Shard, DealsRoundRobinInSuiteOrder) {
    EXPECT_EQ(shard_positions(7, {1, 3}), (std::vector<std::size_t>{0, 3, 6}));
    EXPECT_EQ(shard_positions(7, {2, 3}), (std::vector<std::size_t>{1, 4}));
    EXPECT_EQ(shard_positions(7, {3, 3}), (std::vector<std::size_t>{2, 5}));
    EXPECT_EQ(shard_positions(2, {4, 4}), std::vector<std::size_t>{});  // more shards than cases
    EXPECT_EQ(shard_positions(5, {1, 1}), (std::vector<std::size_t>{0, 1, 2, 3, 4}));
}

TEST(Shard, EveryCaseInExactlyOneShardAndSharesDifferByAtMostOne) {
    for (std::size_t n : {0u, 1u, 2u, 5u, 59u, 60u, 61u})
        for (int count : {1, 2, 3, 7, 64}) {
            std::multiset<std::size_t> seen;
            std::size_t lo = n, hi = 0;
            for (int k = 1; k <= count; ++k) {
                const std::vector<std::size_t> p = shard_positions(n, {k, count});
                EXPECT_TRUE(std::is_sorted(p.begin(), p.end()));
                for (std::size_t i : p)
                    EXPECT_EQ(shard_of(i, count), k);
                seen.insert(p.begin(), p.end());
                lo = std::min(lo, p.size());
                hi = std::max(hi, p.size());
            }
            EXPECT_EQ(seen.size(), n) << n << " cases, " << count << " shards";
            for (std::size_t i = 0; i < n; ++i)
                EXPECT_EQ(seen.count(i), 1u) << i;
            EXPECT_LE(hi - lo, 1u) << n << " cases, " << count << " shards";
        }
}

// A shard report folder as `validate --shard` writes it: its cases, each with a preview file.
class Merge : public ::testing::Test {
  protected:
    std::vector<std::string> selection = {"a_one", "b_two", "c_three"};

    ReportMeta meta(int index, int count) const {
        ReportMeta m;
        m.specula_version = "0.1.0";
        m.povray_version = "POV-Ray 3.7.0.10";
        m.povray_command = "/usr/bin/povray";
        m.suite_dir = "/suite";
        m.created_utc = "2026-01-0" + std::to_string(4 - index) + "T00:00:00Z";
        m.run.present = true;
        m.run.suite_digest = "fnv1a64:0123456789abcdef";
        m.run.selection = selection;
        m.run.shard = Shard{index, count};
        return m;
    }

    CaseReport make_case(const std::string& name) const {
        CaseReport c;
        c.name = name;
        c.status = "pass";
        c.native_vs_reference.present = true;
        c.native_vs_reference.pass = true;
        c.native_vs_reference.thresholds = {1e-5, 0, "round-off"};
        c.preview_native = "cases/" + name + "/native.png";
        c.native_s = 0.5;
        if (name == statistical) {
            Comparison& p = c.native_vs_povray;
            p.present = p.pass = true;
            p.thresholds = {0, 0, "crand", false, true, 0.005, 0.05};
            p.statistics.mean_a = {0.5, 0.5, 0.5};
            p.statistics.std_b = {0.06, 0.06, 0.06};
            p.statistics.mean_difference = 4e-4;
            p.statistics.std_ratio_error = 0.012;
        }
        return c;
    }

    std::string statistical;  // the case judged on statistics, if any

    std::string shard(const std::string& name, const ReportMeta& m,
                      const std::vector<std::string>& names) {
        const fs::path d = tmp.path() / name;
        std::vector<CaseReport> cases;
        for (const std::string& n : names) {
            cases.push_back(make_case(n));
            fs::create_directories(d / "cases" / n);
            std::ofstream(d / "cases" / n / "native.png") << n;
        }
        write_report(d.string(), m, cases);
        return d.string();
    }

    // The standard split: 1/2 holds a_one and c_three, 2/2 holds b_two.
    std::vector<std::string> two_shards() {
        return {shard("s2", meta(2, 2), {"b_two"}), shard("s1", meta(1, 2), {"a_one", "c_three"})};
    }

    std::string error_of(const std::vector<std::string>& dirs) {
        try {
            merge_shards(dirs, out());
        } catch (const InputError& e) {
            return e.what();
        }
        return "(no error)";
    }

    std::string out() const { return (tmp.path() / "merged").string(); }

    TempDir tmp{"merge"};
};

TEST_F(Merge, JoinsShardsInSuiteOrderWithTheirFiles) {
    const LoadedReport r = merge_shards(two_shards(), out());
    ASSERT_EQ(r.cases.size(), 3u);
    EXPECT_EQ(r.cases[0].name, "a_one");
    EXPECT_EQ(r.cases[1].name, "b_two");
    EXPECT_EQ(r.cases[2].name, "c_three");
    EXPECT_TRUE(r.meta.run.shard.whole());
    EXPECT_EQ(r.meta.run.selection, selection);
    EXPECT_EQ(r.meta.created_utc, "2026-01-02T00:00:00Z");  // the earliest shard's
    for (const std::string& n : selection) {
        std::ifstream in(fs::path(out()) / "cases" / n / "native.png");
        std::string text;
        in >> text;
        EXPECT_EQ(text, n);
    }
}

TEST_F(Merge, KeepsAStatisticalComparison) {
    statistical = "b_two";
    const LoadedReport r = merge_shards(two_shards(), out());
    const Comparison& p = r.cases[1].native_vs_povray;
    ASSERT_TRUE(p.present);
    EXPECT_FALSE(p.thresholds.pixelwise);
    EXPECT_TRUE(p.thresholds.statistical);
    EXPECT_DOUBLE_EQ(p.thresholds.max_mean_difference, 0.005);
    EXPECT_DOUBLE_EQ(p.thresholds.max_std_ratio_error, 0.05);
    EXPECT_DOUBLE_EQ(p.statistics.mean_difference, 4e-4);
    EXPECT_DOUBLE_EQ(p.statistics.std_ratio_error, 0.012);
    EXPECT_DOUBLE_EQ(p.statistics.std_b[2], 0.06);
    EXPECT_FALSE(r.cases[0].native_vs_povray.thresholds.statistical);
}

TEST_F(Merge, AWholeRunMergesAlone) {
    const std::string d = shard("whole", meta(1, 1), selection);
    const LoadedReport r = merge_shards({d}, out());
    EXPECT_EQ(r.cases.size(), 3u);
}

TEST_F(Merge, AnEmptyShardIsFine) {
    selection = {"a_one"};
    const LoadedReport r =
        merge_shards({shard("s1", meta(1, 2), {"a_one"}), shard("s2", meta(2, 2), {})}, out());
    EXPECT_EQ(r.cases.size(), 1u);
}

TEST_F(Merge, RefusesAMissingShardNamingItsCases) {
    const std::string e = error_of({shard("s1", meta(1, 2), {"a_one", "c_three"})});
    EXPECT_NE(e.find("shard 2/2 is missing (cases b_two)"), std::string::npos) << e;
}

TEST_F(Merge, RefusesOverlappingShards) {
    std::vector<std::string> d = two_shards();
    d.push_back(shard("s1_again", meta(1, 2), {"a_one", "c_three"}));
    const std::string e = error_of(d);
    EXPECT_NE(e.find("are both shard 1/2 (overlapping shards)"), std::string::npos) << e;
}

TEST_F(Merge, RefusesShardsOfDifferentSplits) {
    const std::string e = error_of(
        {shard("s1", meta(1, 2), {"a_one", "c_three"}), shard("t2", meta(2, 3), {"b_two"})});
    EXPECT_NE(e.find("shard count 3, but"), std::string::npos) << e;
    EXPECT_NE(e.find("not shards of one run"), std::string::npos) << e;
}

TEST_F(Merge, RefusesADifferentSuiteSelectionOrOptions) {
    ReportMeta m = meta(2, 2);
    m.run.suite_digest = "fnv1a64:ffffffffffffffff";
    std::string e =
        error_of({shard("s1", meta(1, 2), {"a_one", "c_three"}), shard("s2", m, {"b_two"})});
    EXPECT_NE(e.find("s2: suite digest fnv1a64:ffffffffffffffff (a different suite)"),
              std::string::npos)
        << e;

    m = meta(2, 2);
    m.run.specialize = false;
    e = error_of({shard("s1", meta(1, 2), {"a_one", "c_three"}), shard("s2b", m, {"b_two"})});
    EXPECT_NE(e.find("s2b: ran without specialization, but"), std::string::npos) << e;

    m = meta(2, 2);
    m.povray_version = "POV-Ray 3.8.0";
    e = error_of({shard("s1", meta(1, 2), {"a_one", "c_three"}), shard("s2c", m, {"b_two"})});
    EXPECT_NE(e.find("s2c: POV-Ray POV-Ray 3.8.0, but"), std::string::npos) << e;

    m = meta(2, 2);
    m.run.selection = {"a_one", "b_two"};
    e = error_of({shard("s1", meta(1, 2), {"a_one", "c_three"}), shard("s2d", m, {"b_two"})});
    EXPECT_NE(e.find("a different --case selection"), std::string::npos) << e;
}

TEST_F(Merge, RefusesAShardWithOtherCasesOrMissingFiles) {
    std::string e = error_of(
        {shard("s1", meta(1, 2), {"a_one"}), shard("s2", meta(2, 2), {"b_two", "c_three"})});
    EXPECT_NE(e.find("shard 1/2 holds cases a_one, but its run's selection puts a_one, c_three"),
              std::string::npos)
        << e;
    std::vector<std::string> d = two_shards();
    fs::remove(fs::path(d[0]) / "cases" / "b_two" / "native.png");
    e = error_of(d);
    EXPECT_NE(e.find("cases/b_two/native.png (linked by case b_two) is missing"), std::string::npos)
        << e;
    EXPECT_FALSE(fs::exists(out())) << "nothing is copied before every check passed";
}

TEST_F(Merge, RefusesOldReportsAndItsOwnInputAsOutput) {
    std::vector<std::string> d = two_shards();
    try {
        merge_shards(d, d[1]);
        ADD_FAILURE() << "merged into a shard folder";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("the output folder is also shard folder"),
                  std::string::npos)
            << e.what();
    }
    ReportMeta old = meta(1, 1);
    old.run = RunInfo{};
    const std::string e = error_of({shard("old", old, selection)});
    EXPECT_NE(e.find("old/report.json: /meta/run: missing"), std::string::npos) << e;
    EXPECT_NE(error_of({(tmp.path() / "nothing").string()}).find("report.json: cannot open"),
              std::string::npos);
}

// A case name from a shard's report.json becomes a folder name under the output: anything but
// one folder name is refused before any path is built, and nothing outside is touched.
TEST_F(Merge, RefusesCaseNamesThatAreNotOneFolderName) {
    const fs::path victim = tmp.path() / "victim";
    fs::create_directories(victim / "cases");
    std::ofstream(victim / "keep") << "keep";
    const std::string names[] = {victim.string(),
                                 "..",
                                 ".",
                                 "../victim",
                                 "a/b",
                                 "a\\b",
                                 std::string("a\0b", 3),
                                 "a\nb\x1b[2J",
                                 std::string(300, 'n')};
    for (const std::string& bad : names) {
        const fs::path d = tmp.path() / "evil";
        fs::create_directories(d);
        selection = {bad};
        write_report(d.string(), meta(1, 1), {make_case(bad)});
        const std::string e = error_of({d.string()});
        EXPECT_NE(e.find("expected a case name (one folder name of at most 200 bytes"),
                  std::string::npos)
            << e;
        EXPECT_EQ(e.find('\0'), std::string::npos) << "the message shows the name escaped";
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
        EXPECT_EQ(e.find('\x1b'), std::string::npos) << e;
        EXPECT_TRUE(fs::is_regular_file(victim / "keep"));
        EXPECT_TRUE(fs::is_directory(victim / "cases"));
        EXPECT_FALSE(fs::exists(out()));
    }
}

// The links of a case are checked as written (in its folder) and as resolved (no symbolic
// link out of the shard's folder, only regular files), and a case folder holding anything
// but files and folders is not copied.
TEST_F(Merge, RefusesLinksOutsideTheCaseFolder) {
    const fs::path victim = tmp.path() / "victim";
    fs::create_directories(victim);
    std::ofstream(victim / "secret") << "secret";
    selection = {"a_one"};
    for (const std::string& rel :
         {(victim / "secret").string(), std::string("cases/a_one/../../../victim/secret"),
          std::string("cases/b_two/native.png"), std::string("cases/a_one/./native.png")}) {
        const fs::path d = tmp.path() / "evil";
        fs::create_directories(d / "cases/a_one");
        CaseReport c = make_case("a_one");
        c.preview_native = rel;
        write_report(d.string(), meta(1, 1), {c});
        const std::string e = error_of({d.string()});
        EXPECT_NE(e.find("outside its folder cases/a_one/"), std::string::npos) << e;
    }
    std::string d = shard("linked", meta(1, 1), {"a_one"});
    fs::remove(fs::path(d) / "cases/a_one/native.png");
    fs::create_symlink(victim / "secret", fs::path(d) / "cases/a_one/native.png");
    std::string e = error_of({d});
    EXPECT_NE(e.find("outside the report folder"), std::string::npos) << e;

    d = shard("fifo", meta(1, 1), {"a_one"});
    fs::remove(fs::path(d) / "cases/a_one/native.png");
    ASSERT_EQ(mkfifo((fs::path(d) / "cases/a_one/native.png").c_str(), 0600), 0);
    e = error_of({d});
    EXPECT_NE(e.find("native.png: not a regular file"), std::string::npos) << e;

    d = shard("extra", meta(1, 1), {"a_one"});
    fs::create_directory_symlink(victim, fs::path(d) / "cases/a_one/more");
    e = error_of({d});
    EXPECT_NE(e.find("more: not a regular file or folder"), std::string::npos) << e;
    EXPECT_FALSE(fs::exists(out())) << "nothing is copied before every check passed";

    d = shard("linked_folder", meta(1, 1), {"a_one"});
    fs::rename(fs::path(d) / "cases/a_one", fs::path(d) / "cases/real");
    fs::create_directory_symlink(fs::path(d) / "cases/real", fs::path(d) / "cases/a_one");
    e = error_of({d});
    EXPECT_NE(e.find("a_one: not a folder"), std::string::npos) << e;
    EXPECT_TRUE(fs::is_regular_file(victim / "secret"));
}

// Merging again into the same folder replaces each case's folder and leaves nothing else.
TEST_F(Merge, MergingAgainReplacesTheCaseFolders) {
    merge_shards(two_shards(), out());
    std::ofstream(fs::path(out()) / "cases/a_one/stale.png") << "old";
    const LoadedReport r = merge_shards(two_shards(), out());
    EXPECT_EQ(r.cases.size(), 3u);
    EXPECT_TRUE(fs::is_regular_file(fs::path(out()) / "cases/a_one/native.png"));
    EXPECT_FALSE(fs::exists(fs::path(out()) / "cases/a_one/stale.png"));
    EXPECT_FALSE(fs::exists(fs::path(out()) / ".merge-replaced"));
}

TEST(ReadReport, RoundTripsTheRun) {
    TempDir tmp("run");
    ReportMeta m;
    m.run.present = true;
    m.run.suite_digest = "fnv1a64:00000000000000ff";
    m.run.selection = {"x", "y"};
    m.run.specialize = false;
    m.run.shard = Shard{2, 5};
    write_report(tmp.path().string(), m, {});
    const LoadedReport r = read_report(tmp.path().string());
    EXPECT_TRUE(r.meta.run.present);
    EXPECT_EQ(r.meta.run.suite_digest, m.run.suite_digest);
    EXPECT_EQ(r.meta.run.selection, m.run.selection);
    EXPECT_FALSE(r.meta.run.specialize);
    EXPECT_FALSE(r.meta.run.update_references);
    EXPECT_EQ(r.meta.run.shard.str(), "2/5");
}

}  // namespace
}  // namespace specula
