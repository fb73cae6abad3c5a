// SPDX-License-Identifier: Apache-2.0
#include "report/report_merge.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <system_error>

#include "imaging/error.h"
#include "report/report_paths.h"

namespace specula {

namespace fs = std::filesystem;

namespace {

struct ShardReport {
    std::string dir;
    LoadedReport report;
};

std::string join(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names)
        s += (s.empty() ? "" : ", ") + n;
    return s;
}

// A shard's field that must be the same in every shard of one run.
void same(const ShardReport& a, const ShardReport& b, const std::string& what,
          const std::string& va, const std::string& vb) {
    if (va != vb)
        throw InputError(b.dir + ": " + what + " " + vb + ", but " + a.dir + ": " + what + " " +
                         va + "; these are not shards of one run");
}

void check_run(const ShardReport& first, const ShardReport& s) {
    const RunInfo &a = first.report.meta.run, &b = s.report.meta.run;
    same(first, s, "shard count", std::to_string(a.shard.count), std::to_string(b.shard.count));
    // The digest covers the selected cases only: a different selection is named first.
    if (a.selection != b.selection)
        throw InputError(s.dir + ": selected cases " + join(b.selection) + ", but " + first.dir +
                         ": " + join(a.selection) + " (a different --case selection)");
    same(first, s, "suite digest", a.suite_digest,
         b.suite_digest + (a.suite_digest == b.suite_digest ? "" : " (a different suite)"));
    auto flag = [](bool on, const char* name) {
        return std::string(on ? "with " : "without ") + name;
    };
    same(first, s, "ran", flag(a.specialize, "specialization"),
         flag(b.specialize, "specialization"));
    same(first, s, "ran", flag(a.update_references, "--update-references"),
         flag(b.update_references, "--update-references"));
    same(first, s, "Specula", first.report.meta.specula_version, s.report.meta.specula_version);
    same(first, s, "POV-Ray", first.report.meta.povray_version, s.report.meta.povray_version);
}

// The shard's cases are those its index selects, in order, and every linked file is there.
void check_cases(const ShardReport& s) {
    const RunInfo& run = s.report.meta.run;
    std::vector<std::string> want;
    for (std::size_t i : shard_positions(run.selection.size(), run.shard))
        want.push_back(run.selection[i]);
    std::vector<std::string> have;
    for (const CaseReport& c : s.report.cases)
        have.push_back(c.name);
    if (have != want)
        throw InputError(s.dir + ": shard " + run.shard.str() + " holds cases " + join(have) +
                         ", but its run's selection puts " +
                         (want.empty() ? std::string("none") : join(want)) + " in it");
    // read_report has checked every name and link as written; what they resolve to is
    // checked here, where the files are about to be copied.
    for (const CaseReport& c : s.report.cases) {
        for (const std::string& rel : linked_files(c))
            if (resolve_in_folder(s.dir, rel).empty())
                throw InputError(s.dir + ": " + rel + " (linked by case " + c.name +
                                 ") is missing; copy the whole report folder of the shard");
        check_plain_tree(fs::path(s.dir) / "cases" / c.name);
    }
}

}  // namespace

LoadedReport merge_shards(const std::vector<std::string>& shard_dirs, const std::string& out_dir) {
    if (shard_dirs.empty()) throw InputError("report merge: expected at least one shard folder");
    std::vector<ShardReport> shards;
    for (const std::string& d : shard_dirs) {
        std::error_code ec;
        if (fs::equivalent(d, out_dir, ec))
            throw InputError(out_dir + ": the output folder is also shard folder " + d +
                             "; give another --out");
        ShardReport s{d, read_report(d)};
        if (!s.report.meta.run.present)
            throw InputError(d +
                             "/report.json: /meta/run: missing (a report written before "
                             "runs were recorded; run its shard again)");
        shards.push_back(std::move(s));
    }
    std::stable_sort(shards.begin(), shards.end(), [](const ShardReport& a, const ShardReport& b) {
        return a.report.meta.run.shard.index < b.report.meta.run.shard.index;
    });
    for (const ShardReport& s : shards)
        check_run(shards.front(), s);
    const int count = shards.front().report.meta.run.shard.count;
    std::map<int, const ShardReport*> by_index;
    for (const ShardReport& s : shards) {
        const int k = s.report.meta.run.shard.index;
        if (by_index.count(k))
            throw InputError(by_index[k]->dir + " and " + s.dir + " are both shard " +
                             s.report.meta.run.shard.str() + " (overlapping shards)");
        by_index[k] = &s;
    }
    const RunInfo& run = shards.front().report.meta.run;
    for (int k = 1; k <= count; ++k) {
        if (by_index.count(k)) continue;
        std::vector<std::string> names;
        for (std::size_t i : shard_positions(run.selection.size(), Shard{k, count}))
            names.push_back(run.selection[i]);
        throw InputError("report merge: shard " + Shard{k, count}.str() + " is missing (" +
                         (names.empty() ? std::string("no cases") : "cases " + join(names)) +
                         "); give the folder of every shard 1.." + std::to_string(count));
    }
    for (const ShardReport& s : shards)
        check_cases(s);

    LoadedReport out;
    out.meta = shards.front().report.meta;
    out.meta.run.shard = Shard{};
    out.meta.baseline = BaselineInfo{};
    for (const ShardReport& s : shards)
        out.meta.created_utc = std::min(out.meta.created_utc, s.report.meta.created_utc);
    // Case folders an earlier merge into the same folder left, removed once all are copied.
    const fs::path replaced = fs::path(out_dir) / ".merge-replaced";
    {
        std::error_code ec;
        fs::remove_all(replaced, ec);
    }
    // Suite order: the i-th selected case is in shard i mod N + 1, at its place there.
    std::vector<std::size_t> taken(std::size_t(count) + 1, 0);
    for (std::size_t i = 0; i < run.selection.size(); ++i) {
        const int k = shard_of(i, count);
        const ShardReport& s = *by_index[k];
        CaseReport c = s.report.cases[taken[std::size_t(k)]++];
        const fs::path from = fs::path(s.dir) / "cases" / c.name;
        const fs::path to = fs::path(out_dir) / "cases" / c.name;
        std::error_code ec;
        // An earlier merge's folder of the case is moved aside, not deleted where it is: only
        // the folder this merge made is ever removed.
        if (fs::symlink_status(to, ec).type() != fs::file_type::not_found) {
            fs::create_directories(replaced, ec);
            if (!ec) fs::rename(to, replaced / c.name, ec);
            if (ec)
                throw InputError(to.string() + ": cannot replace the case folder: " + ec.message());
        }
        // check_cases found it a plain folder, or nothing.
        if (fs::is_directory(fs::symlink_status(from, ec))) copy_plain_tree(from, to);
        out.cases.push_back(std::move(c));
    }
    std::error_code ec;
    fs::remove_all(replaced, ec);
    return out;
}

}  // namespace specula
