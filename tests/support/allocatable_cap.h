// SPDX-License-Identifier: Apache-2.0
// What the process may allocate, capped for one scope (imaging/memory_budget.h): for tests of
// refusals that depend on the machine's memory, and for replaying inputs within the fuzz
// targets' budget.
#pragma once

#include <cstdint>
#include <limits>

#include "imaging/memory_budget.h"

namespace specula::testing {

struct AllocatableCap {
    explicit AllocatableCap(std::uint64_t bytes) { cap_allocatable_bytes(bytes); }
    ~AllocatableCap() { cap_allocatable_bytes(std::numeric_limits<std::uint64_t>::max()); }
    AllocatableCap(const AllocatableCap&) = delete;
    AllocatableCap& operator=(const AllocatableCap&) = delete;
};

}  // namespace specula::testing
