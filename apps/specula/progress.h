// SPDX-License-Identifier: Apache-2.0
// Progress on stderr. On a terminal: one self-overwriting line, throttled. Elsewhere (CI logs,
// pipes), for work counted in cases or scenes: one flushed line each time the count moves,
// so a log shows what finished and when; for work counted in tiles, nothing.
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace specula {

class Progress {
  public:
    enum class Piped { Silent, Lines };

    explicit Progress(std::string label, Piped piped = Piped::Silent)
        : m_label(std::move(label)),
          m_tty(isatty(fileno(stderr)) != 0),
          m_on(m_tty || piped == Piped::Lines),
          m_t0(std::chrono::steady_clock::now()) {}
    ~Progress() { finish(); }

    bool enabled() const { return m_on; }

    /// Thread-safe; redraws at most ten times a second, and always at the end.
    void update(int done, int total, const std::string& what = "") {
        if (!m_on) return;
        std::lock_guard<std::mutex> lock(m_mutex);
        const auto now = std::chrono::steady_clock::now();
        if (!m_tty) {
            if (done == m_last_done) return;
            m_last_done = done;
            std::fprintf(stderr, "%s %d/%d  %.1fs  %s\n", m_label.c_str(), done, total,
                         std::chrono::duration<double>(now - m_t0).count(), what.c_str());
            std::fflush(stderr);
            return;
        }
        if (done < total && now - m_last < std::chrono::milliseconds(100)) return;
        m_last = now;
        const double s = std::chrono::duration<double>(now - m_t0).count();
        std::fprintf(stderr, "\r\033[K%s %d/%d  %.1fs  %s", m_label.c_str(), done, total, s,
                     what.c_str());
        std::fflush(stderr);
        m_drawn = true;
    }

    void finish() {
        if (!m_tty || !m_drawn) return;
        std::lock_guard<std::mutex> lock(m_mutex);
        std::fprintf(stderr, "\r\033[K");
        std::fflush(stderr);
        m_drawn = false;
    }

  private:
    std::string m_label;
    bool m_tty, m_on;
    int m_last_done = -1;  // piped: the count last printed
    bool m_drawn = false;
    std::chrono::steady_clock::time_point m_t0, m_last{};
    std::mutex m_mutex;
};

}  // namespace specula
