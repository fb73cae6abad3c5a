// SPDX-License-Identifier: Apache-2.0
// Clean-up on interruption (see interrupt.h).
#include "imaging/interrupt.h"

#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cstring>

namespace specula::detail {

namespace {

// A handful of writes and children are in flight at once (one image, one POV-Ray per
// worker); 64 slots each is far beyond that.
constexpr int kSlots = 64;
// A temporary file's path, copied in full: the handler cannot follow a std::string.
constexpr std::size_t kPathMax = 4096;

// Every member has an initialiser, so the tables are constant-initialised in .bss: no
// constructor runs at load and their 256 KiB are not touched until used (start-up cost).
struct TempSlot {
    std::atomic<bool> used{false};
    std::atomic<bool> ready{false};  // path written and terminated
    char path[kPathMax]{};
};
constinit TempSlot g_temps[kSlots];
constinit std::atomic<pid_t> g_groups[kSlots]{};

// How long the children have to clean up after the signal is passed on, before the groups are
// killed: a child that is itself `specula` (bench renders its references so) removes its own
// temporary files in microseconds.
constexpr long kGraceMs = 500;

// Lock-free atomics, which a handler may touch.
constinit std::atomic<bool> g_defer{false};
constinit std::atomic<int> g_interrupted{0};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<bool>::is_always_lock_free);

// The signal first, so that each child can remove its own temporary files, then SIGKILL for
// whatever in the group ignores it. The leaders are reaped here: the process is ending.
void pass_on_and_wait(int sig) {
    bool any = false;
    for (auto& g : g_groups)
        if (const pid_t p = g.load(); p > 0) any = kill(-p, sig) == 0 || any;
    for (long waited = 0; any && waited < kGraceMs; waited += 10) {
        bool running = false;
        for (auto& g : g_groups)
            if (const pid_t p = g.load(); p > 0) {
                int status = 0;
                const pid_t r = waitpid(p, &status, WNOHANG);
                running = running || r == 0;
            }
        if (!running) break;
        const struct timespec step { 0, 10'000'000 };
        nanosleep(&step, nullptr);
    }
}

void kill_groups() {
    for (auto& g : g_groups)
        if (const pid_t p = g.load(); p > 0) kill(-p, SIGKILL);
}

void on_interrupt(int sig) {
    if (g_defer.load() && g_interrupted.load() == 0) {
        // The children's work is lost anyway; the command finishes what it has and asks
        // again for nothing (a second signal ends it below).
        g_interrupted.store(sig);
        kill_groups();
        return;
    }
    for (TempSlot& t : g_temps)
        if (t.ready.load()) unlink(t.path);
    pass_on_and_wait(sig);
    kill_groups();
    signal(sig, SIG_DFL);
    raise(sig);
}

}  // namespace

void install_interrupt_cleanup() {
    struct sigaction sa {};
    sa.sa_handler = on_interrupt;
    sigemptyset(&sa.sa_mask);
    for (int s : {SIGTERM, SIGINT, SIGHUP})
        sigaddset(&sa.sa_mask, s);  // one handler at a time
    for (int s : {SIGTERM, SIGINT, SIGHUP})
        sigaction(s, &sa, nullptr);
    signal(SIGXFSZ, SIG_IGN);
}

void defer_interrupts() {
    g_defer.store(true);
}

int interrupted() {
    return g_interrupted.load();
}

int remember_temp(const std::string& path) {
    if (path.size() >= kPathMax) return -1;
    for (int i = 0; i < kSlots; ++i) {
        bool expected = false;
        if (g_temps[i].used.compare_exchange_strong(expected, true)) {
            std::memcpy(g_temps[i].path, path.c_str(), path.size() + 1);
            g_temps[i].ready.store(true);
            return i;
        }
    }
    return -1;
}

void forget_temp(int slot) {
    if (slot < 0 || slot >= kSlots) return;
    g_temps[slot].ready.store(false);
    g_temps[slot].used.store(false);
}

int remember_group(pid_t pgid) {
    for (int i = 0; i < kSlots; ++i) {
        pid_t expected = 0;
        if (g_groups[i].compare_exchange_strong(expected, pgid)) return i;
    }
    return -1;
}

void forget_group(int slot) {
    if (slot >= 0 && slot < kSlots) g_groups[slot].store(0);
}

}  // namespace specula::detail
