// SPDX-License-Identifier: Apache-2.0
// A scene file's text as a JSON document: parsed in file order, after a pass over the text that
// refuses what the document cannot show (a repeated key, nesting too deep, an object of too
// many keys) and places parse errors at their line and column.
#pragma once

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace specula {

/// Keeps the file's key order, so materials and their terms stay in the order written.
using json = nlohmann::ordered_json;

/// Pointers in messages are cut to this many bytes (a 64-deep pointer of long keys).
inline constexpr std::size_t kMaxPointerShown = 256;

/// A key as one JSON-pointer token (RFC 6901): '~' -> "~0", '/' -> "~1", made printable for
/// messages (control characters escaped, long keys cut).
std::string pointer_token(const std::string& key);

/// The document of `text`; InputError "<source>: <where>: ..." for malformed JSON, a repeated
/// key, nesting deeper than 64 levels or an object of more than 10^4 keys.
json parse_json_document(const std::string& text, const std::string& source);

}  // namespace specula
