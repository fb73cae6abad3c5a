// SPDX-License-Identifier: Apache-2.0
// What `specula validate --baseline/--junit` and `specula report compare` share on the
// command line: the up-front JUnit path check, its link to the report, the change summary.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "imaging/atomic_file.h"
#include "materials/error.h"
#include "validation/report.h"

namespace specula {

// Reports a JUnit path that cannot be written before any work is done; a missing folder is
// fine (write_junit creates it, as the report folder is created).
inline void check_writable(const std::string& path) {
    if (path.empty()) return;
    const std::filesystem::path parent = std::filesystem::absolute(path).parent_path();
    std::error_code ec;
    if (!std::filesystem::exists(parent, ec)) return;
    const std::string why = detail::unwritable_reason(path);
    if (!why.empty()) throw InputError(path + ": cannot write file: " + why);
}

// The JUnit file links the report relative to its own folder, so both can move together.
inline std::string report_href(const std::string& junit, const std::string& report_html) {
    namespace fs = std::filesystem;
    const fs::path from = fs::absolute(junit).parent_path();
    return fs::relative(fs::absolute(report_html), from).generic_string();
}

// One line per case that changed against the baseline, then the count.
inline void print_baseline(const BaselineInfo& b, const std::vector<CaseReport>& cases) {
    if (!b.present) return;
    for (const CaseReport& c : cases) {
        if (c.baseline.change != "regressed" && c.baseline.change != "improved") continue;
        std::printf("%-28s %-9s %s -> %s\n", c.name.c_str(), c.baseline.change.c_str(),
                    c.baseline.old_status.c_str(), c.status.c_str());
        for (const MetricChange& m : c.baseline.metrics)
            if (m.worse)
                std::printf("    %s %s: %.3g -> %.3g (threshold %.3g)\n", m.pair.c_str(),
                            m.metric.c_str(), m.old_value, m.new_value, m.limit);
    }
    std::printf("against %s: %d regressed, %d improved (tolerance %g of each threshold)\n",
                b.dir.c_str(), b.regressed, b.improved, b.tolerance);
}

}  // namespace specula
