// SPDX-License-Identifier: Apache-2.0
#include "validation/thresholds.h"

#include <sstream>

#include "imaging/error.h"
#include "validation/metrics.h"

namespace specula {

namespace {

[[noreturn]] void bad(const std::string& file, const std::string& ptr, const std::string& what) {
    throw InputError(file + ": " + ptr + ": " + what);
}

// Half a pair is a mistake, not a request for a default: the missing key is named.
void check_pair(const nlohmann::json& j, const std::string& file, const std::string& ptr,
                const char* first, const char* second) {
    if (j.contains(first) == j.contains(second)) return;
    const char* missing = j.contains(first) ? second : first;
    bad(file, ptr + "/" + missing,
        std::string("missing: ") + first + " and " + second + " are given together");
}

}  // namespace

Thresholds read_thresholds(const nlohmann::json& j, const std::string& file,
                           const std::string& ptr) {
    Thresholds t;
    if (!j.is_object()) bad(file, ptr, "expected an object");
    for (const auto& [k, v] : j.items()) {
        const std::string at = ptr + "/" + k;
        double* limit = k == "max_mean_abs"          ? &t.max_mean_abs
                        : k == "max_frac_over_1_255" ? &t.max_frac_over_1_255
                        : k == "max_mean_difference" ? &t.max_mean_difference
                        : k == "max_std_ratio_error" ? &t.max_std_ratio_error
                                                     : nullptr;
        if (k == "reason") {
            if (!v.is_string()) bad(file, at, "expected a string");
            t.reason = v.get<std::string>();
        } else if (limit) {
            if (!v.is_number() || v.get<double>() < 0) bad(file, at, "expected a number >= 0");
            *limit = v.get<double>();
        } else {
            bad(file, at,
                "unknown key (expected max_mean_abs, max_frac_over_1_255, max_mean_difference, "
                "max_std_ratio_error, reason)");
        }
    }
    check_pair(j, file, ptr, "max_mean_abs", "max_frac_over_1_255");
    check_pair(j, file, ptr, "max_mean_difference", "max_std_ratio_error");
    t.pixelwise = j.contains("max_mean_abs");
    t.statistical = j.contains("max_mean_difference");
    if (!t.pixelwise && !t.statistical)
        bad(file, ptr,
            "expected max_mean_abs and max_frac_over_1_255 (pixel-wise), max_mean_difference "
            "and max_std_ratio_error (statistical), or both pairs");
    if (t.reason.empty()) bad(file, ptr + "/reason", "every threshold needs a reason");
    return t;
}

void measure_comparison(Comparison& cmp, const Image& a, const Image& other,
                        const ColorManager& cm) {
    cmp.metrics = compare_images(a, other, cm);
    cmp.statistics = cmp.thresholds.statistical ? image_statistics(a, other) : ImageStatistics{};
}

std::string judge_comparison(Comparison& cmp, const std::string& what) {
    const Metrics& m = cmp.metrics;
    const ImageStatistics& s = cmp.statistics;
    const Thresholds& t = cmp.thresholds;
    // Written as "value <= limit" so that a NaN fails.
    const bool pixel_ok = !t.pixelwise || (m.mean_abs <= t.max_mean_abs &&
                                           m.frac_over_1_255 <= t.max_frac_over_1_255);
    const bool stats_ok = !t.statistical || (s.mean_difference <= t.max_mean_difference &&
                                             s.std_ratio_error <= t.max_std_ratio_error);
    cmp.pass = m.nonfinite == 0 && pixel_ok && stats_ok;
    if (cmp.pass) return "";
    std::ostringstream out;
    out << what << ":";
    const char* sep = " ";
    if (t.pixelwise) {
        out << sep << "mean_abs " << m.mean_abs << " (max " << t.max_mean_abs
            << "), frac_over_1_255 " << m.frac_over_1_255 << " (max " << t.max_frac_over_1_255
            << ")";
        sep = ", ";
    }
    if (t.statistical)
        out << sep << "mean_difference " << s.mean_difference << " (max " << t.max_mean_difference
            << "), std_ratio_error " << s.std_ratio_error << " (max " << t.max_std_ratio_error
            << ")";
    if (m.nonfinite) out << ", " << m.nonfinite << " non-finite pixels";
    return out.str();
}

}  // namespace specula
