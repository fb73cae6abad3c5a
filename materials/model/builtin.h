// SPDX-License-Identifier: Apache-2.0
// Registration of a built-in plugin: one line at the end of its file. materials/CMakeLists.txt
// finds every file under plugins/<kind>/ by glob, and the builtin_plugins.cpp it generates
// calls each file's registration function.
#pragma once

#include <memory>

#include "materials/model/registry.h"
#include "materials/params/plugin_helpers.h"

/// Registers the plugin of kind `Base` (TermPlugin, LightPlugin, ShapePlugin...) declared by
/// `info` (a function returning its PluginInfo) and implemented natively by `Impl`, under the
/// CMake stem `stem`.
#define SPECULA_PLUGIN(stem, Base, Impl, info)                                         \
    void specula_register_##stem(::specula::Registry& r) {                             \
        r.add(std::make_shared<::specula::NativePlugin<::specula::Base, Impl>>(info)); \
    }
