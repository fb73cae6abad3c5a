// SPDX-License-Identifier: Apache-2.0
// The entry points an external plugin library exports. The loader calls
// specula_plugin_abi_version() first and refuses a library built against another ABI, because
// the C++ interfaces it would receive could differ in layout.
#pragma once

#include "materials/model/registry.h"

/// Bumped whenever plugin.h, shading.h, params.h, shape.h, pattern.h or registry.h change
/// incompatibly (4: one plugin template for every kind, inputs read from a record, shapes
/// and patterns as plugins, string and enumeration parameters; 5: a surface's interpolated
/// normal Ns, and shapes that are meshes; 6: every term, light and medium hook also in double,
/// for the reference, materials/model/precision.h).
#define SPECULA_PLUGIN_ABI_VERSION 6

extern "C" {
typedef int (*specula_plugin_abi_version_fn)();
typedef void (*specula_plugin_register_fn)(specula::Registry* registry);
}

#define SPECULA_EXPORT extern "C" __attribute__((visibility("default")))

/// Use once in a plugin library, then define specula_plugin_register().
#define SPECULA_PLUGIN_LIBRARY()                      \
    SPECULA_EXPORT int specula_plugin_abi_version() { \
        return SPECULA_PLUGIN_ABI_VERSION;            \
    }

SPECULA_EXPORT void specula_plugin_register(specula::Registry* registry);
