// SPDX-License-Identifier: Apache-2.0
// POV-Ray failing in every way we know: missing, crashing, printing garbage,
// hanging past its timeout, writing garbage or a truncated EXR. Each makes its case `error`
// with the reason in the report, and the other case of the suite still runs and passes. A
// fake POV-Ray misbehaves in the folder of one case (broken_light) and runs the real one
// elsewhere.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

struct Fault {
    const char* name;
    const char* script;  // shell lines run instead of POV-Ray in broken_light's folder
    const char* reason;  // what the case's message must say
};

const Fault kFaults[] = {
    {"crash", "kill -SEGV $$", "POV-Ray failed: killed by signal 11"},
    {"garbage_output", "head -c 4000 /dev/urandom; echo; exit 0",
     "POV-Ray exited with code 0 but wrote no render.exr"},
    {"garbage_image", "head -c 4000 /dev/urandom > \"$out\"; exit 0",
     "Cannot read POV-Ray's output"},
    {"hang", "exec sleep 300", "POV-Ray failed: timed out after 10 s"},
    // The real image cut to half its bytes, and to all but its last 10.
    {"truncated_exr",
     "\"$real\" \"$@\" || exit; head -c $(($(wc -c < \"$out\") / 2)) \"$out\" > t; mv t \"$out\"; "
     "exit 0",
     "Cannot read POV-Ray's output"},
    {"exr_short_by_10_bytes",
     "\"$real\" \"$@\" || exit; head -c $(($(wc -c < \"$out\") - 10)) \"$out\" > t; mv t \"$out\"; "
     "exit 0",
     "Cannot read POV-Ray's output"},
    {"failure", "echo 'Parse Error: made up'; exit 1", "POV-Ray failed: exit code 1"},
};

std::string real_povray() {
    if (const char* b = std::getenv("SPECULA_POVRAY"); b && *b) return b;
    FILE* p = popen("command -v povray", "r");
    char buf[4096] = {};
    const bool found = p && std::fgets(buf, sizeof buf, p);
    if (p) pclose(p);
    std::string s = found ? buf : "";
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r'))
        s.pop_back();
    return s;
}

class PovrayFaults : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = fs::temp_directory_path() / ("specula_povray_faults_" + std::to_string(getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    // `specula validate` of the two-case report suite; the report's cases by name.
    nlohmann::json validate(const std::string& povray, const std::string& out,
                            const std::string& extra = "") {
        const std::string cmd = std::string(SPECULA_CLI) + " validate --suite " +
                                SPECULA_REPORT_SUITE + " --povray " + povray + " --out " +
                                (dir / out).string() + " " + extra + " > " +
                                (dir / (out + ".log")).string() + " 2>&1";
        const int status = std::system(cmd.c_str());
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1)
            << cmd << ": status " << status << " (expected 1: a case is not a pass)";
        std::ifstream in(dir / out / "report.json");
        nlohmann::json by_name;
        if (!in) {
            ADD_FAILURE() << "no report.json from " << cmd;
            return by_name;
        }
        const nlohmann::json report = nlohmann::json::parse(in);
        for (const auto& c : report["cases"])
            by_name[c["name"].get<std::string>()] = c;
        return by_name;
    }

    static std::string messages(const nlohmann::json& c) {
        std::string all;
        for (const auto& m : c.value("messages", nlohmann::json::array()))
            all += m.get<std::string>() + "\n";
        return all;
    }

    fs::path dir;
};

TEST_F(PovrayFaults, MissingPovrayMakesEveryCaseAnErrorWithTheReason) {
    const nlohmann::json cases = validate((dir / "no-such-povray").string(), "missing");
    ASSERT_EQ(cases.size(), 2u);
    for (const auto& [name, c] : cases.items()) {
        EXPECT_EQ(c["status"], "error") << name;
        EXPECT_NE(messages(c).find("POV-Ray not found: '" + (dir / "no-such-povray").string()),
                  std::string::npos)
            << name << ": " << messages(c);
    }
}

TEST_F(PovrayFaults, EachFaultIsThatCasesErrorAndTheOtherCaseStillPasses) {
    const std::string real = real_povray();
    if (real.empty()) GTEST_SKIP() << "povray not installed";
    for (const Fault& f : kFaults) {
        SCOPED_TRACE(f.name);
        const fs::path fake = dir / (std::string("povray-") + f.name);
        std::ofstream(fake) << "#!/bin/sh\n"
                            << "real='" << real << "'\n"
                            << "out=\nfor a in \"$@\"; do case \"$a\" in +O*) out=${a#+O};; esac; "
                               "done\n"
                            << "case \"$PWD\" in\n  */cases/broken_light/*)\n"
                            << f.script << "\n  ;;\nesac\nexec \"$real\" \"$@\"\n";
        fs::permissions(fake, fs::perms::owner_all);
        const nlohmann::json cases = validate(fake.string(), f.name, "--povray-timeout 10");
        ASSERT_EQ(cases.size(), 2u);
        EXPECT_EQ(cases["broken_light"]["status"], "error");
        EXPECT_NE(messages(cases["broken_light"]).find(f.reason), std::string::npos)
            << messages(cases["broken_light"]);
        EXPECT_EQ(cases["demo_lambert"]["status"], "pass") << messages(cases["demo_lambert"]);
    }
}

}  // namespace
