// SPDX-License-Identifier: Apache-2.0
#include "imaging/pixel_allocator.h"

#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace specula {

void* allocate_pixels(std::size_t bytes) {
    if (bytes < kHugePixelBytes) return ::operator new(bytes);
    void* p = nullptr;
    if (posix_memalign(&p, kHugePixelBytes, bytes) != 0) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    // Advice only: where THP is off, or the kernel has no huge page free, small pages serve.
    madvise(p, bytes, MADV_HUGEPAGE);
#endif
    return p;
}

void free_pixels(void* p, std::size_t bytes) noexcept {
    if (bytes < kHugePixelBytes)
        ::operator delete(p);
    else
        std::free(p);
}

}  // namespace specula
