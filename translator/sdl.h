// SPDX-License-Identifier: Apache-2.0
// SDL lexical helpers: numbers, vectors, strings, identifiers and comments, all deterministic
// and locale-independent. Nothing reaches a .pov file without passing through one of these.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace specula {

/// Shortest round-trip decimal ("0.1", "-3", "1e-07"), never locale-dependent. A NaN or an
/// infinity has no SDL form: InputError (the emitter adds where it came from).
std::string sdl_number(double v);
/// "<x, y, z>" of the components as given (no coordinate conversion here).
std::string sdl_vector(const glm::dvec3& v);
/// A colour as a finish writes it: one number for a grey (POV-Ray promotes it), "rgb <r, g, b>"
/// otherwise.
std::string sdl_finish_colour(const glm::dvec3& c);
/// A double-quoted SDL string literal. Backslash and quote are escaped; anything outside
/// printable ASCII is rejected with InputError (`what` names the value in the message), so a
/// file name can never close the string and inject SDL.
std::string sdl_string(const std::string& s, const std::string& what);
/// The longest file name POV-Ray 3.7 parses, in bytes (a longer string is a parse error).
inline constexpr std::size_t kMaxPovFileName = 255;
/// A file name as a string literal POV-Ray reads back to the same file: POV-Ray does not
/// unescape file names, so a backslash or a quote cannot be spelled and is refused, as are
/// names over kMaxPovFileName bytes and anything outside printable ASCII; InputError
/// "<what>: <file>: ..." naming the rule.
std::string sdl_file_name(const std::string& file, const std::string& what);
/// An identifier from a validated Specula name: "M_" + name with '-' turned into '_'. The
/// prefix keeps it clear of SDL keywords and of POV-Ray's include files.
std::string sdl_identifier(const std::string& prefix, const std::string& name);
/// Text safe inside a // comment: control characters become '?', so it cannot end the line.
std::string sdl_comment_text(const std::string& s);

/// The settings a fragment makes, in order, without repeats: the identifiers outside any
/// {} or <> block, except value words such as rgb or on. "phong 0.5 phong_size 40" gives
/// {"phong", "phong_size"}; "reflection { rgb <1, 1, 1> fresnel on }" gives {"reflection"}.
std::vector<std::string> sdl_keywords(const std::string& fragment);

}  // namespace specula
