// SPDX-License-Identifier: Apache-2.0
// What a fuzz target accepts as an outcome: success, or an InputError (bad input gets one clear
// message, exit 2). Any other exception escaping the code under test is a bug the fuzzer must
// report, so it aborts with the message, like a crash.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>

#include "imaging/error.h"

namespace specula::fuzz {

template <class F>
void run_expecting_input_errors_only(F&& f) {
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
