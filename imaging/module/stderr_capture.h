// SPDX-License-Identifier: Apache-2.0
// What image libraries print to stderr themselves, caught and folded into our one-line
// message. OpenImageIO 2.4 leaves libpng its default handlers, which write "libpng error: ..."
// and "libpng warning: ..." to file descriptor 2 (OIIO has no attribute that silences them),
// so a corrupt PNG's exit-2 message would otherwise be two or three lines.
#pragma once

#include <mutex>
#include <string>
#include <type_traits>

#include "imaging/error.h"

namespace specula::detail {

/// While alive, file descriptor 2 points at an in-memory file. One capture at a time in the
/// process (a lock is held: descriptor 2 is process-wide), so the image reads of several
/// threads run one after the other while they capture. Nothing is captured when the memory
/// file cannot be made: the library's lines then go to stderr as before.
class StderrCapture {
  public:
    StderrCapture();
    ~StderrCapture();
    StderrCapture(const StderrCapture&) = delete;
    StderrCapture& operator=(const StderrCapture&) = delete;

    /// Puts descriptor 2 back and returns what was written to it meanwhile.
    std::string finish();

  private:
    std::unique_lock<std::recursive_mutex> lock_;
    int saved_ = -1;    // the real stderr, while redirected
    int capture_ = -1;  // the memory file
};

/// `message` with each non-blank line of `captured` that it does not already say appended
/// after "; " ("libpng error: X" is said when X is; control characters are escaped later,
/// where messages are printed).
std::string fold_lines(std::string message, const std::string& captured);

/// Writes `text` to stderr as it is (nothing when it is empty).
void pass_to_stderr(const std::string& text);

/// Runs `body` capturing stderr. An InputError it throws gets the captured lines folded into
/// its message; after a success the captured text is written to the real stderr unchanged, so
/// a library's warning stays visible.
template <class Body>
decltype(auto) with_stderr_folded(Body&& body) {
    StderrCapture capture;
    try {
        if constexpr (std::is_void_v<decltype(body())>) {
            body();
            pass_to_stderr(capture.finish());
        } else {
            decltype(auto) result = body();
            pass_to_stderr(capture.finish());
            return result;
        }
    } catch (const InputError& e) {
        throw InputError(fold_lines(e.what(), capture.finish()));
    }
}

}  // namespace specula::detail
