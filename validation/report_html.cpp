// SPDX-License-Identifier: Apache-2.0
// report.html: one static page, inline CSS and no scripts, so it opens from any folder or
// archive; failures and errors come first because they are what a reader looks for.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include "validation/report.h"

namespace specula {

namespace {

std::string esc(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    for (char c : s) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += "&#39;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

// A relative file path as a URL path (percent-encoded), then HTML-escaped for an attribute.
std::string url(const std::string& path) {
    static const char* hex = "0123456789ABCDEF";
    std::string out;
    for (unsigned char c : path) {
        if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
            out += char(c);
        } else {
            out += '%';
            out += hex[c >> 4];
            out += hex[c & 15];
        }
    }
    return esc(out);
}

// Locale-independent, short: 4 significant digits.
std::string num(double v) {
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 4);
    return std::string(buf, r.ptr);
}

const char* kCss = R"(body{font-family:sans-serif;margin:1.5em;color:#222;background:#fafafa}
h1{margin-bottom:.2em}.summary{font-size:1.15em;margin:.5em 0 1.5em}
section{background:#fff;border:1px solid #ddd;border-left:6px solid #888;border-radius:4px;
padding:.6em 1em;margin:1em 0}section.pass{border-left-color:#2a2}
section.fail{border-left-color:#d22}section.error{border-left-color:#e80}
.badge{display:inline-block;padding:0 .5em;border-radius:3px;color:#fff;font-size:.8em;
vertical-align:middle}.badge.pass{background:#2a2}.badge.fail{background:#d22}
.badge.error{background:#e80}.row{display:flex;flex-wrap:wrap;gap:1em;margin:.6em 0}
figure{margin:0;text-align:center}figcaption{font-size:.85em;color:#555}
img{width:256px;image-rendering:pixelated;border:1px solid #ccc;background:#000}
.missing{width:256px;height:64px;line-height:64px;border:1px dashed #bbb;color:#999}
table{border-collapse:collapse;margin:.4em 0 .8em}td,th{border:1px solid #ddd;
padding:.15em .6em;text-align:right}th{background:#f0f0f0}td:first-child{text-align:left}
td.pass{color:#2a2}td.fail{color:#d22;font-weight:bold}td.error{color:#e80;font-weight:bold}ul.msgs li{color:#a00}
table.meta td{text-align:left}.small{font-size:.85em;color:#555})";

void figure(std::ostringstream& h, const std::string& path, const std::string& label) {
    h << "<figure>";
    if (path.empty())
        h << "<div class=\"missing\">not available</div>";
    else
        h << "<a href=\"" << url(path) << "\"><img src=\"" << url(path) << "\" alt=\"" << esc(label)
          << "\"></a>";
    h << "<figcaption>" << esc(label) << "</figcaption></figure>";
}

void link(std::ostringstream& h, const std::string& path, const std::string& label) {
    if (!path.empty()) h << " <a href=\"" << url(path) << "\">" << esc(label) << "</a>";
}

// One metric row; `limit` < 0 means informational (no threshold).
void metric_row(std::ostringstream& h, const std::string& name, double value, double limit,
                const std::string& limit_text = "") {
    h << "<tr><td>" << esc(name) << "</td><td>" << num(value) << "</td>";
    if (limit < 0) {
        h << "<td>" << esc(limit_text) << "</td><td></td></tr>";
        return;
    }
    const bool ok = value <= limit;  // false for NaN
    h << "<td>&le; " << num(limit) << "</td><td class=\"" << (ok ? "pass\">pass" : "fail\">fail")
      << "</td></tr>";
}

void comparison(std::ostringstream& h, const Comparison& c, const std::string& title) {
    h << "<h3>" << esc(title) << ": ";
    if (!c.present) {
        h << "not compared</h3>";
        return;
    }
    h << (c.pass ? "pass" : "fail") << "</h3>";
    const Metrics& m = c.metrics;
    h << "<table><tr><th>metric</th><th>value</th><th>threshold</th><th>result</th></tr>";
    metric_row(h, "mean |a-b|", m.mean_abs, c.thresholds.max_mean_abs);
    metric_row(h, "pixels over 1/255 (sRGB 8-bit)", m.frac_over_1_255,
               c.thresholds.max_frac_over_1_255);
    metric_row(h, "non-finite pixels", double(m.nonfinite), 0);
    metric_row(h, "max |a-b|", m.max_abs, -1,
               "at (" + std::to_string(m.max_x) + ", " + std::to_string(m.max_y) + ")");
    metric_row(h, "RMSE", m.rmse, -1);
    metric_row(h, "PSNR (dB)", m.psnr, -1);
    // Three values in one row: they are one distribution, and none has a threshold yet.
    h << "<tr><td>CIEDE2000 mean / p95 / max</td><td>" << num(m.de2000_mean) << " / "
      << num(m.de2000_p95) << " / " << num(m.de2000_max) << "</td><td>"
      << (m.nonfinite > 0 ? "finite pixels only" : "") << "</td><td></td></tr>";
    h << "</table>";
    if (!c.thresholds.reason.empty())
        h << "<p class=\"small\">Thresholds: " << esc(c.thresholds.reason) << "</p>";
}

void case_section(std::ostringstream& h, const CaseReport& c) {
    const std::string st = esc(c.status);
    h << "<section class=\"" << st << "\" id=\"case-" << url(c.name) << "\">\n<h2>" << esc(c.name)
      << " <span class=\"badge " << st << "\">" << st << "</span></h2>\n";
    if (!c.description.empty()) h << "<p>" << esc(c.description) << "</p>\n";
    if (!c.messages.empty()) {
        h << "<ul class=\"msgs\">";
        for (const auto& msg : c.messages)
            h << "<li>" << esc(msg) << "</li>";
        h << "</ul>\n";
    }
    h << "<div class=\"row\">";
    figure(h, c.preview_native, "native");
    figure(h, c.preview_povray, "POV-Ray");
    figure(
        h, c.preview_reference,
        "reference" + (c.reference_colorspace.empty() ? "" : " (" + c.reference_colorspace + ")"));
    h << "</div>\n<div class=\"row\">";
    if (c.native_vs_povray.present) figure(h, c.native_vs_povray.heatmap, "|native - POV-Ray|");
    if (c.native_vs_reference.present)
        figure(h, c.native_vs_reference.heatmap, "|native - reference|");
    h << "</div>\n";
    comparison(h, c.native_vs_povray, "native vs POV-Ray");
    comparison(h, c.native_vs_reference, "native vs reference");
    h << study_html(c.study);
    h << "<p class=\"small\">Timings: native " << num(c.native_s) << " s, POV-Ray "
      << num(c.povray_s) << " s";
    if (c.povray_trace_s >= 0) h << " (trace " << num(c.povray_trace_s) << " s)";
    h << ".</p>\n<p class=\"small\">Files:";
    link(h, c.image_native, "native.exr");
    link(h, c.image_povray, "povray.exr");
    link(h, c.image_reference, "reference.exr");
    link(h, c.pov, "scene.pov");
    link(h, c.povray_log, "POV-Ray log");
    h << "</p>\n</section>\n";
}

}  // namespace

std::string report_html(const ReportMeta& meta, const std::vector<CaseReport>& cases) {
    int pass = 0, fail = 0, error = 0;
    for (const auto& c : cases) {
        pass += c.status == "pass";
        fail += c.status == "fail";
        error += c.status == "error";
    }
    std::vector<const CaseReport*> order;
    for (const auto& c : cases)
        order.push_back(&c);
    std::stable_partition(order.begin(), order.end(),
                          [](const CaseReport* c) { return c->status != "pass"; });

    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      << "<title>Specula validation report</title>\n<style>" << kCss << "</style></head>\n<body>\n"
      << "<h1>Specula validation report</h1>\n<p class=\"summary\">" << cases.size()
      << (cases.size() == 1 ? " case: " : " cases: ") << pass << " passed, " << fail << " failed, "
      << error << " errors.</p>\n"
      << "<table class=\"meta\">";
    const std::pair<const char*, const std::string*> rows[] = {
        {"Specula", &meta.specula_version},
        {"POV-Ray", &meta.povray_version},
        {"POV-Ray command", &meta.povray_command},
        {"OCIO config", &meta.ocio_config},
        {"Suite", &meta.suite_dir},
        {"Created (UTC)", &meta.created_utc}};
    for (const auto& [label, value] : rows)
        h << "<tr><td>" << label << "</td><td>" << esc(*value) << "</td></tr>";
    h << "</table>\n";
    // One line per case, in the same order as the sections, each linking to its section.
    h << "<table class=\"index\"><tr><th>case</th><th>status</th><th>mean |a-b| vs POV-Ray</th>"
         "<th>share of pixels off by &gt; 1/255</th><th>mean |a-b| vs reference</th><th>native "
         "s</th>"
         "<th>POV-Ray s</th></tr>";
    auto metric = [](const Comparison& cmp, double Metrics::*m) {
        return cmp.present ? num(cmp.metrics.*m) : std::string("-");
    };
    for (const CaseReport* c : order)
        h << "<tr><td><a href=\"#case-" << esc(c->name) << "\">" << esc(c->name)
          << "</a></td><td class=\"" << esc(c->status) << "\">" << esc(c->status) << "</td><td>"
          << metric(c->native_vs_povray, &Metrics::mean_abs) << "</td><td>"
          << metric(c->native_vs_povray, &Metrics::frac_over_1_255) << "</td><td>"
          << metric(c->native_vs_reference, &Metrics::mean_abs) << "</td><td>" << num(c->native_s)
          << "</td><td>" << num(c->povray_s) << "</td></tr>";
    h << "</table>\n";
    for (const CaseReport* c : order)
        case_section(h, *c);
    h << "</body></html>\n";
    return h.str();
}

}  // namespace specula
