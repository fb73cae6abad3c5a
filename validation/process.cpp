// SPDX-License-Identifier: Apache-2.0
// fork + execve process runner with a process-group timeout (see process.h).
#include "validation/process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <thread>

#include "imaging/interrupt.h"

namespace specula::detail {

namespace {

using Clock = std::chrono::steady_clock;

// Grace period between SIGTERM and SIGKILL: POV-Ray exits promptly on SIGTERM, and a child
// that ignores it must not stretch the timeout much.
constexpr double kTermGraceS = 1.0;

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// True once `pid` has terminated; it is left a zombie (WNOWAIT) so that its pid, which is
// also the group id, cannot be reused before we have signalled the group.
bool has_exited(pid_t pid) {
    siginfo_t info{};
    while (waitid(P_PID, id_t(pid), &info, WEXITED | WNOHANG | WNOWAIT) < 0) {
        if (errno != EINTR) return true;  // not our child any more: treat as gone
    }
    return info.si_pid != 0;
}

// Polls until `pid` exits or `deadline_s` (since t0) passes; returns whether it exited.
bool wait_until(pid_t pid, Clock::time_point t0, double deadline_s) {
    auto nap = std::chrono::microseconds(500);
    while (!has_exited(pid)) {
        if (deadline_s > 0 && seconds_since(t0) >= deadline_s) return false;
        std::this_thread::sleep_for(nap);
        nap = std::min(nap * 2, std::chrono::microseconds(20000));
    }
    return true;
}

[[noreturn]] void child_fail(int fd, int err) {
    // Only async-signal-safe calls between fork and exec.
    ssize_t ignored = write(fd, &err, sizeof err);
    (void)ignored;
    _exit(127);
}

}  // namespace

ProcessResult run_process(const ProcessSpec& spec) {
    ProcessResult res;
    // Everything the child needs is prepared before fork: after it only async-signal-safe
    // calls are allowed (other threads may hold allocator locks).
    std::vector<char*> argv{const_cast<char*>(spec.binary.c_str())};
    for (const auto& a : spec.args)
        argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::vector<char*> envp;
    for (const auto& e : spec.env)
        envp.push_back(const_cast<char*>(e.c_str()));
    envp.push_back(nullptr);
    const char* cwd = spec.cwd.empty() ? nullptr : spec.cwd.c_str();

    const int out = open(spec.output.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (out < 0) {
        res.start_error = "cannot open output file " + spec.output + ": " + std::strerror(errno);
        return res;
    }
    const int devnull = open("/dev/null", O_RDONLY | O_CLOEXEC);
    int errpipe[2];
    if (devnull < 0 || pipe2(errpipe, O_CLOEXEC) < 0) {
        res.start_error = std::string("cannot set up the child process: ") + std::strerror(errno);
        close(out);
        if (devnull >= 0) close(devnull);
        return res;
    }

    const auto t0 = Clock::now();
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid == 0) {
        setpgid(0, 0);
        // Dies with us even when we are killed by SIGKILL, where no handler can stop it (the
        // signal comes when the forking thread ends, and that thread waits for the child).
        // A parent that died before the prctl is caught by the getppid check.
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() != parent) _exit(127);
        sigset_t none;
        sigemptyset(&none);
        sigprocmask(SIG_SETMASK, &none, nullptr);
        struct sigaction dfl {};
        dfl.sa_handler = SIG_DFL;
        for (int s = 1; s < NSIG; ++s)
            sigaction(s, &dfl, nullptr);  // fails harmlessly for some
        if (cwd && chdir(cwd) < 0) child_fail(errpipe[1], errno);
        if (dup2(devnull, 0) < 0 || dup2(out, 1) < 0 || dup2(out, 2) < 0)
            child_fail(errpipe[1], errno);
        execve(argv[0], argv.data(), envp.data());
        child_fail(errpipe[1], errno);
    }
    close(out);
    close(devnull);
    close(errpipe[1]);
    if (pid < 0) {
        res.start_error = std::string("fork failed: ") + std::strerror(errno);
        close(errpipe[0]);
        return res;
    }
    setpgid(pid, pid);  // also in the parent, so the group exists before we might signal it
    // SIGTERM or SIGINT of this process kills the group (interrupt.h), grandchildren included.
    const int group_slot = remember_group(pid);
    // An interrupt deferred before the group was known (validate ending early): no new work.
    if (interrupted()) kill(-pid, SIGKILL);

    int child_errno = 0;
    ssize_t n;
    while ((n = read(errpipe[0], &child_errno, sizeof child_errno)) < 0 && errno == EINTR) {
    }
    close(errpipe[0]);
    if (n == ssize_t(sizeof child_errno)) {
        int status;
        while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
        forget_group(group_slot);
        res.start_error = "cannot execute " + spec.binary +
                          (cwd ? " in " + spec.cwd : std::string()) + ": " +
                          std::strerror(child_errno);
        return res;
    }
    res.started = true;

    if (!wait_until(pid, t0, spec.timeout_s)) {
        res.timed_out = true;
        kill(-pid, SIGTERM);
        if (!wait_until(pid, Clock::now(), kTermGraceS)) {
            kill(-pid, SIGKILL);
            wait_until(pid, Clock::now(), 0);
        }
    }
    res.wall_s = seconds_since(t0);
    kill(-pid, SIGKILL);  // leftovers in the group; the zombie leader keeps the id reserved
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    forget_group(group_slot);
    if (WIFEXITED(status)) res.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) res.signal = WTERMSIG(status);
    return res;
}

std::string shell_quote(const std::string& s) {
    const bool safe = !s.empty() && s.find_first_not_of(
                                        "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_+-=./:,@%") == std::string::npos;
    if (safe) return s;
    std::string q = "'";
    for (char c : s)
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::string find_executable(const std::string& name) {
    auto usable = [](const std::string& p) {
        struct stat st {};
        return stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(p.c_str(), X_OK) == 0;
    };
    if (name.empty()) return "";
    if (name.find('/') != std::string::npos) return usable(name) ? name : "";
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "/usr/local/bin:/usr/bin:/bin");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + name;
        if (usable(candidate)) return candidate;
    }
    return "";
}

}  // namespace specula::detail
