// SPDX-License-Identifier: Apache-2.0
// Long commands as a CI log and a Ctrl-C meet them: one flushed progress line per case when
// stderr is not a terminal, and an interrupted `validate` that reports what it finished.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/shell.h"

namespace fs = std::filesystem;
using specula::testing::slurp;

namespace {

class LongWork : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("specula_long_" +
               std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
               std::to_string(getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    fs::path dir;
};

bool alive(pid_t p) {
    std::ifstream stat("/proc/" + std::to_string(p) + "/stat");
    std::string pid, comm, state;
    return stat >> pid >> comm >> state && state != "Z";
}

TEST_F(LongWork, PipedValidatePrintsALinePerCase) {
    const auto r = specula::testing::run_shell(
        dir,
        std::string(SPECULA_CLI) + " validate --case ambient_only --case blinn_phong --povray " +
            (dir / "no-povray").string() + " --out " + (dir / "out").string(),
        "validate");
    EXPECT_EQ(r.code, 1) << r.err;  // no POV-Ray: each case is an error
    EXPECT_NE(r.err.find("validate: cases 1/2 "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("validate: cases 2/2 "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("ambient_only: error\n"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\r'), std::string::npos) << "no terminal redraws in a log";
}

// The first case's POV-Ray fails at once (the case ends, an error); the second's hangs until
// Ctrl-C. validate then kills it, writes the report of the first case alone, marked
// interrupted, and exits 130.
TEST_F(LongWork, InterruptedValidateReportsTheCasesThatFinished) {
    const fs::path pids = dir / "pids";
    const fs::path fake = dir / "fake-povray";
    std::ofstream(fake) << "#!/bin/sh\n"
                           "[ \"$1\" = --version ] && { echo 'POV-Ray 3.7.0 (fake)'; exit 0; }\n"
                           "[ -e "
                        << (dir / "first").string() << " ] || { touch " << (dir / "first").string()
                        << "; exit 1; }\necho $$ >> " << pids.string() << "\nexec sleep 300\n";
    fs::permissions(fake, fs::perms::owner_all);
    const std::string out = (dir / "out").string(), err = (dir / "stderr").string();
    const pid_t cli = fork();
    if (cli == 0) {
        const int null = open("/dev/null", O_WRONLY);
        const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        dup2(null, 1);
        dup2(e, 2);
        execl(SPECULA_CLI, SPECULA_CLI, "validate", "--case", "ambient_only", "--case",
              "blinn_phong", "--povray", fake.c_str(), "--out", out.c_str(),
              static_cast<char*>(nullptr));
        _exit(127);
    }
    pid_t child = 0;
    for (int i = 0; i < 1200 && !child; ++i) {
        usleep(25000);
        std::ifstream(pids) >> child;
    }
    ASSERT_GT(child, 0) << "the second case's POV-Ray never started: " << slurp(err);
    kill(cli, SIGINT);
    int status = 0;
    waitpid(cli, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 130) << status << slurp(err);
    EXPECT_NE(slurp(err).find("validate interrupted (Interrupt): the report holds the 1 of 2 "
                              "cases that finished"),
              std::string::npos)
        << slurp(err);
    const std::string report = slurp(out + "/report.json");
    EXPECT_NE(report.find("\"interrupted\": true"), std::string::npos) << report;
    EXPECT_NE(report.find("\"name\": \"ambient_only\""), std::string::npos) << report;
    EXPECT_EQ(report.find("\"name\": \"blinn_phong\""), std::string::npos) << report;
    EXPECT_NE(slurp(out + "/report.html").find("interrupted"), std::string::npos);
    bool gone = false;
    for (int i = 0; i < 200 && !gone; ++i) {
        gone = !alive(child);
        if (!gone) usleep(10000);
    }
    EXPECT_TRUE(gone) << "POV-Ray " << child << " outlived the interrupted validate";
    if (!gone) kill(child, SIGKILL);
}

}  // namespace
