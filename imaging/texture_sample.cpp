// SPDX-License-Identifier: Apache-2.0
#include "imaging/texture_sample.h"

#include <algorithm>
#include <cmath>

namespace specula {
namespace {

// Texel (ix, iy), folded into the image, added to `sum` with weight `w` (three channels).
void add_texel(const Texture& tex, int ix, int iy, Wrap wrap, double w, double sum[3]) {
    const float* t = tex.texel(wrap_index(ix, tex.width, wrap), wrap_index(iy, tex.height, wrap));
    for (int c = 0; c < 3; ++c)
        sum[c] += w * double(t[c]);
}

// POV-Ray truncates with (int); its coordinates are never negative here, so floor would do,
// but truncation is what it does.
int trunc_int(double x) {
    return int(x);
}

void nearest(const Texture& tex, double x, double y, Wrap wrap, double rgb[3]) {
    rgb[0] = rgb[1] = rgb[2] = 0.0;
    add_texel(tex, trunc_int(x), trunc_int(y), wrap, 1.0, rgb);
}

// POV-Ray's Interp with bilinear weights: the texels (ix, iy), (ix-1, iy), (ix, iy-1) and
// (ix-1, iy-1) of the point shifted by half a texel, weights pq, (1-p)q, p(1-q), (1-p)(1-q).
void bilinear(const Texture& tex, double x, double y, Wrap wrap, double rgb[3]) {
    const double xs = x + 0.5, ys = y + 0.5;
    const int ix = trunc_int(xs), iy = trunc_int(ys);
    const double p = xs - ix, q = ys - iy;
    rgb[0] = rgb[1] = rgb[2] = 0.0;
    add_texel(tex, ix, iy, wrap, p * q, rgb);
    add_texel(tex, ix - 1, iy, wrap, (1 - p) * q, rgb);
    add_texel(tex, ix, iy - 1, wrap, p * (1 - q), rgb);
    add_texel(tex, ix - 1, iy - 1, wrap, (1 - p) * (1 - q), rgb);
}

void bicubic(const Texture& tex, double x, double y, Wrap wrap, double rgb[3]) {
    const double xs = x + 0.5, ys = y + 0.5;
    const int ix = trunc_int(xs), iy = trunc_int(ys);
    double wx[4], wy[4];
    cubic_weights(xs - ix, wx);
    cubic_weights(ys - iy, wy);
    rgb[0] = rgb[1] = rgb[2] = 0.0;
    // POV-Ray's loop order (x outer, y inner), so the double sums round as its do.
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            add_texel(tex, ix + i - 2, iy + j - 2, wrap, wx[i] * wy[j], rgb);
}

void trilinear(const MipPyramid& mips, double u, double v, double lod, Wrap wrap, double rgb[3]) {
    float px[4];
    mips.sample_trilinear(u, v, lod, wrap, px);
    for (int c = 0; c < 3; ++c)
        rgb[c] = px[c];
}

double length(double a, double b) {
    return std::sqrt(a * a + b * b);
}

void mipmap(const Texture& tex, const TexelFootprint& f, Wrap wrap, double rgb[3]) {
    const MipPyramid& mips = tex.mips();
    const double lod = mips.lod_for_footprint(length(f.dxdx, f.dydx), length(f.dxdy, f.dydy));
    trilinear(mips, f.x / tex.width, f.y / tex.height, lod, wrap, rgb);
}

// The classic anisotropic approximation (as GPUs do it): probes spaced along the longer
// footprint axis, each one trilinear at the level of the shorter axis (or of the longer axis
// over the probe count, when the anisotropy exceeds kMaxAnisotropy).
void anisotropic(const Texture& tex, const TexelFootprint& f, Wrap wrap, double rgb[3]) {
    const MipPyramid& mips = tex.mips();
    double ax = f.dxdx, ay = f.dydx;
    double major = length(f.dxdx, f.dydx), minor = length(f.dxdy, f.dydy);
    if (minor > major) {
        std::swap(major, minor);
        ax = f.dxdy;
        ay = f.dydy;
    }
    if (!std::isfinite(major)) return mipmap(tex, f, wrap, rgb);
    int n = 1;
    if (major > 0)
        n = minor > 0 ? int(std::min(std::ceil(major / minor), double(kMaxAnisotropy)))
                      : kMaxAnisotropy;
    const double width = std::max(minor, major / n);
    const double lod = mips.lod_for_footprint(width, width);
    rgb[0] = rgb[1] = rgb[2] = 0.0;
    for (int i = 0; i < n; ++i) {
        const double s = (i + 0.5) / n - 0.5;
        double one[3];
        trilinear(mips, (f.x + s * ax) / tex.width, (f.y + s * ay) / tex.height, lod, wrap, one);
        for (int c = 0; c < 3; ++c)
            rgb[c] += one[c] / n;
    }
}

// The bounding box of the pixel's footprint (the parallelogram of half a pixel step either
// way), at least one texel wide: a one-texel box at a fractional position is exactly the
// bilinear interpolation of the texels it overlaps, so magnification stays smooth.
void summed_area(const Texture& tex, const TexelFootprint& f, Wrap wrap, double rgb[3]) {
    const double ex = std::max(0.5, 0.5 * (std::abs(f.dxdx) + std::abs(f.dxdy)));
    const double ey = std::max(0.5, 0.5 * (std::abs(f.dydx) + std::abs(f.dydy)));
    double px[4];
    tex.summed_area().box_average_uv((f.x - ex) / tex.width, (f.y - ey) / tex.height,
                                     (f.x + ex) / tex.width, (f.y + ey) / tex.height, wrap, px);
    for (int c = 0; c < 3; ++c)
        rgb[c] = px[c];
}

}  // namespace

void cubic_weights(double p, double w[4]) {
    const double q = 1 - p;
    w[0] = -0.5 * p * q * q;
    w[1] = 0.5 * q * (q * (3 * p + 1) + 1);
    w[2] = 0.5 * p * (p * (3 * q + 1) + 1);
    w[3] = -0.5 * q * p * p;
}

void sample_texture(const Texture& tex, TextureFilter filter, const TexelFootprint& at, Wrap wrap,
                    double rgb[3]) {
    switch (filter) {
        case TextureFilter::nearest:
            return nearest(tex, at.x, at.y, wrap, rgb);
        case TextureFilter::bilinear:
            return bilinear(tex, at.x, at.y, wrap, rgb);
        case TextureFilter::bicubic:
            return bicubic(tex, at.x, at.y, wrap, rgb);
        case TextureFilter::mipmap:
            return mipmap(tex, at, wrap, rgb);
        case TextureFilter::anisotropic:
            return anisotropic(tex, at, wrap, rgb);
        case TextureFilter::sat:
            return summed_area(tex, at, wrap, rgb);
    }
}

TextureFilter texture_filter(const std::string& name) {
    for (int f = 0; f < int(std::size(kTextureFilterNames)); ++f)
        if (name == kTextureFilterNames[f]) return TextureFilter(f);
    return TextureFilter::nearest;
}

}  // namespace specula
