// SPDX-License-Identifier: Apache-2.0
// SummedAreaTable: running sums of a float texture (Crow, "Summed-area tables for texture
// mapping", SIGGRAPH 1984) giving the exact box average over any axis-aligned rectangle at a
// constant cost, both as a texture filter and as the ground truth for planar box footprints.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "imaging/texture_wrap.h"

namespace specula {

/// Per channel, S(x, y) = the sum of the texels [0, x) x [0, y), so that a rectangle's sum is
/// four reads. The table's corner grows to width * height times the mean, and a small box is
/// the difference of four nearly equal corners: in float a 1x1 box at 2048^2 is off by 0.12
/// (docs/textures.md, "Precision of the summed-area table"). The project requires every box
/// average of a 4096^2 16-bit texture to be within 1e-6 (relative) of the direct sum, so the
/// sums are stored as:
///
/// - `exact_codes`: when every value is a 16-bit code k / 65535 (within 4 float ulps; 8-bit
///   codes k / 255 are codes too, k * 257), the codes are summed in uint64. Every box sum is
///   then exact: the average is the codes' exact average with one rounding, within 2.4e-7 of
///   the float texels' own average, and a box of zeros is exactly 0. Sums up to 2^64 / 65535
///   texels, so any image the cache accepts.
/// - `double_offset`: otherwise (colour-converted or HDR texels), each channel's mean is
///   subtracted before summing in double (Hensley et al. 2005, "signed offset"), so the corners
///   stay near the random-walk size instead of width * height * mean. A box sum is then off by
///   a few ulps of the corners it reads: at most 1.2e-13 (relative) against long double sums
///   over 300 boxes, 1x1 to whole, of a random 4096^2 [0, 1] texture.
///
/// Both cost 8 bytes per channel per texel ((width + 1) * (height + 1) * channels entries):
/// twice the float texels, as against a third more for a MipPyramid. The source is not kept.
///
/// Rectangles and (u, v) follow MipPyramid: u along a row, v down the rows from row 0.
/// Immutable after construction, so any number of threads may query it at once.
class SummedAreaTable {
  public:
    enum class Storage {
        automatic,      // exact_codes when the values allow it, else double_offset
        exact_codes,    // throws std::invalid_argument when a value is not a 16-bit code
        double_offset,  // always, e.g. to compare the two
    };

    /// `texels` holds width * height * channels floats, row-major, channels interleaved; it is
    /// read during construction only. Throws std::invalid_argument for a non-positive size or
    /// channel count, a null source, or a non-finite value.
    SummedAreaTable(const float* texels, int width, int height, int channels,
                    Storage storage = Storage::automatic);

    int width() const { return width_; }
    int height() const { return height_; }
    int channels() const { return channels_; }
    /// The storage chosen: exact_codes or double_offset, never automatic.
    Storage storage() const { return storage_; }
    std::size_t bytes() const;

    /// The average of texels [x0, x1) x [y0, y1), per channel, into `out` (channels() values).
    /// The rectangle is clamped to the image; one that is empty after clamping reads the
    /// single column (row) nearest x0 (y0), a point sample rather than 0 / 0.
    void box_average(int x0, int y0, int x1, int y1, double* out) const;

    /// The average over [u0, u1) x [v0, v1) in texture coordinates (the image is [0, 1)^2) of
    /// the texture as piecewise-constant texels, so fractional corners weigh the texels they
    /// cut by the area covered (exact, not a rounded rectangle). `repeat` tiles the image: a
    /// rectangle across an edge is split into the pieces inside it, and whole periods add the
    /// whole image. `clamp` extends the edge texels outwards. An axis with u1 <= u0 (v1 <= v0)
    /// is a point on that axis: the texel containing u0. A non-finite coordinate averages the
    /// whole axis, the limit of an unbounded footprint.
    void box_average_uv(double u0, double v0, double u1, double v1, Wrap wrap, double* out) const;

  private:
    // The sum of texels [x0, x1) x [y0, y1) of channel c, rectangle inside the image.
    double box_sum(int x0, int y0, int x1, int y1, int c) const;
    std::size_t at(int x, int y, int c) const {
        return (std::size_t(y) * (width_ + 1) + x) * channels_ + c;
    }

    int width_, height_, channels_;
    Storage storage_;
    std::vector<std::uint64_t> codes_;  // exact_codes: running sums of k in value = k / 65535
    std::vector<double> offset_sums_;   // double_offset: running sums of value - mean
    std::vector<double> means_;         // double_offset: the mean of each channel
};

}  // namespace specula
