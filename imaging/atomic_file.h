// SPDX-License-Identifier: Apache-2.0
// Write-then-rename helpers so a failed or interrupted write never leaves a partial file
// under the final name. Shared by imaging/ (image files), validation/ (reports) and the command.
#pragma once

#include <string>

namespace specula::detail {

/// The file a write to `path` replaces: `path` itself, or, when it is a symbolic link, the
/// file the chain of links ends at (written through, so the link stays a link).
std::string output_target(const std::string& path);

/// A unique temporary path in the same directory as output_target(path), keeping its
/// extension. It is registered for removal if the process is interrupted (interrupt.h) until
/// commit_temp or discard_temp.
std::string temp_sibling(const std::string& path);

/// Renames `tmp` over output_target(path); on failure removes `tmp` and throws
/// InputError("<path>: <what>: <why>").
void commit_temp(const std::string& tmp, const std::string& path, const std::string& what);

/// Removes `tmp` after a failed write (no error if it is already gone).
void discard_temp(const std::string& tmp);

/// Writes `text` to `path` atomically; throws InputError("<path>: cannot write file: <why>").
void write_text_atomic(const std::string& path, const std::string& text);

/// Why `path` cannot be written, when the cause is visible before trying (missing directory,
/// the directory is a file, the output is a directory, or an existing output is not a regular
/// file: a device such as /dev/null, a FIFO or a socket, which the rename would destroy; or
/// an existing output is read-only, which the rename would replace all the same); "" otherwise.
std::string unwritable_reason(const std::string& path);

}  // namespace specula::detail
