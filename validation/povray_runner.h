// SPDX-License-Identifier: Apache-2.0
// POV-Ray as a component: finds the binary, records its version, renders one scene in a
// confined work directory with a timeout, and reports failures with command, status and log.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "imaging/image.h"

namespace specula {

struct PovrayOptions {
    /// Empty: $SPECULA_POVRAY if set and non-empty, else "povray" found on PATH. A value
    /// without '/' is looked up on PATH.
    std::string binary;
    /// Wall-clock limit for one render (and for `povray --version`, capped at 10 s).
    double timeout_s = 300;
    /// 0: POV-Ray's default (all cores); else +WTn.
    int threads = 0;
    /// Appended after the standard arguments, e.g. AA flags. Default none: AA off, one ray
    /// through each pixel centre.
    std::vector<std::string> extra_args;
};

struct PovrayResult {
    bool ok = false;
    /// When !ok, one paragraph: what failed, the exit code or signal, the command line and
    /// the last lines of the log.
    std::string error;
    int exit_code = -1;        // -1 unless the process exited normally
    double wall_s = 0;         // wall time of the process
    double trace_s = -1;       // the log's "Trace Time: ... (x.xxx seconds)"; -1 when absent
    std::string command_line;  // as run (in workdir), shell-quoted
    std::string version;       // see PovrayRunner::version()
    std::string image_path, log_path;  // absolute, inside workdir
    Image image;                       // render.exr read back, when ok
};

/// Thread-safe: render() may run concurrently with different work directories.
class PovrayRunner {
  public:
    explicit PovrayRunner(PovrayOptions opts = {});

    /// Resolved binary path, or "" when not found.
    const std::string& binary() const;

    /// First line of `povray --version` output that starts with "POV-Ray"; computed once.
    /// "" when POV-Ray is missing or unusable.
    const std::string& version() const;

    /// Writes `pov_text` as workdir/scene.pov (workdir is created) and runs, with the child's
    /// cwd = workdir, HOME = workdir, and only PATH, HOME and LANG=C in its environment:
    ///   povray +Iscene.pov +Orender.exr +FE +W<width> +H<height> -D [+WTn] extra_args
    /// stdout and stderr go to workdir/povray.log; workdir/povray.cmd records the command line,
    /// exit status and version; workdir/.povray/3.7/povray.conf restricts file I/O to
    /// /usr/share/povray-3.7 (read) and workdir (read+write) on builds that enforce it
    /// (Debian's 3.7.0.10 does not; docs/povray-semantics.md 13.3). Stale outputs are removed
    /// first. Never throws for POV-Ray or file-system problems (missing binary, exit status,
    /// signal, timeout, missing or unreadable output): returns ok=false with `error`.
    /// Throws std::invalid_argument if width or height < 1 or workdir is empty.
    PovrayResult render(const std::string& pov_text, int width, int height,
                        const std::string& workdir) const;

  private:
    struct VersionCache;
    PovrayOptions opts_;
    std::string binary_;
    std::string not_found_;  // why binary_ is empty
    std::shared_ptr<VersionCache> version_;
};

}  // namespace specula
