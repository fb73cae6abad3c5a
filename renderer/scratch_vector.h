// SPDX-License-Identifier: Apache-2.0
// A std::vector for per-batch scratch arrays that are written in full right after they grow.
#pragma once

#include <memory>
#include <vector>

#include "imaging/pixel_allocator.h"

namespace specula {

/// std::allocator with DefaultInitConstruct (imaging/pixel_allocator.h): a batch sized once
/// and filled by index costs one store per element, not a store, a capacity check and an
/// end-pointer update (push_back) or a zeroing pass first (resize).
template <class T>
struct DefaultInitAllocator : std::allocator<T>, DefaultInitConstruct {
    template <class U>
    struct rebind {
        using other = DefaultInitAllocator<U>;
    };
    using std::allocator<T>::allocator;
    using DefaultInitConstruct::construct;
};

/// Scratch storage: resize(n), then write every element.
template <class T>
using ScratchVector = std::vector<T, DefaultInitAllocator<T>>;

}  // namespace specula
