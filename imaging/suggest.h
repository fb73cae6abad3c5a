// SPDX-License-Identifier: Apache-2.0
// "Did you mean": the known name nearest a misspelt one, for the messages that reject a name
// (a subcommand, a flag, a scene key, a plugin, a case or a benchmark scene).
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace specula {

/// The optimal-string-alignment distance: insertions, deletions, substitutions and swaps of
/// two neighbours each cost 1, so "phnog" is one edit from "phong", as a typist sees it.
inline std::size_t edit_distance(const std::string& a, const std::string& b) {
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
    for (std::size_t i = 0; i <= n; ++i)
        d[i][0] = i;
    for (std::size_t j = 0; j <= m; ++j)
        d[0][j] = j;
    for (std::size_t i = 1; i <= n; ++i)
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[n][m];
}

/// The candidate nearest `word`, or "" when none is near enough to be a likely typo: at most
/// one edit per four letters (at least one), and never the whole word. Ties go to the first.
inline std::string nearest_name(const std::string& word, const std::vector<std::string>& known) {
    // Names longer than any real one are not typos; the bound also keeps the table small.
    if (word.empty() || word.size() > 64) return "";
    const std::size_t limit = std::max<std::size_t>(1, word.size() / 4);
    std::string best;
    std::size_t best_d = limit + 1;
    for (const std::string& k : known) {
        if (k == word || k.size() > 64) continue;
        const std::size_t d = edit_distance(word, k);
        if (d < best_d && d < word.size()) {
            best = k;
            best_d = d;
        }
    }
    return best;
}

/// " (did you mean \"phong\"?)" for the nearest candidate, or "" when there is none; `quote`
/// is the quoting of the message it ends (a JSON key wants ", a command-line word ').
inline std::string did_you_mean(const std::string& word, const std::vector<std::string>& known,
                                char quote = '"') {
    const std::string n = nearest_name(word, known);
    return n.empty() ? "" : std::string(" (did you mean ") + quote + n + quote + "?)";
}

}  // namespace specula
