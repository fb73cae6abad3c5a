// SPDX-License-Identifier: Apache-2.0
// Command-line words the parser would refuse with a misleading message, caught first: a
// misspelt subcommand or option ("did you mean"), and a number option given a non-number.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace specula {

/// After CLI11 refused argv: "render: unknown option '--outptu' (did you mean '--output'?)" for
/// the first word that names no subcommand or option where one is expected, else "" (CLI11's
/// own message then stands). CLI11 would report a missing required option or "a subcommand is
/// required" instead, which sends the user looking in the wrong place.
std::string misspelt_word(const CLI::App& app, int argc, const char* const* argv);

/// An integer option's check: "expected an integer in [1, 65536], got 'abc'" for a word that is
/// not an integer or is out of range (CLI::Range says "not in range" for both).
CLI::Validator integer_in(long long lo, long long hi);

}  // namespace specula
