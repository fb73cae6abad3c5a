// SPDX-License-Identifier: Apache-2.0
// What every test of a bad scene file asks: the loader's message for a JSON text.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "imaging/error.h"
#include "sceneio/scene_json.h"

namespace specula::testing {

/// The InputError message of loading `text` as "t.json"; a test failure (and "") if it loads.
inline std::string load_error(const std::string& text) {
    try {
        load_scene_text(text, "t.json");
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "loaded without error:\n" << text;
    return "";
}

}  // namespace specula::testing
