// SPDX-License-Identifier: Apache-2.0
// Scale-out end to end, through the real command on the two-case report suite: one run with
// --jobs 2, the same run as two shards (each serial) joined by `specula report merge`, and
// the joined report.json equal to the single run's apart from timings and the creation time;
// the same files in both folders; the command's refusals with exit code 2.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/shell.h"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

struct CliRun {
    int code = -1;
    std::string out, err;
};

using specula::testing::slurp;

class ShardMerge : public ::testing::Test {
  protected:
    static fs::path dir() { return fs::path(SPECULA_SHARD_TEST_OUT); }

    static CliRun run(const std::string& args) {
        const std::string cmd = std::string(SPECULA_CLI) + " " + args + " > " +
                                (dir() / "stdout").string() + " 2> " + (dir() / "stderr").string();
        const int status = std::system(cmd.c_str());
        CliRun r;
        r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        r.out = slurp(dir() / "stdout");
        r.err = slurp(dir() / "stderr");
        return r;
    }

    static std::string validate(const std::string& out, const std::string& extra) {
        return "validate --suite " + std::string(SPECULA_REPORT_SUITE) + " --out " +
               (dir() / out).string() + " --threads 1 " + extra;
    }

    // report.json without what may differ between a single run and a merged one.
    static json comparable(const std::string& folder) {
        json j = json::parse(slurp(dir() / folder / "report.json"));
        j["meta"].erase("created_utc");
        for (json& c : j["cases"])
            c.erase("timings");
        return j;
    }

    static std::set<std::string> files(const std::string& folder) {
        std::set<std::string> out;
        for (const auto& e : fs::recursive_directory_iterator(dir() / folder))
            if (e.is_regular_file())
                out.insert(fs::relative(e.path(), dir() / folder).generic_string());
        return out;
    }

    static void SetUpTestSuite() {
        fs::remove_all(dir());
        fs::create_directories(dir());
    }
};

TEST_F(ShardMerge, TwoShardsMergedEqualOneParallelRun) {
    // broken_light fails on purpose: every run exits 1 and still writes its report.
    CliRun r = run(validate("single", "--jobs 2"));
    ASSERT_EQ(r.code, 1) << r.out << r.err;
    r = run(validate("shard1", "--shard 1/2"));
    ASSERT_EQ(r.code, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("shard 1/2: 1 of the 2 selected cases"), std::string::npos) << r.out;
    r = run(validate("shard2", "--shard 2/2"));
    ASSERT_EQ(r.code, 0) << r.out << r.err;  // demo_lambert alone passes
    // Shards in any order; the merge exits as `validate` would have.
    r = run("report merge " + (dir() / "shard2").string() + " " + (dir() / "shard1").string() +
            " --out " + (dir() / "merged").string() + " --junit " + (dir() / "junit.xml").string());
    ASSERT_EQ(r.code, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("2 shards joined; 1/2 cases pass"), std::string::npos) << r.out;

    const json single = comparable("single"), merged = comparable("merged");
    EXPECT_EQ(single, merged) << "single:\n" << single.dump(1) << "\nmerged:\n" << merged.dump(1);
    EXPECT_EQ(single["cases"].size(), 2u);
    EXPECT_EQ(single["cases"][0]["name"], "broken_light");
    EXPECT_TRUE(single["meta"]["run"]["shard"].is_null());
    const json s1 = json::parse(slurp(dir() / "shard1" / "report.json"));
    EXPECT_EQ(s1["meta"]["run"]["shard"], (json{{"index", 1}, {"count", 2}}));
    EXPECT_EQ(s1["cases"].size(), 1u);
    EXPECT_EQ(files("single"), files("merged"));
    EXPECT_TRUE(fs::exists(dir() / "junit.xml"));
    // The pictures are the same bytes (EXR headers carry a time; PNGs do not).
    for (const char* f : {"cases/demo_lambert/native.png", "cases/broken_light/povray.png",
                          "cases/broken_light/heatmap_reference.png"})
        EXPECT_EQ(slurp(dir() / "single" / f), slurp(dir() / "merged" / f)) << f;
}

TEST_F(ShardMerge, BadShardsAndOptionsExitTwoWithAMessage) {
    CliRun r = run(validate("bad", "--shard 3/2"));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--shard: expected K/N"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir() / "bad"));
    r = run(validate("bad", "--jobs -1"));
    EXPECT_EQ(r.code, 2) << r.err;
    // One shard of two is not a run.
    r = run(validate("lone", "--shard 1/2 --case demo_lambert --case broken_light"));
    ASSERT_EQ(r.code, 1) << r.err;
    r = run("report merge " + (dir() / "lone").string() + " --out " +
            (dir() / "lone-merged").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("shard 2/2 is missing (cases demo_lambert)"), std::string::npos) << r.err;
    // The same shard twice overlaps; a shard of another selection is another run.
    r = run("report merge " + (dir() / "lone").string() + " " + (dir() / "lone").string() +
            " --out " + (dir() / "lone-merged").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("overlapping shards"), std::string::npos) << r.err;
    r = run(validate("other2", "--shard 2/2 --case demo_lambert --no-specialize"));
    r = run("report merge " + (dir() / "lone").string() + " " + (dir() / "other2").string() +
            " --out " + (dir() / "lone-merged").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("a different --case selection"), std::string::npos) << r.err;
    r = run("report merge --out " + (dir() / "x").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_FALSE(fs::exists(dir() / "lone-merged"));
}

}  // namespace
