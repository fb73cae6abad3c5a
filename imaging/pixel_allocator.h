// SPDX-License-Identifier: Apache-2.0
// Allocators for arrays that are written in full right after they grow: a render's pixels, a
// batch's scratch. A value-less construct default-initialises, and large rasters go on
// transparent huge pages.
#pragma once

#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>

namespace specula {

/// construct() without a value default-initialises: for trivial types (floats, GLM vectors)
/// resize() then leaves the new elements as they are instead of zeroing them, for arrays
/// whose every element is written next.
struct DefaultInitConstruct {
    template <class U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

/// From this size on, pixels are allocated 2 MiB-aligned and advised onto transparent huge
/// pages (Linux madvise(MADV_HUGEPAGE); elsewhere, or where the kernel declines, plain pages).
/// Why: first touching a 1920x1080 float RGB image (25 MB) faults in 6075 small pages, which
/// took 70 ms on the development VM (each fault a VM exit), single-threaded before the first
/// tile; in 2 MiB pages it is 13 faults and 2 to 20 ms.
inline constexpr std::size_t kHugePixelBytes = std::size_t(2) << 20;

void* allocate_pixels(std::size_t bytes);
void free_pixels(void* p, std::size_t bytes) noexcept;

/// The allocator of Image::rgb: huge pages for large rasters, default-initialising construct
/// (Image::unfilled), plain operator new for small ones.
template <class T>
struct PixelAllocator : DefaultInitConstruct {
    using value_type = T;
    PixelAllocator() = default;
    template <class U>
    PixelAllocator(const PixelAllocator<U>&) noexcept {}
    T* allocate(std::size_t n) {
        if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
        return static_cast<T*>(allocate_pixels(n * sizeof(T)));
    }
    void deallocate(T* p, std::size_t n) noexcept { free_pixels(p, n * sizeof(T)); }
    template <class U>
    bool operator==(const PixelAllocator<U>&) const noexcept {
        return true;
    }
};

}  // namespace specula
