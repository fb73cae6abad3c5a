// SPDX-License-Identifier: Apache-2.0
// A std::vector for per-batch scratch arrays that are written in full right after they grow.
#pragma once

#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace specula {

/// An allocator whose value-less construct default-initialises: for trivial types (floats,
/// GLM vectors) resize() then leaves the new elements as they are instead of zeroing them, so
/// a batch sized once and filled by index costs one store per element, not a store, a
/// capacity check and an end-pointer update (push_back) or a zeroing pass first (resize).
template <class T>
struct DefaultInitAllocator : std::allocator<T> {
    template <class U>
    struct rebind {
        using other = DefaultInitAllocator<U>;
    };
    using std::allocator<T>::allocator;
    template <class U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

/// Scratch storage: resize(n), then write every element.
template <class T>
using ScratchVector = std::vector<T, DefaultInitAllocator<T>>;

}  // namespace specula
