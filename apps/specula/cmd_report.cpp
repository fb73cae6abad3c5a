// SPDX-License-Identifier: Apache-2.0
// `specula report compare OLD NEW`: marks each case of the run in NEW against the earlier run
// in OLD and rewrites NEW's report.json and report.html with the comparison (nothing is
// rendered again). Exit 1 when a case regressed, 2 when either folder is not a report.
// `specula report merge DIR... --out DIR`: joins the shards of one run (`validate --shard`)
// into the report a single run would have written. Exit 1 when a case did not pass (or
// regressed against --baseline), 2 when the shards are not exactly the shards of one run.
#include <cstdio>

#include <CLI/CLI.hpp>

#include "apps/specula/commands.h"
#include "apps/specula/number_checks.h"
#include "apps/specula/report_output.h"
#include "report/junit.h"
#include "report/report_compare.h"
#include "report/report_merge.h"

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
        ->check(kFiniteNonNegative)
        ->capture_default_str();
    c->add_option("--junit", a.junit, "Also write JUnit XML here (one test per case)");
    c->callback([&a] { a.action = "compare"; });

    CLI::App* m = r->add_subcommand(
        "merge", "Join the report folders of the shards of one run (`validate --shard K/N`)");
    m->add_option("DIR", a.shards, "The report folder of every shard 1..N, in any order")
        ->required();
    m->add_option("--out", a.out, "Folder of the joined report")->required();
    m->add_option("--baseline", a.old_dir,
                  "Folder of an earlier run (its report.json): mark what regressed since");
    m->add_option("--tolerance", a.tolerance,
                  "With --baseline: a metric regresses when it grows by more than this share of "
                  "its threshold")
        ->check(kFiniteNonNegative)
        ->capture_default_str();
    m->add_option("--junit", a.junit, "Also write JUnit XML here (one test per case)");
    m->callback([&a] { a.action = "merge"; });
}

namespace {

int run_compare(const ReportArgs& a) {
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

int run_merge(const ReportArgs& a) {
    if (a.out.empty()) throw InputError("--out: expected the name of a folder, got \"\"");
    check_writable(a.junit);
    LoadedReport baseline;
    if (!a.old_dir.empty()) {
        baseline = read_report(a.old_dir);
        check_distinct_folders(a.old_dir, a.out);
    }
    LoadedReport merged = merge_shards(a.shards, a.out);
    if (!a.old_dir.empty())
        compare_with_baseline(merged.meta, merged.cases, baseline, a.old_dir, a.out, a.tolerance);
    write_report(a.out, merged.meta, merged.cases);
    const std::string html = (std::filesystem::path(a.out) / "report.html").string();
    if (!a.junit.empty())
        write_junit(a.junit, merged.meta, merged.cases, report_href(a.junit, html));
    print_case_table(merged.cases);
    print_baseline(merged.meta.baseline, merged.cases);
    const int pass = count_passes(merged.cases);
    std::printf("%zu shards joined; %d/%zu cases pass; POV-Ray: %s\nreport: %s\n", a.shards.size(),
                pass, merged.cases.size(), merged.meta.povray_version.c_str(), html.c_str());
    const bool ok = pass == int(merged.cases.size()) && merged.meta.baseline.regressed == 0;
    return ok ? kExitOk : kExitFailed;
}

}  // namespace

int run_report(const ReportArgs& a) {
    return a.action == "merge" ? run_merge(a) : run_compare(a);
}

}  // namespace specula
