// SPDX-License-Identifier: Apache-2.0
// What a fuzz target accepts as an outcome: success, or an InputError (bad input gets one clear
// message, exit 2). Any other exception escaping the code under test is a bug the fuzzer must
// report, so it aborts with the message, like a crash.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "imaging/error.h"
#include "imaging/memory_budget.h"

namespace specula::fuzz {

/// What the code under test may allocate for the sizes an input asks for (meshes, textures,
/// images): libFuzzer stops a run past 2 GiB (run_fuzzer.cmake) or 10 s, and under ASan an
/// allocation costs several times its size and a mesh's export text three copies, so the
/// budget that keeps every accepted input inside both is far below the machine's.
constexpr std::uint64_t kFuzzAllocatableBytes = std::uint64_t(128) << 20;

template <class F>
void run_expecting_input_errors_only(F&& f) {
    cap_allocatable_bytes(kFuzzAllocatableBytes);
    try {
        f();
    } catch (const InputError&) {
        // The documented refusal of bad input.
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fuzz: an exception other than InputError escaped: %s\n", e.what());
        std::abort();
    }
}

}  // namespace specula::fuzz
