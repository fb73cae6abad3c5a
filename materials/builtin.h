// SPDX-License-Identifier: Apache-2.0
// Registration macros for built-in plugins: one line at the end of a plugin's file, one line in
// materials/CMakeLists.txt, and the generated builtin_plugins.cpp calls it.
#pragma once

#include <memory>

#include "materials/registry.h"

#define SPECULA_REGISTER_TERM(stem, Class)                 \
    void specula_register_##stem(::specula::Registry& r) { \
        r.add_term(std::make_shared<Class>());             \
    }

#define SPECULA_REGISTER_LIGHT(stem, Class)                \
    void specula_register_##stem(::specula::Registry& r) { \
        r.add_light(std::make_shared<Class>());            \
    }

#define SPECULA_REGISTER_EFFECT(stem, Class)               \
    void specula_register_##stem(::specula::Registry& r) { \
        r.add_effect(std::make_shared<Class>());           \
    }
