// SPDX-License-Identifier: Apache-2.0
// What `specula validate --baseline/--junit` and `specula report compare` share on the
// command line: the up-front JUnit path check, its link to the report, the change summary.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "imaging/atomic_file.h"
#include "imaging/error.h"
#include "report/report.h"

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

// The table `validate` and `report merge` print: one line per case, then the messages of
// those that did not pass.
inline void print_case_table(const std::vector<CaseReport>& cases) {
    std::printf("%-28s %-6s %11s %11s %11s %9s %9s\n", "case", "status", "mean_abs", "frac>1/255",
                "vs_ref", "native_s", "povray_s");
    auto num = [](const Comparison& cmp, bool frac) {
        char buf[32];
        if (!cmp.present) return std::string("-");
        std::snprintf(buf, sizeof buf, "%.3g",
                      frac ? cmp.metrics.frac_over_1_255 : cmp.metrics.mean_abs);
        return std::string(buf);
    };
    for (const CaseReport& c : cases) {
        std::printf("%-28s %-6s %11s %11s %11s %9.3f %9.3f\n", c.name.c_str(), c.status.c_str(),
                    num(c.native_vs_povray, false).c_str(), num(c.native_vs_povray, true).c_str(),
                    num(c.native_vs_reference, false).c_str(), c.native_s, c.povray_s);
        for (const std::string& m : c.messages)
            if (c.status != "pass") std::printf("    %s\n", m.c_str());
    }
}

inline int count_passes(const std::vector<CaseReport>& cases) {
    int pass = 0;
    for (const CaseReport& c : cases)
        pass += c.status == "pass";
    return pass;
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
