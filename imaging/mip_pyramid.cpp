// SPDX-License-Identifier: Apache-2.0
// MipPyramid: exact area-weighted halving (separable, in double) and the bilinear and
// trilinear lookups.
#include "imaging/mip_pyramid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace specula {

namespace {

struct Tap {
    int index;
    double weight;
};

// For each of the m output texels of an axis of n source texels, the source texels it covers
// and their weights. Measured in units of 1/m of a source texel, output i covers
// [i * n, (i + 1) * n) and source j covers [j * m, (j + 1) * m), so the overlaps are integers
// and the weights exact ratios: no stray 1e-17 weight on a texel just outside the footprint.
std::vector<std::vector<Tap>> box_taps(int n, int m) {
    std::vector<std::vector<Tap>> taps(m);
    for (int i = 0; i < m; ++i) {
        const std::int64_t lo = std::int64_t(i) * n, hi = std::int64_t(i + 1) * n;
        for (std::int64_t j = lo / m; j * m < hi; ++j) {
            const std::int64_t overlap = std::min(hi, (j + 1) * m) - std::max(lo, j * m);
            if (overlap > 0) taps[i].push_back({int(j), double(overlap) / double(n)});
        }
    }
    return taps;
}

// The next level of `src`: horizontal pass into double, vertical pass into float.
std::vector<float> halve(const MipLevel& src, int w, int h) {
    const int c = src.channels;
    const auto tx = box_taps(src.width, w);
    const auto ty = box_taps(src.height, h);
    std::vector<double> rows(std::size_t(w) * src.height * c, 0.0);
    for (int y = 0; y < src.height; ++y)
        for (int x = 0; x < w; ++x) {
            double* dst = rows.data() + (std::size_t(y) * w + x) * c;
            for (const Tap& t : tx[x]) {
                const float* p = src.texel(t.index, y);
                for (int k = 0; k < c; ++k)
                    dst[k] += t.weight * p[k];
            }
        }
    std::vector<float> out(std::size_t(w) * h * c);
    std::vector<double> acc(c);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::fill(acc.begin(), acc.end(), 0.0);
            for (const Tap& t : ty[y]) {
                const double* p = rows.data() + (std::size_t(t.index) * w + x) * c;
                for (int k = 0; k < c; ++k)
                    acc[k] += t.weight * p[k];
            }
            float* dst = out.data() + (std::size_t(y) * w + x) * c;
            for (int k = 0; k < c; ++k)
                dst[k] = float(acc[k]);
        }
    return out;
}

void bilinear(const MipLevel& l, double u, double v, Wrap wrap, float* out) {
    // Texel centres sit at +0.5, so the texel to the left of s is floor(s - 0.5).
    const double s = wrap_coordinate(u, wrap) * l.width - 0.5;
    const double t = wrap_coordinate(v, wrap) * l.height - 0.5;
    const double fs = std::floor(s), ft = std::floor(t);
    const double a = s - fs, b = t - ft;
    const int x0 = wrap_index(int(fs), l.width, wrap), x1 = wrap_index(int(fs) + 1, l.width, wrap);
    const int y0 = wrap_index(int(ft), l.height, wrap);
    const int y1 = wrap_index(int(ft) + 1, l.height, wrap);
    const float *p00 = l.texel(x0, y0), *p10 = l.texel(x1, y0);
    const float *p01 = l.texel(x0, y1), *p11 = l.texel(x1, y1);
    for (int k = 0; k < l.channels; ++k)
        out[k] = float((1.0 - b) * ((1.0 - a) * p00[k] + a * p10[k]) +
                       b * ((1.0 - a) * p01[k] + a * p11[k]));
}

}  // namespace

MipPyramid::MipPyramid(const float* level0, int width, int height, int channels)
    : level0_(level0), width_(width), height_(height), channels_(channels) {
    if (!level0 || width <= 0 || height <= 0 || channels <= 0)
        throw std::invalid_argument("MipPyramid: expected a non-null " + std::to_string(width) +
                                    "x" + std::to_string(height) + "x" + std::to_string(channels) +
                                    " image with positive sizes");
    MipLevel prev = level(0);
    while (prev.width > 1 || prev.height > 1) {
        const int w = std::max(1, prev.width / 2), h = std::max(1, prev.height / 2);
        levels_.push_back({halve(prev, w, h), w, h});
        prev = level(levels() - 1);
    }
}

MipLevel MipPyramid::level(int k) const {
    if (k < 0 || k >= levels())
        throw std::out_of_range("MipPyramid::level(" + std::to_string(k) + "): expected 0 to " +
                                std::to_string(levels() - 1));
    if (k == 0) return {level0_, width_, height_, channels_};
    const Owned& l = levels_[k - 1];
    return {l.texels.data(), l.width, l.height, channels_};
}

std::size_t MipPyramid::bytes() const {
    std::size_t total = 0;
    for (const Owned& l : levels_)
        total += l.texels.size() * sizeof(float);
    return total;
}

double MipPyramid::lod_for_footprint(double du_texels, double dv_texels) const {
    const double last = levels() - 1;
    if (!std::isfinite(du_texels) || !std::isfinite(dv_texels)) return last;
    const double longer = std::max(std::abs(du_texels), std::abs(dv_texels));
    if (longer <= 0.0) return 0.0;  // log2(0) = -inf: magnification, level 0
    return std::clamp(std::log2(longer), 0.0, last);
}

void MipPyramid::sample_bilinear(int k, double u, double v, Wrap wrap, float* out) const {
    bilinear(level(std::clamp(k, 0, levels() - 1)), u, v, wrap, out);
}

void MipPyramid::sample_trilinear(double u, double v, double lod, Wrap wrap, float* out) const {
    const int last = levels() - 1;
    lod = std::isnan(lod) ? last : std::clamp(lod, 0.0, double(last));
    const int k = int(std::floor(lod));
    const double f = lod - k;
    bilinear(level(k), u, v, wrap, out);
    if (f == 0.0 || k == last) return;  // an integer lod is exactly one level
    float next[16];
    std::vector<float> wide;  // more than 16 channels: rare, so the heap only then
    float* b = next;
    if (channels_ > 16) {
        wide.resize(channels_);
        b = wide.data();
    }
    bilinear(level(k + 1), u, v, wrap, b);
    for (int c = 0; c < channels_; ++c)
        out[c] = float((1.0 - f) * out[c] + f * b[c]);
}

}  // namespace specula
