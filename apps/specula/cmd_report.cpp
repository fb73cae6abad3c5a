// SPDX-License-Identifier: Apache-2.0
// `specula report compare OLD NEW`: marks each case of the run in NEW against the earlier run
// in OLD and rewrites NEW's report.json and report.html with the comparison (nothing is
// rendered again). Exit 1 when a case regressed, 2 when either folder is not a report.
#include <cstdio>

#include <CLI/CLI.hpp>

#include "apps/specula/commands.h"
#include "apps/specula/report_output.h"
#include "validation/junit.h"
#include "validation/report_compare.h"

namespace specula {

void add_report_command(CLI::App& app, ReportArgs& a) {
    CLI::App* r = app.add_subcommand("report", "Work with validation reports");
    r->require_subcommand(1);
    CLI::App* c = r->add_subcommand(
        "compare",
        "Mark what regressed in the NEW run against the OLD one (rewrites NEW's report)");
    c->add_option("OLD", a.old_dir, "Folder of the earlier run (holding its report.json)")
        ->required();
    c->add_option("NEW", a.new_dir, "Folder of the later run; its report gains the comparison")
        ->required();
    c->add_option("--tolerance", a.tolerance,
                  "A metric regresses when it grows by more than this share of its threshold")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    c->add_option("--junit", a.junit, "Also write JUnit XML here (one test per case)");
}

int run_report(const ReportArgs& a) {
    check_writable(a.junit);
    // Both read in full before anything is written: a bad folder changes nothing.
    const LoadedReport old = read_report(a.old_dir);
    LoadedReport now = read_report(a.new_dir);
    check_distinct_folders(a.old_dir, a.new_dir);
    compare_with_baseline(now.meta, now.cases, old, a.old_dir, a.new_dir, a.tolerance);
    write_report(a.new_dir, now.meta, now.cases);
    const std::string html = (std::filesystem::path(a.new_dir) / "report.html").string();
    if (!a.junit.empty()) write_junit(a.junit, now.meta, now.cases, report_href(a.junit, html));
    print_baseline(now.meta.baseline, now.cases);
    std::printf("report: %s\n", html.c_str());
    return now.meta.baseline.regressed == 0 ? kExitOk : kExitFailed;
}

}  // namespace specula
