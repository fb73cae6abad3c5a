// SPDX-License-Identifier: Apache-2.0
#include "report/junit.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <system_error>

#include "imaging/atomic_file.h"
#include "imaging/error.h"

namespace specula {

namespace {

std::string seconds(double s) {
    if (!(s >= 0) || !std::isfinite(s)) s = 0;
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, s, std::chars_format::fixed, 3);
    return std::string(buf, r.ptr);
}

std::string joined(const std::vector<std::string>& lines) {
    std::string out;
    for (const std::string& l : lines)
        out += l + "\n";
    return out;
}

}  // namespace

std::string junit_xml(const ReportMeta& meta, const std::vector<CaseReport>& cases,
                      const std::string& report_href) {
    int failures = 0, errors = 0;
    double total = 0;
    std::ostringstream body;
    for (const CaseReport& c : cases) {
        const double t = std::max(0.0, c.native_s) + std::max(0.0, c.povray_s);
        total += t;
        body << "    <testcase classname=\"specula.validate." << html_escape(case_family(c.name))
             << "\" name=\"" << html_escape(c.name) << "\" time=\"" << seconds(t) << "\">\n";
        const std::string first = c.messages.empty() ? c.status : c.messages.front();
        if (c.status == "error") {
            ++errors;
            body << "      <error type=\"error\" message=\"" << html_escape(first) << "\">"
                 << html_escape(joined(c.messages)) << "</error>\n";
        } else if (c.status != "pass") {
            ++failures;
            body << "      <failure type=\"fail\" message=\"" << html_escape(first) << "\">"
                 << html_escape(joined(c.messages)) << "</failure>\n";
        } else if (c.baseline.change == "regressed") {
            ++failures;
            std::string why;
            for (const MetricChange& m : c.baseline.metrics)
                if (m.worse)
                    why += m.pair + " " + m.metric + ": " + std::to_string(m.old_value) + " -> " +
                           std::to_string(m.new_value) + " (threshold " + std::to_string(m.limit) +
                           ")\n";
            body << "      <failure type=\"regression\" message=\"regressed against the "
                    "baseline run\">"
                 << html_escape(why) << "</failure>\n";
        }
        if (!report_href.empty())
            body << "      <system-out>" << html_escape(report_href) << " (case "
                 << html_escape(c.name) << ")</system-out>\n";
        body << "    </testcase>\n";
    }
    std::ostringstream x;
    x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"specula validate\" "
      << "tests=\"" << cases.size() << "\" failures=\"" << failures << "\" errors=\"" << errors
      << "\" time=\"" << seconds(total) << "\">\n  <testsuite name=\"specula.validate\" tests=\""
      << cases.size() << "\" failures=\"" << failures << "\" errors=\"" << errors
      << "\" skipped=\"0\" time=\"" << seconds(total) << "\" timestamp=\""
      << html_escape(meta.created_utc) << "\">\n    <properties>\n";
    const std::pair<const char*, const std::string*> props[] = {
        {"specula_version", &meta.specula_version},
        {"povray_version", &meta.povray_version},
        {"ocio_config", &meta.ocio_config},
        {"suite_dir", &meta.suite_dir}};
    for (const auto& [k, v] : props)
        x << "      <property name=\"" << k << "\" value=\"" << html_escape(*v) << "\"/>\n";
    x << "    </properties>\n" << body.str() << "  </testsuite>\n</testsuites>\n";
    return x.str();
}

void write_junit(const std::string& path, const ReportMeta& meta,
                 const std::vector<CaseReport>& cases, const std::string& report_href) {
    const std::filesystem::path parent = std::filesystem::absolute(path).parent_path();
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec)
        throw InputError(path + ": cannot write file: cannot create " + parent.string() + ": " +
                         ec.message());
    detail::write_text_atomic(path, junit_xml(meta, cases, report_href));
}

}  // namespace specula
