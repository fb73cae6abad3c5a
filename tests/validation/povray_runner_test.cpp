// SPDX-License-Identifier: Apache-2.0
// PovrayRunner: failure reporting and confinement with fake binaries (shell scripts written
// here), and real renders of tiny scenes when povray is installed.
#include "validation/povray_runner.h"

#include <sys/stat.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "imaging/image_io.h"
#include "support/shell.h"
#include "support/temp_dir.h"

namespace specula {
namespace {

namespace fs = std::filesystem;
using test_util::TempDir;

using testing::slurp;

// Writes an executable /bin/sh script; `body` runs after a --version answer.
std::string fake_povray(const TempDir& tmp, const std::string& name, const std::string& body) {
    const std::string path = tmp.file(name);
    std::ofstream(path) << "#!/bin/sh\n"
                           "if [ \"$1\" = --version ]; then echo 'POV-Ray 9.9.fake'; exit 0; fi\n"
                        << body << "\n";
    fs::permissions(path, fs::perms::owner_all);
    return path;
}

PovrayRunner fake_runner(const std::string& binary, double timeout_s = 10) {
    PovrayOptions opts;
    opts.binary = binary;
    opts.timeout_s = timeout_s;
    return PovrayRunner(opts);
}

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

TEST(PovrayRunner, MissingBinaryIsReportedNotThrown) {
    TempDir tmp("pov-missing");
    for (const std::string bin : {"/nonexistent/bin/povray", "specula-no-such-povray-binary"}) {
        const PovrayRunner runner = fake_runner(bin);
        EXPECT_EQ(runner.binary(), "");
        EXPECT_EQ(runner.version(), "");
        const PovrayResult r = runner.render("#version 3.7;", 2, 2, tmp.file("work"));
        EXPECT_FALSE(r.ok);
        EXPECT_TRUE(contains(r.error, "not found")) << r.error;
        EXPECT_TRUE(contains(r.error, bin)) << r.error;
    }
}

TEST(PovrayRunner, TimeoutKillsTheProcessGroupQuickly) {
    TempDir tmp("pov-timeout");
    // The script's own child must die too: it is in the same process group.
    const std::string bin =
        fake_povray(tmp, "slow.sh", "sleep 30 &\necho $! > sleeper.pid\nwait\n");
    const PovrayRunner runner = fake_runner(bin, 0.5);
    const auto t0 = std::chrono::steady_clock::now();
    const PovrayResult r = runner.render("", 2, 2, tmp.file("work"));
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(contains(r.error, "timed out after 0.5 s")) << r.error;
    EXPECT_LT(elapsed, 5.0);
    EXPECT_GE(r.wall_s, 0.5);
    const std::string pid = slurp(tmp.path() / "work" / "sleeper.pid");
    ASSERT_FALSE(pid.empty());
    // Gone, or a zombie waiting for its new parent to reap it; never still sleeping.
    for (int i = 0; i < 100; ++i) {
        const std::string stat = slurp("/proc/" + pid.substr(0, pid.find('\n')) + "/stat");
        if (stat.empty() || contains(stat, ") Z ")) break;
        ASSERT_LT(i, 99) << "sleeper still alive: " << stat;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_TRUE(contains(slurp(tmp.path() / "work" / "povray.cmd"), "timed out"));
}

TEST(PovrayRunner, NonzeroExitReportsCodeCommandAndLog) {
    TempDir tmp("pov-exit");
    const std::string bin = fake_povray(
        tmp, "fail.sh", "echo line one\necho 'Parse Error: something broke' >&2\nexit 3");
    PovrayOptions opts;
    opts.binary = bin;
    opts.threads = 1;
    opts.extra_args = {"+A0.3", "-J"};
    const PovrayResult r = PovrayRunner(opts).render("x", 4, 3, tmp.file("work"));
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_TRUE(contains(r.error, "exit code 3")) << r.error;
    EXPECT_TRUE(contains(r.error, "Parse Error: something broke")) << r.error;
    EXPECT_TRUE(contains(r.error, r.command_line)) << r.error;
    EXPECT_EQ(r.command_line, bin + " +Iscene.pov +Orender.exr +FE +W4 +H3 -D +WT1 +A0.3 -J");
    EXPECT_EQ(r.version, "POV-Ray 9.9.fake");
    const std::string cmd = slurp(tmp.path() / "work" / "povray.cmd");
    EXPECT_TRUE(contains(cmd, r.command_line)) << cmd;
    EXPECT_TRUE(contains(cmd, "exit code 3")) << cmd;
    EXPECT_TRUE(contains(cmd, "POV-Ray 9.9.fake")) << cmd;
}

TEST(PovrayRunner, SignalIsReported) {
    TempDir tmp("pov-signal");
    const std::string bin = fake_povray(tmp, "crash.sh", "kill -SEGV $$");
    const PovrayResult r = fake_runner(bin).render("x", 2, 2, tmp.file("work"));
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.exit_code, -1);
    EXPECT_TRUE(contains(r.error, "signal 11")) << r.error;
}

TEST(PovrayRunner, ChildIsConfinedToWorkdirWithMinimalEnvironment) {
    TempDir tmp("pov-env");
    setenv("SPECULA_TEST_LEAK", "1", 1);
    const std::string bin = fake_povray(tmp, "env.sh", "pwd\nenv | sort\ncat scene.pov");
    const std::string work = tmp.file("work dir");  // a space, to exercise quoting
    const PovrayResult r = fake_runner(bin).render("// the scene\n", 2, 2, work);
    unsetenv("SPECULA_TEST_LEAK");
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(contains(r.error, "wrote no render.exr")) << r.error;
    const std::string log = slurp(r.log_path);
    EXPECT_EQ(r.log_path, work + "/povray.log");
    EXPECT_TRUE(contains(log, work + "\n")) << log;  // cwd
    EXPECT_TRUE(contains(log, "HOME=" + work + "\n")) << log;
    EXPECT_TRUE(contains(log, "LANG=C\n")) << log;
    EXPECT_TRUE(contains(log, "// the scene")) << log;
    EXPECT_FALSE(contains(log, "SPECULA_TEST_LEAK")) << log;
    const std::string conf = slurp(fs::path(work) / ".povray" / "3.7" / "povray.conf");
    EXPECT_TRUE(contains(conf, "[File I/O Security]\nrestricted\n")) << conf;
    EXPECT_TRUE(contains(conf, "read* = /usr/share/povray-3.7\n")) << conf;
    EXPECT_TRUE(contains(conf, "read+write* = \"" + work + "\"\n")) << conf;
}

TEST(PovrayRunner, ReadsTheImageAndTraceTime) {
    TempDir tmp("pov-fake-ok");
    Image img(3, 2);
    for (std::size_t i = 0; i < img.rgb.size(); ++i)
        img.rgb[i] = 0.125f * float(i);
    write_exr(tmp.file("canned.exr"), img, ExrPixel::Half);
    const std::string bin =
        fake_povray(tmp, "ok.sh",
                    "cp '" + tmp.file("canned.exr") +
                        "' render.exr\n"
                        "printf 'Rendered 3 of 6 pixels\\rRendered 6 of 6 pixels\\r\\n'\n"
                        "echo '  Trace Time:       0 hours  0 minutes  1 seconds (1.250 seconds)'");
    PovrayRunner runner = fake_runner(bin);
    const std::string work = tmp.file("work");
    fs::create_directories(work);
    std::ofstream(work + "/povray.log") << "stale";
    PovrayResult r = runner.render("x", 3, 2, work);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_DOUBLE_EQ(r.trace_s, 1.25);
    EXPECT_EQ(r.image.rgb, img.rgb);
    EXPECT_EQ(r.image_path, work + "/render.exr");
    EXPECT_FALSE(contains(slurp(r.log_path), "stale"));

    // Same binary, wrong size requested: the mismatch is an error, not a silent pass.
    r = runner.render("x", 4, 2, work);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(contains(r.error, "expected 4x2")) << r.error;
    EXPECT_TRUE(r.image.empty());
}

TEST(PovrayRunner, StaleImageIsNotReused) {
    TempDir tmp("pov-stale");
    const std::string work = tmp.file("work");
    fs::create_directories(work);
    write_exr(work + "/render.exr", Image(2, 2));
    const std::string bin = fake_povray(tmp, "noop.sh", "exit 0");
    const PovrayResult r = fake_runner(bin).render("x", 2, 2, work);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(contains(r.error, "wrote no render.exr")) << r.error;
}

// Real POV-Ray from here on.
const PovrayRunner& real() {
    static const PovrayRunner runner = [] {
        PovrayOptions opts;
        opts.timeout_s = 60;
        opts.threads = 1;
        return PovrayRunner(opts);
    }();
    return runner;
}

TEST(PovrayRunnerReal, BackgroundGivesExactHalfValues) {
    if (real().binary().empty()) GTEST_SKIP() << "povray not installed";
    TempDir tmp("pov-real");
    const PovrayResult r = real().render(
        "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\nbackground { rgb <0.25, 0.5, 1> }\n",
        4, 3, tmp.file("work"));
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.version.rfind("POV-Ray 3.7", 0), 0u) << r.version;
    EXPECT_GE(r.trace_s, 0.0);
    EXPECT_GT(r.wall_s, 0.0);
    ASSERT_EQ(r.image.width, 4);
    ASSERT_EQ(r.image.height, 3);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x)
            EXPECT_EQ(r.image.at(x, y), glm::vec3(0.25f, 0.5f, 1.0f));
    // The user conf we wrote replaced Debian's "cannot open the user configuration" warning.
    EXPECT_FALSE(contains(slurp(r.log_path), "cannot open the user configuration"));
}

TEST(PovrayRunnerReal, ParseErrorIsReportedWithLogLines) {
    if (real().binary().empty()) GTEST_SKIP() << "povray not installed";
    TempDir tmp("pov-real-bad");
    const PovrayResult r = real().render("#version 3.7;\nsphere { <0,0,0> 1 pigment { rgb 1 }\n", 4,
                                         3, tmp.file("work"));
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.exit_code, 0);
    EXPECT_TRUE(contains(r.error, "exit code " + std::to_string(r.exit_code))) << r.error;
    EXPECT_TRUE(contains(r.error, "Parse Error")) << r.error;
    EXPECT_TRUE(contains(r.error, "+Iscene.pov")) << r.error;
}

}  // namespace
}  // namespace specula
