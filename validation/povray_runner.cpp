// SPDX-License-Identifier: Apache-2.0
// PovrayRunner: binary lookup, version probe, confined render and failure reports.
#include "validation/povray_runner.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "imaging/image_io.h"
#include "validation/process.h"

namespace fs = std::filesystem;

namespace specula {

struct PovrayRunner::VersionCache {
    std::once_flag once;
    std::string value;
};

namespace {

constexpr const char* kScene = "scene.pov";
constexpr const char* kImage = "render.exr";
constexpr const char* kLog = "povray.log";
constexpr const char* kCmd = "povray.cmd";
constexpr int kLogTailLines = 10;
constexpr double kVersionTimeoutS = 10;

std::string format_seconds(double s) {
    std::ostringstream os;
    os << s;
    return os.str();
}

std::string read_file(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream os;
    os << in.rdbuf();
    return os.str();
}

// Lines of a POV-Ray log as a terminal would show them: progress updates are separated by
// '\r', so only the text after the last '\r' of a line survives.
std::vector<std::string> log_lines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        while (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (auto cr = line.rfind('\r'); cr != std::string::npos) line.erase(0, cr + 1);
        lines.push_back(line);
    }
    return lines;
}

std::string log_tail(const std::string& text) {
    std::vector<std::string> lines = log_lines(text);
    lines.erase(std::remove_if(lines.begin(), lines.end(),
                               [](const std::string& l) {
                                   return l.find_first_not_of(" \t") == std::string::npos;
                               }),
                lines.end());
    const std::size_t first = lines.size() > kLogTailLines ? lines.size() - kLogTailLines : 0;
    std::string out;
    for (std::size_t i = first; i < lines.size(); ++i)
        out += "\n    " + lines[i];
    return out;
}

// "  Trace Time:       0 hours  0 minutes  0 seconds (0.012 seconds)" -> 0.012.
double parse_trace_seconds(const std::string& text) {
    for (const std::string& line : log_lines(text)) {
        const auto key = line.find("Trace Time:");
        if (key == std::string::npos) continue;
        const auto open = line.find('(', key);
        const auto close = line.find(" seconds)", open);
        if (open == std::string::npos || close == std::string::npos) continue;
        double v = -1;
        const auto [end, ec] = std::from_chars(line.data() + open + 1, line.data() + close, v);
        if (ec == std::errc() && end == line.data() + close) return v;
    }
    return -1;
}

std::string first_povray_line(const std::string& text) {
    for (const std::string& line : log_lines(text))
        if (line.rfind("POV-Ray", 0) == 0) return line;
    return "";
}

// povray.conf quotes paths with spaces; double quotes unless the path contains one.
std::string conf_path(const std::string& p) {
    return p.find('"') == std::string::npos ? "\"" + p + "\"" : "'" + p + "'";
}

std::string povray_conf(const std::string& workdir) {
    return "; Written by Specula: confine this render to its work directory.\n"
           "[File I/O Security]\n"
           "restricted\n"
           "\n"
           "[Shellout Security]\n"
           "forbidden\n"
           "\n"
           "[Permitted Paths]\n"
           "read* = /usr/share/povray-3.7\n"
           "read+write* = " +
           conf_path(workdir) + "\n";
}

std::vector<std::string> child_env(const std::string& home) {
    const char* path = std::getenv("PATH");
    return {std::string("PATH=") + (path && *path ? path : "/usr/local/bin:/usr/bin:/bin"),
            "HOME=" + home, "LANG=C"};
}

void write_text(const fs::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw std::runtime_error("cannot write " + p.string());
}

std::string status_text(const detail::ProcessResult& pr, double timeout_s) {
    if (!pr.started) return "not started: " + pr.start_error;
    if (pr.timed_out) return "timed out after " + format_seconds(timeout_s) + " s";
    if (pr.signal != 0)
        return "killed by signal " + std::to_string(pr.signal) + " (" + strsignal(pr.signal) + ")";
    return "exit code " + std::to_string(pr.exit_code);
}

// " Last lines of <log>: ..." for error paragraphs.
std::string log_excerpt(const std::string& log, const std::string& log_path) {
    const std::string tail = log_tail(log);
    return tail.empty() ? " The log is empty." : " Last lines of " + log_path + ":" + tail;
}

// Why a finished run failed, as a paragraph; "" when it exited with code 0.
std::string diagnose(const detail::ProcessResult& pr, const std::string& status,
                     const std::string& where, const std::string& excerpt) {
    if (!pr.started) return "POV-Ray could not be started: " + pr.start_error + "." + where;
    if (!pr.timed_out && pr.signal == 0 && pr.exit_code == 0) return "";
    return "POV-Ray failed: " + status + "." + where + excerpt;
}

// Reads render.exr into res.image; returns why it is unusable, "" when it is fine.
std::string load_output(PovrayResult& res, int width, int height, const std::string& where,
                        const std::string& excerpt) {
    std::error_code ec;
    if (!fs::exists(res.image_path, ec))
        return "POV-Ray exited with code 0 but wrote no " + std::string(kImage) + "." + where +
               excerpt;
    try {
        Image img = read_image(res.image_path);
        if (img.width != width || img.height != height)
            return "POV-Ray wrote a " + std::to_string(img.width) + "x" +
                   std::to_string(img.height) + " image, expected " + std::to_string(width) + "x" +
                   std::to_string(height) + "." + where;
        res.image = std::move(img);
        return "";
    } catch (const std::exception& e) {
        return std::string("Cannot read POV-Ray's output: ") + e.what() + "." + where;
    }
}

// The povray.cmd text: enough to rerun the render by hand.
std::string run_record(const PovrayResult& res, const std::string& dir, const std::string& status) {
    std::ostringstream cmd;
    cmd << "# POV-Ray run recorded by Specula\n"
        << "cwd: " << dir << "\n"
        << "command: " << res.command_line << "\n"
        << "environment:";
    for (const auto& e : child_env(dir))
        cmd << " " << detail::shell_quote(e);
    cmd << "\n"
        << "version: " << (res.version.empty() ? "unknown" : res.version) << "\n"
        << "status: " << status << "\n"
        << "wall_s: " << res.wall_s << "\n";
    return cmd.str();
}

}  // namespace

PovrayRunner::PovrayRunner(PovrayOptions opts)
    : opts_(std::move(opts)), version_(std::make_shared<VersionCache>()) {
    std::string wanted = opts_.binary, source = "PovrayOptions::binary";
    if (wanted.empty()) {
        const char* env = std::getenv("SPECULA_POVRAY");
        if (env && *env)
            wanted = env, source = "$SPECULA_POVRAY";
        else
            wanted = "povray", source = "the default";
    }
    binary_ = detail::find_executable(wanted);
    if (binary_.empty()) {
        not_found_ =
            "POV-Ray not found: '" + wanted + "' (from " + source + ") is " +
            (wanted.find('/') != std::string::npos ? "not an executable file" : "not on PATH") +
            "; install povray 3.7 or set $SPECULA_POVRAY to its path.";
    }
}

const std::string& PovrayRunner::binary() const {
    return binary_;
}

const std::string& PovrayRunner::version() const {
    std::call_once(version_->once, [this] {
        if (binary_.empty()) return;
        static std::atomic<unsigned> counter{0};
        std::error_code ec;
        const fs::path home =
            fs::temp_directory_path(ec) / ("specula-povray-version-" + std::to_string(::getpid()) +
                                           "-" + std::to_string(counter++));
        if (ec || !fs::create_directories(home, ec)) return;
        detail::ProcessSpec spec;
        spec.binary = binary_;
        spec.args = {"--version"};
        spec.env = child_env(home.string());
        spec.cwd = home.string();
        spec.output = (home / "version.txt").string();
        spec.timeout_s = std::min(opts_.timeout_s, kVersionTimeoutS);
        const detail::ProcessResult pr = detail::run_process(spec);
        if (pr.started && !pr.timed_out && pr.exit_code == 0)
            version_->value = first_povray_line(read_file(spec.output));
        fs::remove_all(home, ec);
    });
    return version_->value;
}

PovrayResult PovrayRunner::render(const std::string& pov_text, int width, int height,
                                  const std::string& workdir) const {
    if (width < 1 || height < 1)
        throw std::invalid_argument("PovrayRunner::render: width and height must be >= 1");
    if (workdir.empty()) throw std::invalid_argument("PovrayRunner::render: empty workdir");
    PovrayResult res;
    std::error_code ec;
    const fs::path dir = fs::absolute(workdir, ec).lexically_normal();
    res.image_path = (dir / kImage).string();
    res.log_path = (dir / kLog).string();
    res.version = version();

    std::vector<std::string> args = {
        std::string("+I") + kScene,   std::string("+O") + kImage,    "+FE",
        "+W" + std::to_string(width), "+H" + std::to_string(height), "-D"};
    if (opts_.threads > 0) args.push_back("+WT" + std::to_string(opts_.threads));
    args.insert(args.end(), opts_.extra_args.begin(), opts_.extra_args.end());
    res.command_line = detail::shell_quote(binary_.empty() ? "povray" : binary_);
    for (const auto& a : args)
        res.command_line += " " + detail::shell_quote(a);
    const std::string where = " Command (in " + dir.string() + "): " + res.command_line + ".";

    try {
        fs::create_directories(dir / ".povray" / "3.7");
        for (const char* stale : {kImage, kLog, kCmd})
            fs::remove(dir / stale);
        write_text(dir / kScene, pov_text);
        write_text(dir / ".povray" / "3.7" / "povray.conf", povray_conf(dir.string()));
    } catch (const std::exception& e) {
        res.error =
            "Cannot prepare the POV-Ray work directory " + dir.string() + ": " + e.what() + ".";
        return res;
    }

    std::string status = "not found";
    if (binary_.empty()) {
        res.error = not_found_;
    } else {
        detail::ProcessSpec spec;
        spec.binary = binary_;
        spec.args = args;
        spec.env = child_env(dir.string());
        spec.cwd = dir.string();
        spec.output = res.log_path;
        spec.timeout_s = opts_.timeout_s;
        const detail::ProcessResult pr = detail::run_process(spec);
        res.exit_code = pr.exit_code;
        res.wall_s = pr.wall_s;
        status = status_text(pr, opts_.timeout_s);
        const std::string log = read_file(res.log_path);
        res.trace_s = parse_trace_seconds(log);
        const std::string excerpt = log_excerpt(log, res.log_path);
        res.error = diagnose(pr, status, where, excerpt);
        if (res.error.empty()) res.error = load_output(res, width, height, where, excerpt);
        res.ok = res.error.empty();
    }
    try {
        write_text(dir / kCmd, run_record(res, dir.string(), status));
    } catch (const std::exception&) {
        // The record is a convenience; the result already says everything.
    }
    return res;
}

}  // namespace specula
