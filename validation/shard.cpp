// SPDX-License-Identifier: Apache-2.0
#include "validation/shard.h"

#include <charconv>

#include "imaging/error.h"
#include "materials/params/format.h"

namespace specula {

namespace {

// A whole decimal number in [1, 1e6]; -1 otherwise (signs, spaces, empty, overflow).
long parse_count(const std::string& s) {
    long v = -1;
    const char* end = s.data() + s.size();
    const auto [p, ec] = std::from_chars(s.data(), end, v);
    if (s.empty() || ec != std::errc() || p != end || v < 1 || v > 1000000) return -1;
    return v;
}

}  // namespace

Shard parse_shard(const std::string& text) {
    const auto slash = text.find('/');
    const long k = slash == std::string::npos ? -1 : parse_count(text.substr(0, slash));
    const long n = slash == std::string::npos ? -1 : parse_count(text.substr(slash + 1));
    if (k < 1 || n < 1 || k > n)
        throw InputError(
            "--shard: expected K/N, two whole numbers with 1 <= K <= N (e.g. 2/4), "
            "got '" +
            printable(text) + "'");
    return Shard{int(k), int(n)};
}

std::vector<std::size_t> shard_positions(std::size_t n, const Shard& s) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < n; ++i)
        if (shard_of(i, s.count) == s.index) out.push_back(i);
    return out;
}

}  // namespace specula
