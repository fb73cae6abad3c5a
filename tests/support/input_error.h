// SPDX-License-Identifier: Apache-2.0
// What every test of bad input asks: the message of the InputError a call throws.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "imaging/error.h"

namespace specula::testing {

/// The message of the InputError that `f` throws; a test failure (and "") if it throws none.
template <class F>
std::string input_error(F f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected an InputError";
    return "";
}

}  // namespace specula::testing
