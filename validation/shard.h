// SPDX-License-Identifier: Apache-2.0
// Splitting a validation run over processes or machines: `specula validate --shard K/N` runs
// one deterministic share of the cases, and `specula report merge` joins the shares again.
// The rule (docs/validation.md): the run's cases in suite order (sorted by name, after any
// --case filter) are dealt round-robin, the i-th (0-based) to shard i mod N + 1. Dealing
// rather than cutting into blocks keeps neighbouring families (the slow `study_` cases, the
// `tex_` cases) spread over the shards, and every shard gets floor or ceil of cases / N.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace specula {

/// Shard `index` of `count`, 1-based; {1, 1} is the whole run.
struct Shard {
    int index = 1, count = 1;
    bool whole() const { return count == 1; }
    std::string str() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// Parses "K/N" with 1 <= K <= N; InputError("--shard: expected K/N ...") otherwise.
Shard parse_shard(const std::string& text);

/// The shard (1-based) that the i-th case (0-based, suite order) of a run belongs to.
inline int shard_of(std::size_t i, int count) {
    return int(i % std::size_t(count)) + 1;
}

/// The positions in `0 .. n-1` that `s` runs, ascending.
std::vector<std::size_t> shard_positions(std::size_t n, const Shard& s);

}  // namespace specula
