// SPDX-License-Identifier: Apache-2.0
// report.html: one static page with its CSS and script inline (report.css, report.js, embedded
// at build time), so it opens from any folder or archive, over file:// and with no network.
// Failures and errors come first, then the cases closest to their thresholds: that is what a
// reader looks for.
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "report/report.h"
#include "report/report_assets.h"

namespace specula {

std::string html_escape(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    for (unsigned char c : s) {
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
                // Control characters XML 1.0 cannot carry (JUnit uses this too) become spaces.
                out += c < 0x20 && c != '\n' && c != '\t' ? ' ' : char(c);
        }
    }
    return out;
}

namespace {

std::string esc(const std::string& s) {
    return html_escape(s);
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

// A margin (threshold use) as a percentage of the threshold; "-" when there is none.
std::string percent(double use) {
    if (std::isnan(use)) return "-";
    // A value over a zero threshold, or a non-finite pixel: no finite share to show.
    if (std::isinf(use))
        return "<span title=\"a metric above a threshold of 0, or a non-finite pixel\">over "
               "a 0 limit</span>";
    return num(100 * use) + "&nbsp;%";
}

// Section ids: the name with anything but [A-Za-z0-9_-] as '-', made unique, so an index
// link never depends on how a browser decodes a fragment.
std::vector<std::string> section_ids(const std::vector<const CaseReport*>& order) {
    std::vector<std::string> ids;
    std::set<std::string> seen;
    for (const CaseReport* c : order) {
        std::string id = "case-";
        for (unsigned char ch : c->name)
            id += std::isalnum(ch) || ch == '_' || ch == '-' ? char(ch) : '-';
        const std::string base = id;
        for (int n = 2; !seen.insert(id).second; ++n)
            id = base + "-" + std::to_string(n);
        ids.push_back(id);
    }
    return ids;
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

// The statistical pair in one line, then the per-channel figures it comes from.
void statistics_line(std::ostringstream& h, const ImageStatistics& s, const Thresholds& t,
                     const std::string& other) {
    auto judged = [&](const char* name, double value, double limit) {
        h << name << " <span class=\"" << (value <= limit ? "pass" : "fail") << "\">" << num(value)
          << "</span> (max " << num(limit) << ")";
    };
    auto rgb = [](const std::array<double, 3>& v) {
        return num(v[0]) + " / " + num(v[1]) + " / " + num(v[2]);
    };
    h << "<p class=\"statistics\">statistics: ";
    judged("mean difference", s.mean_difference, t.max_mean_difference);
    h << ", ";
    judged("std ratio error", s.std_ratio_error, t.max_std_ratio_error);
    h << "<br><span class=\"small\">R / G / B over all pixels: mean " << rgb(s.mean_a)
      << " (native), " << rgb(s.mean_b) << " (" << esc(other) << "); std " << rgb(s.std_a)
      << " (native), " << rgb(s.std_b) << " (" << esc(other) << ")</span></p>";
}

void comparison(std::ostringstream& h, const Comparison& c, const std::string& title) {
    h << "<h3>" << esc(title) << ": ";
    if (!c.present) {
        h << "not compared</h3>";
        return;
    }
    h << (c.pass ? "pass" : "fail") << " <span class=\"small\">(margin "
      << percent(threshold_use(c)) << " of threshold)</span></h3>";
    const Metrics& m = c.metrics;
    const Thresholds& t = c.thresholds;
    h << "<table><tr><th>metric</th><th>value</th><th>threshold</th><th>result</th></tr>";
    // Without the pixel-wise pair these two are informational: the case compares noise.
    metric_row(h, "mean |a-b|", m.mean_abs, t.pixelwise ? t.max_mean_abs : -1, "not judged");
    metric_row(h, "pixels over 1/255 (sRGB 8-bit)", m.frac_over_1_255,
               t.pixelwise ? t.max_frac_over_1_255 : -1, "not judged");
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
    if (t.statistical) {
        const std::string prefix = "native vs ";
        statistics_line(h, c.statistics, t,
                        title.starts_with(prefix) ? title.substr(prefix.size()) : title);
    }
    if (!c.thresholds.reason.empty())
        h << "<p class=\"small\">Thresholds: " << esc(c.thresholds.reason) << "</p>";
}

// One image of the viewer, with what its legend says.
struct View {
    std::string label, src, kind;  // kind: "image" | "heat" | "mask"
    double scale = 0;              // heat maps: linear |a - b| drawn white
    bool identical = false;        // heat maps: the two images are equal (all black)
};

std::vector<View> views_of(const CaseReport& c) {
    std::vector<View> v;
    auto add = [&](const std::string& label, const std::string& src, const char* kind,
                   double scale = 0, bool identical = false) {
        if (!src.empty()) v.push_back({label, src, kind, scale, identical});
    };
    add("native", c.preview_native, "image");
    add("POV-Ray", c.preview_povray, "image");
    add("reference", c.preview_reference, "image");
    const Comparison &p = c.native_vs_povray, &r = c.native_vs_reference;
    if (p.present) {
        add("|native - POV-Ray|", p.heatmap, "heat", p.heatmap_scale, p.metrics.max_abs == 0);
        add("> 1/255 vs POV-Ray", p.mask, "mask");
    }
    if (r.present) {
        add("|native - reference|", r.heatmap, "heat", r.heatmap_scale, r.metrics.max_abs == 0);
        add("> 1/255 vs reference", r.mask, "mask");
    }
    add("baseline native", c.baseline.preview_native, "image");
    add("baseline |native - POV-Ray|", c.baseline.heatmap, "heat", c.baseline.heatmap_scale);
    add("baseline |native - reference|", c.baseline.heatmap_reference, "heat",
        c.baseline.heatmap_reference_scale);
    return v;
}

// The view a case opens on: for a failure the heat map of its worst failing pair, so the
// difference is what the reader sees first; otherwise the native render.
std::size_t first_view(const CaseReport& c, const std::vector<View>& views) {
    if (c.status != "fail") return 0;
    const bool pov_worse = c.native_vs_povray.present && (!c.native_vs_reference.present ||
                                                          threshold_use(c.native_vs_povray) >=
                                                              threshold_use(c.native_vs_reference));
    const std::string want = pov_worse ? "|native - POV-Ray|" : "|native - reference|";
    for (std::size_t i = 0; i < views.size(); ++i)
        if (views[i].label == want) return i;
    return 0;
}

void legend(std::ostringstream& h, const View& v, std::size_t i, bool shown) {
    h << "<div class=\"legend\" data-view=\"" << i << "\"" << (shown ? "" : " hidden") << ">";
    if (v.kind == "heat") {
        h << "<span>0</span><img class=\"bar\" src=\"colorbar.png\" alt=\"colour bar\"><span>"
          << (v.scale > 0 ? num(v.scale) : "full scale")
          << "</span> <span class=\"small\">per-pixel max-channel |a-b|, linear; black: equal, "
             "white: at or above "
          << (v.scale > 0 ? num(v.scale) + " (this map's scale)" : "the scale of that run")
          << "; magenta: non-finite" << (v.identical ? ". The two images are identical." : "")
          << "</span>";
    } else if (v.kind == "mask") {
        h << "<span class=\"small\">white: 8-bit sRGB codes differ by more than 1 in some channel "
             "(counted in &ldquo;pixels over 1/255&rdquo;); black: within 1; magenta: "
             "non-finite</span>";
    } else {
        h << "<span class=\"small\">" << esc(v.label) << ", shown through the OCIO sRGB display "
          << "transform</span>";
    }
    h << "</div>";
}

void viewer(std::ostringstream& h, const CaseReport& c) {
    const std::vector<View> views = views_of(c);
    if (views.empty()) return;
    const std::size_t shown = first_view(c, views);
    h << "<div class=\"viewer\" tabindex=\"0\" data-key=\"" << esc(c.name) << "\"";
    if (!c.pixels.empty()) h << " data-pixels=\"" << url(c.pixels) << "\"";
    h << ">\n<div class=\"controls\"><span class=\"views\">";
    for (std::size_t i = 0; i < views.size(); ++i)
        h << "<button type=\"button\" data-view=\"" << i << "\""
          << (i == shown ? " class=\"on\"" : "") << ">"
          << (i < 9 ? std::to_string(i + 1) + " " : "") << esc(views[i].label) << "</button>";
    h << "</span> <span class=\"zoom\">zoom";
    for (int z : {1, 2, 4, 8})
        h << " <button type=\"button\" data-zoom=\"" << z << "\"" << (z == 2 ? " class=\"on\"" : "")
          << ">" << z << "&times;</button>";
    h << "</span> <span class=\"small\">keys: 1-9 view, f flip back, + / - zoom</span></div>\n"
      << "<div class=\"panes\"><div><div class=\"stage\">";
    for (std::size_t i = 0; i < views.size(); ++i)
        h << "<img src=\"" << url(views[i].src) << "\" alt=\"" << esc(views[i].label)
          << "\" data-kind=\"" << views[i].kind << "\"" << (i == shown ? " class=\"shown\"" : "")
          << ">";
    h << "</div>\n";
    for (std::size_t i = 0; i < views.size(); ++i)
        legend(h, views[i], i, i == shown);
    h << "</div>\n<div><table class=\"probe\"><tr><th "
         "class=\"at\">pixel</th><th>R</th><th>G</th><th>B</th>"
         "</tr>";
    for (const char* row :
         {"native", "povray", "reference", "native - povray", "native - reference"})
        h << "<tr data-row=\"" << row << "\"><td>" << row
          << "</td><td></td><td></td><td></td></tr>";
    h << "</table><p class=\"small probe-note\">"
      << (c.pixels.empty() ? "No pixel values for this case."
                           : "Point at the image for its linear values (scene-linear Rec.709, "
                             "as compared).")
      << "</p></div></div>\n</div>\n";
}

void baseline_block(std::ostringstream& h, const CaseReport& c) {
    const BaselineCase& b = c.baseline;
    if (b.change.empty()) return;
    h << "<h3>Against the baseline: <span class=\"badge " << esc(b.change) << "\">" << esc(b.change)
      << "</span></h3>";
    if (b.change == "new") {
        h << "<p class=\"small\">Not in the baseline run.</p>";
        return;
    }
    if (b.change == "unchanged") {
        // One line: the pictures stay in the viewer, the page stays short.
        h << "<p class=\"small\">status then: " << esc(b.old_status) << "; margin then "
          << percent(b.old_margin) << ", now " << percent(case_margin(c)) << ".</p>";
        return;
    }
    // Old and new side by side; the viewer above flips between them in place.
    h << "<div class=\"row\">";
    const std::pair<std::string, std::string> pics[] = {
        {"baseline native", b.preview_native},
        {"this run native", c.preview_native},
        {"baseline |native - POV-Ray| (scale " + num(b.heatmap_scale) + ")", b.heatmap},
        {"this run |native - POV-Ray| (scale " + num(c.native_vs_povray.heatmap_scale) + ")",
         c.native_vs_povray.heatmap},
        {"baseline |native - reference| (scale " + num(b.heatmap_reference_scale) + ")",
         b.heatmap_reference},
        {"this run |native - reference| (scale " + num(c.native_vs_reference.heatmap_scale) + ")",
         c.native_vs_reference.heatmap}};
    for (const auto& [label, src] : pics)
        if (!src.empty())
            h << "<figure><img src=\"" << url(src) << "\" alt=\"" << esc(label) << "\"><figcaption>"
              << esc(label) << "</figcaption></figure>";
    h << "</div>";
    h << "<p class=\"small\">status then: " << esc(b.old_status) << ", now: " << esc(c.status)
      << "; margin then " << percent(b.old_margin) << ", now " << percent(case_margin(c))
      << ".</p><table><tr><th>metric</th><th>baseline</th><th>this run</th><th>threshold</th>"
         "<th></th></tr>";
    for (const MetricChange& m : b.metrics)
        h << "<tr><td>" << esc(m.metric) << " " << esc(m.pair) << "</td><td>" << num(m.old_value)
          << "</td><td>" << num(m.new_value) << "</td><td>" << num(m.limit) << "</td><td"
          << (m.worse ? " class=\"fail\">worse" : ">") << "</td></tr>";
    h << "</table>";
}

void case_section(std::ostringstream& h, const CaseReport& c, const std::string& id) {
    const std::string st = esc(c.status);
    h << "<section class=\"case " << st << "\" id=\"" << id << "\" data-case data-status=\"" << st
      << "\" data-family=\"" << esc(case_family(c.name)) << "\" data-change=\""
      << esc(c.baseline.change) << "\">\n<h2>" << esc(c.name) << " <span class=\"badge " << st
      << "\">" << st << "</span>";
    if (c.baseline.change == "regressed" || c.baseline.change == "improved")
        h << " <span class=\"badge " << c.baseline.change << "\">" << c.baseline.change
          << "</span>";
    h << " <span class=\"small\">margin " << percent(case_margin(c)) << "</span></h2>\n";
    if (!c.description.empty()) h << "<p>" << esc(c.description) << "</p>\n";
    if (!c.messages.empty()) {
        h << "<ul class=\"msgs\">";
        for (const auto& msg : c.messages)
            h << "<li>" << esc(msg) << "</li>";
        h << "</ul>\n";
    }
    viewer(h, c);
    baseline_block(h, c);
    comparison(h, c.native_vs_povray, "native vs POV-Ray");
    comparison(h, c.native_vs_reference, "native vs reference");
    if (c.native_vs_handwritten.present)
        comparison(h, c.native_vs_handwritten, "native vs POV-Ray on the hand-written scene");
    h << study_html(c.study);
    h << "<p class=\"small\">Timings: native " << num(c.native_s) << " s, POV-Ray "
      << num(c.povray_s) << " s";
    if (c.povray_trace_s >= 0) h << " (trace " << num(c.povray_trace_s) << " s)";
    h << ".</p>\n<p class=\"small\">Files:";
    link(h, c.image_native, "native.exr");
    link(h, c.image_povray, "povray.exr");
    link(h, c.image_reference, "reference.exr");
    link(h, c.native_vs_povray.diff_exr, "native - POV-Ray (linear EXR)");
    link(h, c.native_vs_reference.diff_exr, "native - reference (linear EXR)");
    link(h, c.pov, "scene.pov");
    link(h, c.pov_handwritten, "hand-written .pov");
    link(h, c.image_handwritten, "its POV-Ray render");
    link(h, c.povray_log, "POV-Ray log");
    h << "</p>\n</section>\n";
}

void filters(std::ostringstream& h, const std::vector<CaseReport>& cases, bool baseline) {
    std::map<std::string, int> status, family;
    for (const CaseReport& c : cases)
        ++status[c.status], ++family[case_family(c.name)];
    h << "<form class=\"filters\" id=\"filters\">Show:";
    for (const char* s : {"error", "fail", "pass"})
        h << " <label><input type=\"checkbox\" data-status=\"" << s << "\" checked> " << s << " ("
          << status[s] << ")</label>";
    h << " &nbsp; family <select id=\"family\"><option value=\"\">all (" << cases.size()
      << ")</option>";
    for (const auto& [f, n] : family)
        h << "<option value=\"" << esc(f) << "\">" << esc(f) << "_ (" << n << ")</option>";
    h << "</select>";
    if (baseline)
        h << " &nbsp; <label><input type=\"checkbox\" id=\"changed\"> only cases that changed "
             "against the baseline</label>";
    h << " &nbsp; <span id=\"shown-count\" class=\"small\"></span></form>\n";
}

void baseline_summary(std::ostringstream& h, const BaselineInfo& b) {
    if (!b.present) return;
    h << "<p class=\"baseline\">Compared with the baseline run in <code>" << esc(b.dir)
      << "</code> (created " << esc(b.created_utc) << ", Specula " << esc(b.specula_version)
      << "): <b>" << b.regressed << " regressed</b>, " << b.improved
      << " improved. A case regresses when its status gets worse or a thresholded metric grows "
         "by more than "
      << num(100 * b.tolerance) << "&nbsp;% of its threshold.";
    if (!b.missing.empty()) {
        h << " Not in this run:";
        for (std::size_t i = 0; i < b.missing.size(); ++i)
            h << (i ? ", " : " ") << esc(b.missing[i]);
        h << ".";
    }
    h << "</p>\n";
}

}  // namespace

std::string report_html(const ReportMeta& meta, const std::vector<CaseReport>& cases) {
    int pass = 0, fail = 0, error = 0;
    for (const auto& c : cases) {
        pass += c.status == "pass";
        fail += c.status == "fail";
        error += c.status == "error";
    }
    const std::vector<const CaseReport*> order = report_order(cases);
    const std::vector<std::string> ids = section_ids(order);

    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      << "<title>Specula validation report</title>\n<style>" << kReportCss
      << "</style></head>\n<body>\n"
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
    if (meta.run.present) {
        const RunInfo& run = meta.run;
        h << "<tr><td>Run</td><td>"
          << (run.shard.whole() ? "all " : "shard " + run.shard.str() + ": ") << cases.size()
          << " of " << run.selection.size() << " selected cases"
          << (run.specialize ? "" : ", --no-specialize")
          << (run.update_references ? ", --update-references" : "")
          << (run.interrupted ? "; <strong>interrupted</strong>: only the cases that finished" : "")
          << "; suite digest " << esc(run.suite_digest) << "</td></tr>";
    }
    h << "</table>\n";
    baseline_summary(h, meta.baseline);
    filters(h, cases, meta.baseline.present);
    // One line per case, in the same order as the sections, each linking to its section.
    h << "<table class=\"index\"><tr><th>case</th><th>status</th><th title=\"the worst "
         "thresholded metric as a share of its threshold; over 100 % fails\">margin</th>"
      << (meta.baseline.present ? "<th>vs baseline</th>" : "")
      << "<th>mean |a-b| vs POV-Ray</th><th title=\"the larger of the two comparisons, "
         "vs POV-Ray and vs the reference\">share of pixels off by &gt; 1/255, worst "
         "pair</th>"
         "<th>mean |a-b| vs reference</th><th>native s</th><th>POV-Ray s</th></tr>";
    auto metric = [](const Comparison& cmp, double Metrics::*m) {
        return cmp.present ? num(cmp.metrics.*m) : std::string("-");
    };
    // The pair that fails is the one to see: a case off against its reference alone must not
    // show 0 here.
    auto worst = [](const CaseReport& c, double Metrics::*m) {
        double w = std::numeric_limits<double>::quiet_NaN();
        for (const Comparison* cmp : {&c.native_vs_povray, &c.native_vs_reference})
            if (cmp->present && !(cmp->metrics.*m <= w)) w = cmp->metrics.*m;
        return std::isnan(w) ? std::string("-") : num(w);
    };
    for (std::size_t i = 0; i < order.size(); ++i) {
        const CaseReport* c = order[i];
        const std::string st = esc(c->status);
        h << "<tr data-case data-status=\"" << st << "\" data-family=\""
          << esc(case_family(c->name)) << "\" data-change=\"" << esc(c->baseline.change)
          << "\"><td><a href=\"#" << ids[i] << "\">" << esc(c->name) << "</a></td><td class=\""
          << st << "\">" << st << "</td><td class=\"margin\">" << percent(case_margin(*c))
          << "</td>";
        if (meta.baseline.present)
            h << "<td class=\"" << esc(c->baseline.change) << "\">" << esc(c->baseline.change)
              << "</td>";
        h << "<td>" << metric(c->native_vs_povray, &Metrics::mean_abs) << "</td><td>"
          << worst(*c, &Metrics::frac_over_1_255) << "</td><td>"
          << metric(c->native_vs_reference, &Metrics::mean_abs) << "</td><td>" << num(c->native_s)
          << "</td><td>" << num(c->povray_s) << "</td></tr>";
    }
    h << "</table>\n";
    for (std::size_t i = 0; i < order.size(); ++i)
        case_section(h, *order[i], ids[i]);
    h << "<script>" << kReportJs << "</script>\n</body></html>\n";
    return h.str();
}

}  // namespace specula
