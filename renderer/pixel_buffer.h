// SPDX-License-Identifier: Apache-2.0
// A per-pixel array of a render's size whose elements are constructed row by row on the
// workers. A large allocation goes on huge pages (imaging/pixel_allocator.h), which the kernel
// zeroes in the thread that first touches them: adaptive sampling's arrays at 1920x1080 are
// about 80 MB, and faulting them in on one thread costs about half as long as tracing the
// centres (docs/sampling.md).
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <type_traits>

#include "imaging/pixel_allocator.h"
#include "renderer/tiles.h"

namespace specula {

template <class T>
class PixelBuffer {
    static_assert(std::is_trivially_destructible_v<T>, "its elements are never destroyed");

  public:
    /// width x height copies of `value`, constructed on `threads` workers (0: every core).
    PixelBuffer(int width, int height, int threads, const T& value)
        : m_size(std::size_t(width) * std::size_t(height)),
          m_data(static_cast<T*>(allocate_pixels(m_size * sizeof(T)))) {
        const std::size_t w = std::size_t(width);
        for_rows(height, threads,
                 [&](int y) { std::uninitialized_fill_n(m_data + std::size_t(y) * w, w, value); });
    }
    ~PixelBuffer() { free_pixels(m_data, m_size * sizeof(T)); }
    PixelBuffer(const PixelBuffer&) = delete;
    PixelBuffer& operator=(const PixelBuffer&) = delete;

    T& operator[](std::size_t i) { return m_data[i]; }
    const T& operator[](std::size_t i) const { return m_data[i]; }
    std::size_t size() const { return m_size; }
    operator std::span<T>() { return {m_data, m_size}; }
    operator std::span<const T>() const { return {m_data, m_size}; }

  private:
    std::size_t m_size;
    T* m_data;
};

}  // namespace specula
