// SPDX-License-Identifier: Apache-2.0
// An interrupted write leaves nothing behind: SIGTERM, SIGINT and SIGHUP remove the
// temporary file of a write in flight, and a write past the file-size limit fails with a
// message (SIGXFSZ ignored) instead of killing the process beside its partial file. Each case
// runs in a forked child, so the handlers and limits stay out of the test process.
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "imaging/atomic_file.h"
#include "imaging/error.h"
#include "imaging/image_io.h"
#include "imaging/interrupt.h"

namespace fs = std::filesystem;

namespace specula {
namespace {

fs::path fresh_dir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("specula_interrupt_" + name);
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

// Runs `body` in a child; returns its wait status.
template <class F>
int in_child(F body) {
    const pid_t pid = fork();
    if (pid == 0) {
        body();
        _exit(0);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    return status;
}

TEST(Interrupt, SignalRemovesTheTemporaryFileOfAWriteInFlight) {
    for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
        const fs::path d = fresh_dir("sig" + std::to_string(sig));
        const std::string out = (d / "image.exr").string();
        const int status = in_child([&] {
            detail::install_interrupt_cleanup();
            const std::string tmp = detail::temp_sibling(out);
            std::ofstream(tmp) << "half an image";
            raise(sig);  // as if killed here, mid-write
            _exit(7);    // not reached: the handler ends the process by the same signal
        });
        EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << status;
        EXPECT_TRUE(fs::is_empty(d)) << "left behind: " << fs::directory_iterator(d)->path();
    }
}

// An interrupted command passes the signal on to its children's groups before it kills them,
// so a child that is itself a command (bench's reference renders) removes its own temporary
// file; a child that ignores the signal is killed all the same.
TEST(Interrupt, ChildrenCleanUpBeforeTheirGroupIsKilled) {
    for (bool ignores : {false, true}) {
        const fs::path d = fresh_dir(std::string("children") + (ignores ? "_deaf" : ""));
        const std::string out = (d / "reference.exr").string();
        const fs::path pid_file = d / "child.pid";
        const int status = in_child([&] {
            detail::install_interrupt_cleanup();
            int ready[2];
            if (pipe(ready) != 0) _exit(5);
            const pid_t child = fork();
            if (child == 0) {
                setpgid(0, 0);
                detail::install_interrupt_cleanup();
                if (ignores) signal(SIGTERM, SIG_IGN);
                const std::string tmp = detail::temp_sibling(out);
                std::ofstream(tmp) << "half an image";
                std::ofstream(pid_file) << getpid();
                if (write(ready[1], "x", 1) != 1) _exit(6);
                for (;;)
                    pause();
            }
            setpgid(child, child);
            detail::remember_group(child);
            char c = 0;
            if (read(ready[0], &c, 1) != 1) _exit(6);
            raise(SIGTERM);
            _exit(7);
        });
        EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
        pid_t child = 0;
        std::ifstream(pid_file) >> child;
        ASSERT_GT(child, 0);
        // The child is gone (a zombie reparented and reaped, or no process at all).
        bool gone = false;
        for (int i = 0; i < 200 && !gone; ++i) {
            std::ifstream stat("/proc/" + std::to_string(child) + "/stat");
            std::string pid, comm, state;
            gone = !(stat >> pid >> comm >> state) || state == "Z";
            if (!gone) usleep(10000);
        }
        EXPECT_TRUE(gone) << "the child outlived its parent";
        fs::remove(pid_file);
        // A child deaf to the signal is killed before it can clean up.
        if (!ignores) {
            EXPECT_TRUE(fs::is_empty(d)) << "left behind: " << fs::directory_iterator(d)->path();
        }
        fs::remove_all(d);
    }
}

TEST(Interrupt, FileSizeLimitIsAnErrorNotAKill) {
    const fs::path d = fresh_dir("fsize");
    const std::string out = (d / "image.exr").string();
    const int status = in_child([&] {
        detail::install_interrupt_cleanup();
        rlimit lim{4096, 4096};
        setrlimit(RLIMIT_FSIZE, &lim);
        Image img(256, 256);
        for (std::size_t i = 0; i < img.rgb.size(); ++i)
            img.rgb[i] = float(i % 977) / 977.0f;  // incompressible enough to pass 4 KiB
        try {
            write_exr(out, img, ExrPixel::Float);
        } catch (const InputError&) {
            _exit(3);
        }
        _exit(0);
    });
    EXPECT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 3);
    EXPECT_TRUE(fs::is_empty(d));
}

TEST(Interrupt, OutputTargetWritesThroughSymlinksAndRefusesDevices) {
    const fs::path d = fresh_dir("target");
    fs::create_directories(d / "real");
    fs::create_symlink(d / "real" / "a.exr", d / "link.exr");
    EXPECT_EQ(detail::output_target((d / "link.exr").string()), (d / "real" / "a.exr").string());
    detail::write_text_atomic((d / "link.exr").string(), "x");
    EXPECT_TRUE(fs::is_symlink(d / "link.exr"));
    EXPECT_TRUE(fs::is_regular_file(d / "real" / "a.exr"));
    EXPECT_NE(detail::unwritable_reason("/dev/null").find("not a regular file"), std::string::npos);
    ASSERT_EQ(mkfifo((d / "fifo.exr").c_str(), 0600), 0);
    EXPECT_NE(detail::unwritable_reason((d / "fifo.exr").string()).find("not a regular file"),
              std::string::npos);
    // A read-only output is not replaced behind its owner's back.
    std::ofstream(d / "kept.exr") << "kept";
    fs::permissions(d / "kept.exr", fs::perms::owner_read | fs::perms::group_read);
    EXPECT_NE(detail::unwritable_reason((d / "kept.exr").string()).find("it is read-only"),
              std::string::npos);
    EXPECT_THROW(detail::write_text_atomic((d / "kept.exr").string(), "new"), InputError);
    std::ifstream kept(d / "kept.exr");
    std::string text;
    kept >> text;
    EXPECT_EQ(text, "kept");
    fs::create_symlink(d / "loop", d / "loop");
    EXPECT_THROW(detail::output_target((d / "loop").string()), InputError);
    fs::remove_all(d);
}

}  // namespace
}  // namespace specula
