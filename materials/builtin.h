// SPDX-License-Identifier: Apache-2.0
// Registration of a built-in plugin: one line at the end of its file, one line in
// materials/CMakeLists.txt, and the generated builtin_plugins.cpp calls it.
#pragma once

#include <memory>

#include "materials/plugin_helpers.h"
#include "materials/registry.h"

/// Registers plugin class `Class` (of any kind) under the CMake stem `stem`.
#define SPECULA_REGISTER(stem, Class)                      \
    void specula_register_##stem(::specula::Registry& r) { \
        r.add(std::make_shared<Class>());                  \
    }
