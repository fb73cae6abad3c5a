// SPDX-License-Identifier: Apache-2.0
// Runs one external program without a shell: own process group, explicit environment,
// output to a file, and a wall-clock timeout that kills the whole group. Internal to
// validation/ and benchmark/.
#pragma once

#include <string>
#include <vector>

namespace specula::detail {

struct ProcessSpec {
    std::string binary;             // path passed to execve
    std::vector<std::string> args;  // argv[1..]; argv[0] is `binary`
    std::vector<std::string> env;   // complete environment, "NAME=value"
    std::string cwd;                // working directory of the child; "" keeps ours
    std::string output;             // file receiving stdout and stderr (truncated first)
    double timeout_s = 0;           // <= 0: no timeout
};

struct ProcessResult {
    bool started = false;
    std::string start_error;  // why it could not be started, when !started
    bool timed_out = false;
    int exit_code = -1;  // exit status when it exited normally, else -1
    int signal = 0;      // terminating signal, else 0
    double wall_s = 0;
};

/// Never throws for problems of the child; they are reported in the result.
ProcessResult run_process(const ProcessSpec& spec);

/// `s` quoted for a POSIX shell when it needs it (for logs and error messages only).
std::string shell_quote(const std::string& s);

/// `name` itself when it contains '/', else the first match on $PATH; "" unless the result is
/// an executable regular file.
std::string find_executable(const std::string& name);

}  // namespace specula::detail
