// SPDX-License-Identifier: Apache-2.0
// `specula report merge`: the reports of the shards of one run (`specula validate --shard K/N`,
// each in its own folder, from any machines) joined into the report a single run would have
// written: the same cases in suite order, the same metrics, images and messages; only the
// timings (each shard's own) and the host fields differ (docs/validation.md).
#pragma once

#include <string>
#include <vector>

#include "report/report_compare.h"

namespace specula {

/// Reads the report of every folder in `shard_dirs` (any order), checks that together they
/// are exactly the shards 1..N of one run, copies each case's folder (cases/<name>/) into
/// `out_dir` and returns the joined report; the caller writes it (write_report), after a
/// baseline comparison if one is wanted. Nothing is copied until every check has passed.
/// InputError, naming the folders concerned, when:
///   - a folder holds no readable report.json, or one written before runs were recorded;
///   - `out_dir` is one of the shard folders;
///   - the shards disagree on the count N, the suite (its digest), the case selection
///     (--case), --no-specialize, --update-references, the Specula or POV-Ray version;
///   - two folders are the same shard (an overlap), or a shard is missing (its cases named);
///   - a shard's cases are not those its index selects, or a file its report names is absent;
///   - a case name is not one folder name, a link leaves its case folder (as written or
///     resolved), or a case folder is a link or holds anything but folders and regular files
///     (report/report_paths.h).
/// An earlier merge's cases/<name>/ in `out_dir` is moved aside and replaced; nothing outside
/// `out_dir`/cases/ is removed.
/// The joined meta: shard 1's povray_command, ocio_config and suite_dir (host fields), the
/// earliest created_utc, run.shard = 1/1; no baseline (a shard's comparison is not carried).
LoadedReport merge_shards(const std::vector<std::string>& shard_dirs, const std::string& out_dir);

}  // namespace specula
