// SPDX-License-Identifier: Apache-2.0
// SummedAreaTable: choosing and building the exact-code or mean-offset sums, and splitting
// (u, v) rectangles into weighted texel rectangles by wrap mode.
#include "imaging/summed_area.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace specula {

namespace {

// 16-bit codes: value = k / 65535, the normalisation OIIO applies to uint16 files.
constexpr double kCodeScale = 65535.0;
// How far (relative) a float may sit from k / 65535 and still be read as code k: 4 ulps of a
// float, room for conversions that multiply by a rounded 1 / 65535 instead of dividing.
constexpr double kCodeTolerance = 0x1p-22;

// The code of `v`, or -1 when `v` is not one.
double code_of(float v) {
    const double d = v;
    if (!(d >= 0.0 && d <= 1.0 + kCodeTolerance)) return -1.0;
    const double k = std::nearbyint(d * kCodeScale);
    if (k > kCodeScale) return -1.0;
    return std::abs(d - k / kCodeScale) <= kCodeTolerance * (k / kCodeScale) ? k : -1.0;
}

// Texels [lo, hi) of one axis, each weighing `weight` of its full extent.
struct Segment {
    int lo, hi;
    double weight;
};

// The segments covering [a, b) with 0 <= a < b <= n, without wrapping: whole texels inside,
// fractions of the one or two texels it cuts.
void add_span(double a, double b, std::vector<Segment>& out) {
    const int ia = int(std::floor(a)), ib = int(std::floor(b));
    if (ia == ib) {
        out.push_back({ia, ia + 1, b - a});
        return;
    }
    int first = ia;
    if (a > ia) {
        out.push_back({ia, ia + 1, ia + 1 - a});
        first = ia + 1;
    }
    if (first < ib) out.push_back({first, ib, 1.0});
    if (b > ib) out.push_back({ib, ib + 1, b - ib});
}

// The segments of the interval [a, b) in texels of an axis of n, folded by `wrap`; `length`
// receives the interval's length, the divisor of the average (1 for a point).
std::vector<Segment> axis_segments(double a, double b, int n, Wrap wrap, double& length) {
    std::vector<Segment> out;
    if (!std::isfinite(a) || !std::isfinite(b)) {
        out.push_back({0, n, 1.0});
        length = n;
        return out;
    }
    if (!(b > a)) {
        const int i = wrap_index(int(std::floor(wrap_coordinate(a / n, wrap) * n)), n, wrap);
        out.push_back({i, i + 1, 1.0});
        length = 1.0;
        return out;
    }
    length = b - a;
    if (wrap == Wrap::repeat) {
        const double periods = std::floor(length / n);
        if (periods > 0) out.push_back({0, n, periods});
        const double rest = length - periods * n;
        const double start = a - std::floor(a / n) * n;  // in [0, n)
        if (rest > 0) {
            if (start + rest <= n) {
                add_span(start, start + rest, out);
            } else {
                add_span(start, n, out);
                add_span(0.0, start + rest - n, out);
            }
        }
        return out;
    }
    if (a < 0) out.push_back({0, 1, std::min(b, 0.0) - a});  // left of the image: texel 0
    if (b > n) out.push_back({n - 1, n, b - std::max(a, double(n))});
    const double lo = std::max(a, 0.0), hi = std::min(b, double(n));
    if (hi > lo) add_span(lo, hi, out);
    return out;
}

}  // namespace

SummedAreaTable::SummedAreaTable(const float* texels, int width, int height, int channels,
                                 Storage storage)
    : width_(width), height_(height), channels_(channels), storage_(storage) {
    if (!texels || width <= 0 || height <= 0 || channels <= 0)
        throw std::invalid_argument("SummedAreaTable: expected a non-null " +
                                    std::to_string(width) + "x" + std::to_string(height) + "x" +
                                    std::to_string(channels) + " image with positive sizes");
    const std::size_t count = std::size_t(width) * height * channels;
    bool codes = storage != Storage::double_offset;
    for (std::size_t i = 0; i < count; ++i) {
        if (!std::isfinite(texels[i]))
            throw std::invalid_argument("SummedAreaTable: value " + std::to_string(i) +
                                        " is not finite; expected finite texels");
        if (codes && code_of(texels[i]) < 0) {
            if (storage == Storage::exact_codes)
                throw std::invalid_argument("SummedAreaTable: value " + std::to_string(i) + " (" +
                                            std::to_string(texels[i]) +
                                            ") is not a 16-bit code k / 65535; expected "
                                            "exact_codes only for integer-valued textures");
            codes = false;
        }
    }
    storage_ = codes ? Storage::exact_codes : Storage::double_offset;
    const std::size_t entries = std::size_t(width + 1) * (height + 1) * channels;
    const int c = channels;
    if (codes) {
        codes_.assign(entries, 0);
        std::vector<std::uint64_t> row(c);
        for (int y = 0; y < height; ++y) {
            std::fill(row.begin(), row.end(), 0);
            for (int x = 0; x < width; ++x)
                for (int k = 0; k < c; ++k) {
                    row[k] += std::uint64_t(code_of(texels[(std::size_t(y) * width + x) * c + k]));
                    codes_[at(x + 1, y + 1, k)] = codes_[at(x + 1, y, k)] + row[k];
                }
        }
        return;
    }
    // Any constant offset gives the same exact sums; the mean keeps the corners smallest.
    means_.assign(c, 0.0);
    for (int y = 0; y < height; ++y) {
        std::vector<double> row(c, 0.0);  // per row first, so that the total adds h partials
        for (int x = 0; x < width; ++x)
            for (int k = 0; k < c; ++k)
                row[k] += texels[(std::size_t(y) * width + x) * c + k];
        for (int k = 0; k < c; ++k)
            means_[k] += row[k];
    }
    for (double& m : means_)
        m /= double(width) * height;
    offset_sums_.assign(entries, 0.0);
    std::vector<double> row(c);
    for (int y = 0; y < height; ++y) {
        std::fill(row.begin(), row.end(), 0.0);
        for (int x = 0; x < width; ++x)
            for (int k = 0; k < c; ++k) {
                row[k] += double(texels[(std::size_t(y) * width + x) * c + k]) - means_[k];
                offset_sums_[at(x + 1, y + 1, k)] = offset_sums_[at(x + 1, y, k)] + row[k];
            }
    }
}

std::size_t SummedAreaTable::bytes() const {
    return codes_.size() * sizeof(std::uint64_t) + offset_sums_.size() * sizeof(double) +
           means_.size() * sizeof(double);
}

double SummedAreaTable::box_sum(int x0, int y0, int x1, int y1, int c) const {
    if (storage_ == Storage::exact_codes) {
        // Unsigned wrap-around makes the four-corner difference exact in any order.
        const std::uint64_t s = codes_[at(x1, y1, c)] - codes_[at(x0, y1, c)] -
                                codes_[at(x1, y0, c)] + codes_[at(x0, y0, c)];
        return double(s) / kCodeScale;
    }
    const double s = (offset_sums_[at(x1, y1, c)] - offset_sums_[at(x0, y1, c)]) -
                     (offset_sums_[at(x1, y0, c)] - offset_sums_[at(x0, y0, c)]);
    return s + means_[c] * (double(x1 - x0) * double(y1 - y0));
}

void SummedAreaTable::box_average(int x0, int y0, int x1, int y1, double* out) const {
    const auto clamp_axis = [](int& lo, int& hi, int n) {
        lo = std::clamp(lo, 0, n);
        hi = std::clamp(hi, 0, n);
        if (hi <= lo) {
            lo = std::min(lo, n - 1);
            hi = lo + 1;
        }
    };
    clamp_axis(x0, x1, width_);
    clamp_axis(y0, y1, height_);
    const double area = double(x1 - x0) * double(y1 - y0);
    for (int c = 0; c < channels_; ++c)
        out[c] = box_sum(x0, y0, x1, y1, c) / area;
}

void SummedAreaTable::box_average_uv(double u0, double v0, double u1, double v1, Wrap wrap,
                                     double* out) const {
    double width = 0.0, height = 0.0;
    const auto xs = axis_segments(u0 * width_, u1 * width_, width_, wrap, width);
    const auto ys = axis_segments(v0 * height_, v1 * height_, height_, wrap, height);
    for (int c = 0; c < channels_; ++c) {
        double sum = 0.0;
        for (const Segment& y : ys)
            for (const Segment& x : xs)
                sum += x.weight * y.weight * box_sum(x.lo, y.lo, x.hi, y.hi, c);
        out[c] = sum / (width * height);
    }
}

}  // namespace specula
