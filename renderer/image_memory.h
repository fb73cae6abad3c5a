// SPDX-License-Identifier: Apache-2.0
// The pixels of a render must fit in memory: a resolution whose image cannot be allocated is
// refused before anything is allocated, with the numbers, instead of ending in std::bad_alloc
// or, with overcommit, in the OOM killer half-way through the render. The sample count does not
// enter: samples are summed per pixel as they are traced (render.cpp, by tile), never stored.
#pragma once

#include <cstdint>
#include <string>

#include "imaging/memory_budget.h"

namespace specula {

/// Bytes the pixels of a width x height render occupy at once: the float RGB image and one
/// converted copy of it (the PNG preview's display transform, the EXR writer's buffer).
std::uint64_t render_image_bytes(int width, int height);

/// InputError "SOURCE: /image: a WxH render needs N GiB (B bytes) for its pixels; only ..."
/// when render_image_bytes(width, height) exceeds `allocatable`.
void check_image_fits(const std::string& source, int width, int height,
                      std::uint64_t allocatable = allocatable_bytes());

}  // namespace specula
