// SPDX-License-Identifier: Apache-2.0
// LazyFilter: a texture filter's data (MipPyramid, SummedAreaTable) built on first use, once,
// by whichever thread asks first, so that point-sampled textures never pay for it.
#pragma once

#include <atomic>
#include <cstddef>
#include <memory>
#include <mutex>

namespace specula {

/// Holds a T built by the first get(); concurrent first calls wait for that one build (a build
/// that throws is not kept, and the next get() tries again). T provides bytes().
template <class T>
class LazyFilter {
  public:
    LazyFilter() = default;
    // std::once_flag can be neither copied nor moved. A copy starts unbuilt: always correct,
    // since its owner rebuilds from its own texels, and only ever taken before first use (a
    // Texture is copied or moved while it is loaded, never after it is shared).
    LazyFilter(const LazyFilter&) {}
    LazyFilter& operator=(const LazyFilter&) = delete;

    template <class Build>
    const T& get(Build&& build) const {
        std::call_once(once_, [&] {
            value_ = std::make_unique<T>(build());
            built_.store(true, std::memory_order_release);
        });
        return *value_;
    }

    /// Whether get() has built the value.
    bool built() const { return built_.load(std::memory_order_acquire); }

    /// Bytes of the built value, 0 before it is built; safe during another thread's build
    /// (memory reports must not wait for, or race with, a pyramid being built).
    std::size_t bytes() const {
        return built_.load(std::memory_order_acquire) ? value_->bytes() : 0;
    }

  private:
    mutable std::once_flag once_;
    mutable std::unique_ptr<T> value_;
    mutable std::atomic<bool> built_{false};
};

}  // namespace specula
