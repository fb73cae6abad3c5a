// SPDX-License-Identifier: Apache-2.0
// JUnit XML for CI systems (GitLab, Jenkins, GitHub test reporters): one <testcase> per
// validation case, so a failing case shows up as a failing test with its messages.
#pragma once

#include <string>
#include <vector>

#include "report/report.h"

namespace specula {

/// The JUnit XML document: <testsuites><testsuite name="specula.validate"> with one
/// <testcase classname="specula.validate.<family>" name="<case>" time="<native+POV-Ray s>">
/// each; "fail" gives <failure type="fail">, "error" <error type="error">, and a passing case
/// that regressed against the baseline <failure type="regression">. `report_href` (relative to
/// where the XML is read, "" for none) is linked from each case's <system-out>.
std::string junit_xml(const ReportMeta& meta, const std::vector<CaseReport>& cases,
                      const std::string& report_href);

/// Writes junit_xml to `path` atomically, creating its folder if needed;
/// InputError("<path>: cannot write file: <why>").
void write_junit(const std::string& path, const ReportMeta& meta,
                 const std::vector<CaseReport>& cases, const std::string& report_href);

}  // namespace specula
