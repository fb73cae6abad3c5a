// SPDX-License-Identifier: Apache-2.0
#include "imaging/texture_memory.h"

#include "imaging/error.h"
#include "imaging/memory_budget.h"

namespace specula {
namespace {

// Each level halves its axes (the OpenGL rule of MipPyramid), down to 1x1.
std::uint64_t pyramid_bytes(int width, int height, int channels) {
    std::uint64_t total = 0;
    std::uint64_t w = std::uint64_t(width), h = std::uint64_t(height);
    while (w > 1 || h > 1) {
        w = w > 1 ? w / 2 : 1;
        h = h > 1 ? h / 2 : 1;
        total += w * h * std::uint64_t(channels) * sizeof(float);
    }
    return total;
}

const char* filter_data_name(TextureFilter f) {
    return f == TextureFilter::sat ? "summed-area table" : "mip pyramid";
}

}  // namespace

std::uint64_t filter_build_bytes(TextureFilter filter, int width, int height, int channels) {
    const std::uint64_t c = std::uint64_t(channels);
    switch (filter) {
        case TextureFilter::mipmap:
        case TextureFilter::anisotropic: {
            // The first halving's horizontal pass: floor(w / 2) x h doubles per channel.
            const std::uint64_t rows =
                width > 1 ? std::uint64_t(width / 2) * std::uint64_t(height) : 0;
            return pyramid_bytes(width, height, channels) + rows * c * sizeof(double);
        }
        case TextureFilter::sat:
            // 8 bytes an entry (uint64 codes or double sums) and the per-channel means.
            return (std::uint64_t(width) + 1) * (std::uint64_t(height) + 1) * c * 8 + c * 8;
        default:
            return 0;
    }
}

void check_texture_fits(const std::string& path, int width, int height, int channels,
                        std::uint64_t texel_bytes, TextureFilter filter,
                        std::uint64_t allocatable) {
    const std::uint64_t table = filter_build_bytes(filter, width, height, channels);
    const std::uint64_t need = texel_bytes + table;
    if (need <= allocatable) return;
    std::string parts;
    if (texel_bytes > 0 && table > 0)
        parts = " (texels " + byte_size(texel_bytes) + ", " + filter_data_name(filter) + " " +
                byte_size(table) + ")";
    else if (table > 0)
        parts = std::string(" for its ") + filter_data_name(filter);
    else
        parts = " for its texels";
    throw InputError(path + ": a " + std::to_string(width) + "x" + std::to_string(height) +
                     " texture with filter '" + to_string(filter) + "' needs " + byte_size(need) +
                     parts + "; " + allocatable_phrase(allocatable));
}

void build_filter(const Texture& tex, TextureFilter filter, const std::string& path,
                  std::uint64_t allocatable) {
    const bool pyramid = filter == TextureFilter::mipmap || filter == TextureFilter::anisotropic;
    if (pyramid ? tex.mips_built() : filter != TextureFilter::sat || tex.summed_area_built())
        return;
    check_texture_fits(path, tex.width, tex.height, tex.channels, 0, filter, allocatable);
    if (pyramid)
        tex.mips();
    else
        tex.summed_area();
}

std::shared_ptr<const Texture> TextureSource::get_filtered(const std::string& path,
                                                           const std::string& colorspace,
                                                           TextureFilter filter) {
    std::shared_ptr<const Texture> tex = get(path, colorspace);
    build_filter(*tex, filter, path, allocatable_bytes());
    return tex;
}

}  // namespace specula
