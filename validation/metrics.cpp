// SPDX-License-Identifier: Apache-2.0
// compare_images, image_statistics, heatmap and the JSON forms of Metrics and ImageStatistics.
#include "validation/metrics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "imaging/error.h"
#include "imaging/image_io.h"
#include "validation/ciede2000.h"

namespace specula {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string size_of(const Image& img) {
    return std::to_string(img.width) + "x" + std::to_string(img.height);
}

void check_same_size(const Image& a, const Image& b, const char* what) {
    if (a.width != b.width || a.height != b.height || a.rgb.size() != b.rgb.size())
        throw InputError(std::string(what) + ": images differ in size: " + size_of(a) + " and " +
                         size_of(b));
}

bool finite_pixel(const Image& img, std::size_t i) {
    return std::isfinite(img.rgb[i]) && std::isfinite(img.rgb[i + 1]) &&
           std::isfinite(img.rgb[i + 2]);
}

// XYZ of what the sRGB display shows: the display transform is sRGB-encoded Rec.709 without
// tone mapping, so the displayed linear colour is the input clamped to [0, 1] per channel;
// OCIO then takes it to CIE XYZ (D65). Empty when the config has no XYZ interchange role.
constexpr const char* kXyzSpace = "cie_xyz_d65_interchange";

Image displayed_xyz(const Image& img, const ColorManager& cm) {
    Image out = img;
    for (float& v : out.rgb)
        v = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f;
    cm.convert(out, "scene_linear", kXyzSpace);
    return out;
}

glm::dvec3 at(const Image& img, std::size_t i) {
    return {img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]};
}

}  // namespace

Metrics compare_images(const Image& a, const Image& b, const ColorManager& cm) {
    check_same_size(a, b, "compare_images");
    Metrics m;
    const std::size_t npix = std::size_t(a.width) * a.height;
    if (npix == 0) return m;

    const Image da = cm.to_display(a), db = cm.to_display(b);
    const bool with_de = cm.has_space(kXyzSpace);
    Image xa, xb, xwhite(1, 1);
    glm::dvec3 white(1.0);
    if (with_de) {
        xa = displayed_xyz(a, cm);
        xb = displayed_xyz(b, cm);
        xwhite.set(0, 0, glm::vec3(1.0f));
        white = at(displayed_xyz(xwhite, cm), 0);
    }
    double sum_abs = 0, sum_sq = 0, peak = 1, sum_de = 0;
    std::size_t over = 0;
    bool have_max = false;
    std::vector<double> de;  // per finite pixel, for the percentile
    de.reserve(npix);
    for (std::size_t p = 0; p < npix; ++p) {
        const std::size_t i = 3 * p;
        const int x = int(p % a.width), y = int(p / a.width);
        if (!finite_pixel(a, i) || !finite_pixel(b, i)) {
            if (m.nonfinite++ == 0) m.max_x = x, m.max_y = y;
            ++over;
            continue;
        }
        bool pixel_over = false;
        for (std::size_t c = i; c < i + 3; ++c) {
            const double d = std::abs(double(a.rgb[c]) - double(b.rgb[c]));
            sum_abs += d;
            sum_sq += d * d;
            peak = std::max({peak, std::abs(double(a.rgb[c])), std::abs(double(b.rgb[c]))});
            if (!have_max || d > m.max_abs) {
                m.max_abs = d;
                have_max = true;
                if (m.nonfinite == 0) m.max_x = x, m.max_y = y;
            }
            if (std::abs(int(quantize_8bit(da.rgb[c])) - int(quantize_8bit(db.rgb[c]))) > 1)
                pixel_over = true;
        }
        if (pixel_over) ++over;
        if (!with_de) continue;
        de.push_back(ciede2000(xyz_to_lab(at(xa, i), white), xyz_to_lab(at(xb, i), white)));
        sum_de += de.back();
        m.de2000_max = std::max(m.de2000_max, de.back());
    }
    m.frac_over_1_255 = double(over) / double(npix);
    if (!with_de) {
        // The config cannot say what XYZ is: no perceptual figure rather than a guessed one.
        m.de2000_mean = m.de2000_p95 = m.de2000_max = std::numeric_limits<double>::quiet_NaN();
    }
    if (!de.empty()) {
        m.de2000_mean = sum_de / double(de.size());
        // Nearest rank: the smallest value with at least 95 % of the pixels at or below it,
        // rank ceil(0.95 n) counted from 1; integer arithmetic avoids 0.95 * n rounding up
        // past an exact integer.
        const std::size_t rank = (95 * de.size() + 99) / 100;
        const auto nth = de.begin() + std::ptrdiff_t(rank - 1);
        std::nth_element(de.begin(), nth, de.end());
        m.de2000_p95 = *nth;
    }
    if (m.nonfinite > 0) {
        m.mean_abs = m.max_abs = m.rmse = kInf;
        m.psnr = -kInf;
        return m;
    }
    const double nvalues = 3.0 * double(npix);
    m.mean_abs = sum_abs / nvalues;
    m.rmse = std::sqrt(sum_sq / nvalues);
    m.psnr = m.rmse == 0 ? kInf : 20.0 * std::log10(peak / m.rmse);
    return m;
}

ImageStatistics image_statistics(const Image& a, const Image& b) {
    check_same_size(a, b, "image_statistics");
    ImageStatistics s;
    const std::size_t npix = std::size_t(a.width) * a.height;
    if (npix == 0) return s;
    bool finite = true;
    // Two passes (mean, then squared deviations from it): one-pass sums of squares lose the
    // small variance of a noisy but bright image to cancellation.
    auto channel = [&](const Image& img, int c, double& mean, double& sd) {
        double sum = 0;
        for (std::size_t p = 0; p < npix; ++p) {
            const float v = img.rgb[3 * p + std::size_t(c)];
            finite = finite && std::isfinite(v);
            sum += double(v);
        }
        mean = sum / double(npix);
        double sq = 0;
        for (std::size_t p = 0; p < npix; ++p) {
            const double d = double(img.rgb[3 * p + std::size_t(c)]) - mean;
            sq += d * d;
        }
        sd = std::sqrt(sq / double(npix));
    };
    for (int c = 0; c < 3; ++c) {
        const auto k = std::size_t(c);
        channel(a, c, s.mean_a[k], s.std_a[k]);
        channel(b, c, s.mean_b[k], s.std_b[k]);
        s.mean_difference = std::max(s.mean_difference, std::abs(s.mean_a[k] - s.mean_b[k]));
        const double ratio_error = s.std_b[k] > 0    ? std::abs(s.std_a[k] / s.std_b[k] - 1)
                                   : s.std_a[k] == 0 ? 0.0
                                                     : kInf;
        s.std_ratio_error = std::max(s.std_ratio_error, ratio_error);
    }
    if (!finite) s.mean_difference = s.std_ratio_error = kInf;
    return s;
}

Image heatmap(const Image& a, const Image& b, double full_scale) {
    check_same_size(a, b, "heatmap");
    if (!(full_scale > 0)) throw InputError("heatmap: full_scale must be > 0");
    // Display-encoded stops; blue for small errors so that "tiny but non-zero" is visible
    // against the black of "exactly equal".
    struct Stop {
        double t;
        std::array<float, 3> c;
    };
    static constexpr std::array<Stop, 6> kRamp = {{{0.0, {0.0f, 0.0f, 0.25f}},
                                                   {0.2, {0.0f, 0.2f, 1.0f}},
                                                   {0.45, {0.0f, 0.8f, 0.2f}},
                                                   {0.65, {1.0f, 1.0f, 0.0f}},
                                                   {0.85, {1.0f, 0.0f, 0.0f}},
                                                   {1.0, {1.0f, 1.0f, 1.0f}}}};
    Image out(a.width, a.height);
    for (std::size_t i = 0; i < out.rgb.size(); i += 3) {
        std::array<float, 3> c{0, 0, 0};
        if (!finite_pixel(a, i) || !finite_pixel(b, i)) {
            c = {1.0f, 0.0f, 1.0f};
        } else {
            double d = 0;
            for (std::size_t k = i; k < i + 3; ++k)
                d = std::max(d, std::abs(double(a.rgb[k]) - double(b.rgb[k])));
            if (d > 0) {
                const double t = std::min(d / full_scale, 1.0);
                std::size_t s = 1;
                while (s + 1 < kRamp.size() && kRamp[s].t < t)
                    ++s;
                const double w = (t - kRamp[s - 1].t) / (kRamp[s].t - kRamp[s - 1].t);
                for (int k = 0; k < 3; ++k)
                    c[k] = float((1 - w) * kRamp[s - 1].c[k] + w * kRamp[s].c[k]);
            }
        }
        std::copy(c.begin(), c.end(), out.rgb.begin() + std::ptrdiff_t(i));
    }
    return out;
}

nlohmann::json to_json(const Metrics& m) {
    auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
    return {{"mean_abs", num(m.mean_abs)},
            {"max_abs", num(m.max_abs)},
            {"rmse", num(m.rmse)},
            {"psnr", num(m.psnr)},
            {"frac_over_1_255", num(m.frac_over_1_255)},
            {"nonfinite", m.nonfinite},
            {"max_x", m.max_x},
            {"max_y", m.max_y},
            {"de2000_mean", num(m.de2000_mean)},
            {"de2000_p95", num(m.de2000_p95)},
            {"de2000_max", num(m.de2000_max)}};
}

nlohmann::json to_json(const ImageStatistics& s) {
    auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
    auto rgb = [&](const std::array<double, 3>& v) {
        return nlohmann::json::array({num(v[0]), num(v[1]), num(v[2])});
    };
    return {{"mean_a", rgb(s.mean_a)},
            {"std_a", rgb(s.std_a)},
            {"mean_b", rgb(s.mean_b)},
            {"std_b", rgb(s.std_b)},
            {"mean_difference", num(s.mean_difference)},
            {"std_ratio_error", num(s.std_ratio_error)}};
}

}  // namespace specula
