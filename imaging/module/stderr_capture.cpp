// SPDX-License-Identifier: Apache-2.0
#include "imaging/module/stderr_capture.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdio>

namespace specula::detail {
namespace {

std::recursive_mutex& capture_mutex() {
    // Recursive: a capture inside another (one read calling another) nests its descriptors.
    static std::recursive_mutex m;
    return m;
}

std::string trimmed(const std::string& line) {
    const std::size_t a = line.find_first_not_of(" \t\r");
    if (a == std::string::npos) return "";
    return line.substr(a, line.find_last_not_of(" \t\r") - a + 1);
}

}  // namespace

StderrCapture::StderrCapture() : lock_(capture_mutex()) {
    std::fflush(stderr);
    capture_ = memfd_create("specula_stderr", MFD_CLOEXEC);
    if (capture_ < 0) return;
    saved_ = fcntl(2, F_DUPFD_CLOEXEC, 3);
    if (saved_ < 0 || dup2(capture_, 2) < 0) {
        if (saved_ >= 0) close(saved_);
        close(capture_);
        saved_ = capture_ = -1;
    }
}

StderrCapture::~StderrCapture() {
    finish();
}

std::string StderrCapture::finish() {
    if (capture_ < 0) return "";
    std::fflush(stderr);
    dup2(saved_, 2);
    close(saved_);
    std::string text;
    char buf[4096];
    // At most a page of library text: the first lines say what went wrong.
    const ssize_t n = pread(capture_, buf, sizeof buf, 0);
    if (n > 0) text.assign(buf, std::size_t(n));
    close(capture_);
    saved_ = capture_ = -1;
    return text;
}

std::string fold_lines(std::string message, const std::string& captured) {
    std::size_t start = 0;
    while (start < captured.size()) {
        std::size_t end = captured.find('\n', start);
        if (end == std::string::npos) end = captured.size();
        const std::string line = trimmed(captured.substr(start, end - start));
        // "libpng error: X" adds nothing to a message that already says X.
        const std::size_t colon = line.find(": ");
        const std::string said = colon == std::string::npos ? line : line.substr(colon + 2);
        if (!line.empty() && message.find(said) == std::string::npos) message += "; " + line;
        start = end + 1;
    }
    return message;
}

void pass_to_stderr(const std::string& text) {
    if (!text.empty()) std::fwrite(text.data(), 1, text.size(), stderr);
}

}  // namespace specula::detail
