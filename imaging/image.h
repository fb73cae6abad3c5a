// SPDX-License-Identifier: Apache-2.0
// Image: a plain RGB float raster in scene-linear Rec.709 (unless a caller says otherwise).
// Row 0 is the top of the picture, as in POV-Ray and in every image file we write.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "imaging/pixel_allocator.h"

namespace specula {

/// Interleaved RGB float32 pixels, row-major, row 0 at the top.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<float, PixelAllocator<float>> rgb;  // size 3 * width * height

    Image() = default;
    /// Black.
    Image(int w, int h) : width(w), height(h), rgb(std::size_t(3) * w * h, 0.0f) {}
    /// Pixels left unset, for a writer that sets every one (the renderer's tiles): no zeroing
    /// pass, and a large raster's pages are first touched by the threads that write them.
    static Image unfilled(int w, int h) {
        Image img;
        img.width = w;
        img.height = h;
        img.rgb.resize(std::size_t(3) * w * h);
        return img;
    }

    std::size_t index(int x, int y) const { return 3 * (std::size_t(y) * width + x); }
    glm::vec3 at(int x, int y) const {
        const std::size_t i = index(x, y);
        return {rgb[i], rgb[i + 1], rgb[i + 2]};
    }
    void set(int x, int y, const glm::vec3& c) {
        const std::size_t i = index(x, y);
        rgb[i] = c.r;
        rgb[i + 1] = c.g;
        rgb[i + 2] = c.b;
    }
    bool empty() const { return rgb.empty(); }
};

}  // namespace specula
