// SPDX-License-Identifier: Apache-2.0
// Write-then-rename helpers so a failed or interrupted write never leaves a partial file
// under the final name. Shared by imaging/ (image files), validation/ (reports) and the command.
#pragma once

#include <string>

namespace specula::detail {

/// A unique temporary path in the same directory as `path`, keeping its extension.
std::string temp_sibling(const std::string& path);

/// Renames `tmp` over `path`; on failure removes `tmp` and throws
/// InputError("<path>: <what>: <why>").
void commit_temp(const std::string& tmp, const std::string& path, const std::string& what);

/// Writes `text` to `path` atomically; throws InputError("<path>: cannot write file: <why>").
void write_text_atomic(const std::string& path, const std::string& text);

/// Why `path` cannot be written, when the cause is visible before trying (missing directory,
/// or the directory is a file); "" otherwise.
std::string unwritable_reason(const std::string& path);

}  // namespace specula::detail
