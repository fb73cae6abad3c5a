// SPDX-License-Identifier: Apache-2.0
#include "validation/diff_images.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "imaging/error.h"
#include "imaging/image_io.h"
#include "validation/metrics.h"

namespace specula {

namespace {

bool finite3(const Image& img, std::size_t i) {
    return std::isfinite(img.rgb[i]) && std::isfinite(img.rgb[i + 1]) &&
           std::isfinite(img.rgb[i + 2]);
}

void check_same_size(const Image& a, const Image& b, const char* what) {
    if (a.width != b.width || a.height != b.height || a.rgb.size() != b.rgb.size())
        throw InputError(std::string(what) + ": images differ in size: " + std::to_string(a.width) +
                         "x" + std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                         std::to_string(b.height));
}

}  // namespace

double heatmap_scale(double max_abs) {
    if (!(max_abs > kMinHeatmapScale) || !std::isfinite(max_abs)) return kMinHeatmapScale;
    const double decade = std::pow(10.0, std::floor(std::log10(max_abs)));
    for (double step : {1.0, 2.0, 5.0, 10.0})
        // The relative slack keeps 0.02 at 0.02 when log10 and pow round the other way.
        if (max_abs <= step * decade * (1 + 1e-12)) return step * decade;
    return 10 * decade;
}

double max_finite_difference(const Image& a, const Image& b) {
    check_same_size(a, b, "max_finite_difference");
    double m = 0;
    for (std::size_t i = 0; i < a.rgb.size(); i += 3) {
        if (!finite3(a, i) || !finite3(b, i)) continue;
        for (std::size_t k = i; k < i + 3; ++k)
            m = std::max(m, std::abs(double(a.rgb[k]) - double(b.rgb[k])));
    }
    return m;
}

Image over_1_255_mask(const Image& a, const Image& b, const ColorManager& cm) {
    check_same_size(a, b, "over_1_255_mask");
    const Image da = cm.to_display(a), db = cm.to_display(b);
    Image out(a.width, a.height);
    for (std::size_t i = 0; i < out.rgb.size(); i += 3) {
        float v[3] = {0, 0, 0};
        if (!finite3(a, i) || !finite3(b, i)) {
            v[0] = v[2] = 1;
        } else {
            for (std::size_t k = i; k < i + 3; ++k)
                if (std::abs(int(quantize_8bit(da.rgb[k])) - int(quantize_8bit(db.rgb[k]))) > 1)
                    v[0] = v[1] = v[2] = 1;
        }
        std::copy(v, v + 3, out.rgb.begin() + std::ptrdiff_t(i));
    }
    return out;
}

Image signed_difference(const Image& a, const Image& b) {
    check_same_size(a, b, "signed_difference");
    Image out(a.width, a.height);
    for (std::size_t i = 0; i < out.rgb.size(); ++i)
        out.rgb[i] = a.rgb[i] - b.rgb[i];
    return out;
}

Image heatmap_colorbar(int width, int height) {
    if (width < 2 || height < 1)
        throw InputError("heatmap_colorbar: needs width >= 2, height >= 1");
    Image ramp(width, height), zero(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            ramp.set(x, y, glm::vec3(float(double(x) / double(width - 1))));
    return heatmap(ramp, zero, 1.0);
}

DiffImages write_diff_images(const Image& a, const Image& b, const ColorManager& cm,
                             const std::string& dir, const std::string& rel,
                             const std::string& pair) {
    const std::filesystem::path d(dir);
    DiffImages out;
    out.scale = heatmap_scale(max_finite_difference(a, b));
    out.heatmap = "heatmap_" + pair + ".png";
    out.mask = "mask_" + pair + ".png";
    out.diff_exr = "diff_" + pair + ".exr";
    write_png8((d / out.heatmap).string(), heatmap(a, b, out.scale));
    write_png8((d / out.mask).string(), over_1_255_mask(a, b, cm));
    write_exr((d / out.diff_exr).string(), signed_difference(a, b), ExrPixel::Float, "lin_rec709");
    for (std::string* p : {&out.heatmap, &out.mask, &out.diff_exr})
        *p = rel + *p;
    return out;
}

}  // namespace specula
