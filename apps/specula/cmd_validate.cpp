// SPDX-License-Identifier: Apache-2.0
// `specula validate`: the suite, native vs POV-Ray vs references, and the report; with
// --baseline, each case marked against an earlier run; with --junit, JUnit XML for CI.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include <CLI/CLI.hpp>

#include "apps/specula/commands.h"
#include "apps/specula/number_checks.h"
#include "apps/specula/progress.h"
#include "apps/specula/report_output.h"
#include "apps/specula/resources.h"
#include "imaging/interrupt.h"
#include "report/junit.h"
#include "report/report_compare.h"
#include "validation/library_suite.h"
#include "validation/shard.h"
#include "validation/suite.h"

namespace specula {

void add_validate_command(CLI::App& app, ValidateArgs& a) {
    CLI::App* c = app.add_subcommand(
        "validate", "Render each suite case natively and with POV-Ray, compare, write a report");
    a.suite = resource_path("suite", SPECULA_DEFAULT_SUITE);
    c->add_option("--suite", a.suite, "Suite folder (one sub-folder per case)")
        ->capture_default_str();
    c->add_option("--out", a.out, "Report folder")->capture_default_str();
    c->add_option("--case", a.cases, "Run only this case (repeatable)");
    c->add_flag("--update-references", a.update_references,
                "Rewrite each case's reference from this native render");
    c->add_flag("--no-specialize", a.no_specialize,
                "Native renders run every stage, whatever each scene needs (the off switch)");
    c->add_option("--threads", a.threads, "Threads for both renderers (0 = all cores)")
        ->check(CLI::Range(0, 1024));
    c->add_option("--jobs,-j", a.jobs,
                  "Cases run at once, each with its own POV-Ray process (0 = one per core); "
                  "the report is the same as a serial run's apart from timings")
        ->check(CLI::Range(0, 1024))
        ->capture_default_str();
    c->add_option("--shard", a.shard,
                  "Run only shard K of N (1 <= K <= N): the selected cases in suite order, "
                  "dealt round-robin; join the shards' folders with `specula report merge`");
    c->add_option("--povray-timeout", a.timeout, "Seconds before a POV-Ray render is killed")
        ->check(kFinitePositive)
        ->capture_default_str();
    c->add_option("--povray", a.povray, "POV-Ray binary (default: $SPECULA_POVRAY, then PATH)");
    c->add_option("--baseline", a.baseline,
                  "Folder of an earlier run (its report.json): mark what regressed since");
    c->add_option("--tolerance", a.tolerance,
                  "With --baseline: a metric regresses when it grows by more than this share of "
                  "its threshold")
        ->check(kFiniteNonNegative)
        ->capture_default_str();
    c->add_option("--junit", a.junit, "Also write JUnit XML here (one test per case)");
    c->add_option("--library", a.library,
                  "Validate these POV-Ray library files item by item instead of the suite: each "
                  "material item imported on a probe scene, against POV-Ray rendering the "
                  "original file (repeatable; a bare name is POV-Ray's own include file)")
        ->allow_extra_args(false);
    c->add_option("--library-header", a.library_headers,
                  "With --library: files read first, as POV-Ray's +HI (colors.inc)")
        ->allow_extra_args(false);
    c->add_option("--library-item", a.library_items, "With --library: only these items")
        ->allow_extra_args(false);
}

int run_validate(const ValidateArgs& a) {
    if (a.out.empty()) throw InputError("--out: expected the name of a folder, got \"\"");
    ValidateOptions o;
    o.suite_dir = a.suite;
    if (!a.library.empty()) {
        // The library's cases are generated into the report folder, then run as a suite.
        namespace fs = std::filesystem;
        const std::string dir = (fs::path(a.out) / "library-suite").string();
        std::error_code ec;
        fs::remove_all(dir, ec);
        LibraryOptions lo{a.library, a.library_headers, {}, a.library_items, {}};
        lo.povray.binary = a.povray;
        lo.povray.timeout_s = a.timeout;
        const LibrarySuite lib = write_library_suite(lo, dir);
        std::printf("library: %d item%s as validation cases in %s\n", lib.cases,
                    lib.cases == 1 ? "" : "s", dir.c_str());
        for (const std::string& s : lib.skipped)
            std::printf("library: not imported: %s\n", s.c_str());
        if (lib.cases == 0) throw InputError("--library: no material item to validate");
        o.suite_dir = dir;
    }
    o.out_dir = a.out;
    o.only = a.cases;
    if (!a.shard.empty()) o.shard = parse_shard(a.shard);
    o.jobs = a.jobs;
    o.update_references = a.update_references;
    o.specialize = !a.no_specialize;
    o.threads = a.threads;
    o.povray_timeout_s = a.timeout;
    o.povray_binary = a.povray;
    o.ocio_config = std::getenv("OCIO") && *std::getenv("OCIO") ? "" : default_ocio_config();
    // Bad --baseline or --junit input fails now, before minutes of rendering.
    check_writable(a.junit);
    LoadedReport baseline;
    if (!a.baseline.empty()) {
        baseline = read_report(a.baseline);
        check_distinct_folders(a.baseline, a.out);
        o.before_report = [&](ReportMeta& meta, std::vector<CaseReport>& cases) {
            compare_with_baseline(meta, cases, baseline, a.baseline, a.out, a.tolerance);
        };
    }
    // Ctrl-C (or a CI's SIGTERM) ends the run with the report of the cases that finished.
    detail::defer_interrupts();
    Progress progress("validate: cases", Progress::Piped::Lines);
    o.progress = [&](int done, int total, const std::string& name) {
        progress.update(done, total, name);
    };
    const ValidateResult res = run_validation(o);
    progress.finish();

    print_case_table(res.cases);
    const int pass = count_passes(res.cases);
    print_baseline(res.meta.baseline, res.cases);
    if (!a.junit.empty())
        write_junit(a.junit, res.meta, res.cases, report_href(a.junit, res.report_html));
    if (!o.shard.whole())
        std::printf("shard %s: %zu of the %zu selected cases\n", o.shard.str().c_str(),
                    res.cases.size(), res.meta.run.selection.size());
    std::printf("%d/%zu cases pass; POV-Ray: %s\nreport: %s\n", pass, res.cases.size(),
                res.meta.povray_version.c_str(), res.report_html.c_str());
    if (const int sig = detail::interrupted()) {
        std::fprintf(stderr,
                     "specula: validate interrupted (%s): the report holds the %zu of %zu "
                     "cases that finished\n",
                     strsignal(sig), res.cases.size(), res.meta.run.selection.size());
        return 128 + sig;  // as a shell reports a command ended by the signal
    }
    return res.all_pass() && res.meta.baseline.regressed == 0 ? kExitOk : kExitFailed;
}

}  // namespace specula
