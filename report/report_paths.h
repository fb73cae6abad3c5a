// SPDX-License-Identifier: Apache-2.0
// What a report folder read from disk may name. A report.json is untrusted input: its case
// names become folder names and its links become files that `report merge` and `report
// compare` copy, so both are checked before any path is built from them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "report/report.h"

namespace specula {

/// The longest case name a report may hold, in bytes (a folder name on every file system).
inline constexpr std::size_t kMaxCaseNameBytes = 200;

/// InputError ("<where>: expected a case name (...), got ...") unless `name` is one path
/// component: not empty, not "." or "..", no '/', '\\', NUL or other control character, at
/// most kMaxCaseNameBytes bytes. The name is shown escaped.
void check_case_name(const std::string& name, const std::string& where);

/// Every file a case's report links, relative to its report folder (empty links left out).
std::vector<std::string> linked_files(const CaseReport& c);

/// InputError unless `rel` lies, as written, in the case's own folder: relative, of the form
/// cases/<name>/..., with no "." or ".." component, no backslash or control character.
void check_linked_path(const CaseReport& c, const std::string& rel, const std::string& where);

/// <dir>/<rel> with every symbolic link resolved, or an empty path when nothing is there.
/// InputError when it resolves outside `dir` (a link leaving the folder) or is not a regular
/// file (a folder, device, FIFO or socket).
std::filesystem::path resolve_in_folder(const std::string& dir, const std::string& rel);

/// InputError naming the entry unless `dir` (if it exists at all) is a folder, not a link, that
/// holds only folders and regular files: what copy_plain_tree copies.
void check_plain_tree(const std::filesystem::path& dir);

/// Copies the folder `from` to `to` (which must not exist): folders and regular files only.
/// InputError naming the entry for anything else (a symbolic link, device, FIFO or socket),
/// or when a copy fails.
void copy_plain_tree(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace specula
