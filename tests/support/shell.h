// SPDX-License-Identifier: Apache-2.0
// What the end-to-end tests that run the real `specula` program share: a file read whole, a
// shell-quoted argument, and a command run with its output kept in files named by the test.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace specula::testing {

/// The whole file; "" when it cannot be read (the test's own expectations then fail).
inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// `s` as one POSIX shell word.
inline std::string quote(const std::string& s) {
    std::string out = "'";
    for (char c : s)
        out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

struct CmdRun {
    int code = -1;  // exit status; -1 when killed by a signal
    std::string out, err;
};

/// Runs `cmd` through the shell; its stdout and stderr stay in `dir`/`tag`.stdout/.stderr,
/// for reading after a failure.
inline CmdRun run_shell(const std::filesystem::path& dir, const std::string& cmd,
                        const std::string& tag) {
    const std::filesystem::path o = dir / (tag + ".stdout"), e = dir / (tag + ".stderr");
    const int status = std::system((cmd + " > " + quote(o) + " 2> " + quote(e)).c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(o), slurp(e)};
}

}  // namespace specula::testing
