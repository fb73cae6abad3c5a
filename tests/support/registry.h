// SPDX-License-Identifier: Apache-2.0
// A registry of its own for a test: the built-in plugins and the test's own.
#pragma once

#include <initializer_list>
#include <memory>

#include "materials/model/registry.h"

namespace specula::testing {

/// Every built-in plugin, then each of `extra` (a test plugin), apart from Registry::global().
inline Registry builtins_with(std::initializer_list<std::shared_ptr<const Plugin>> extra = {}) {
    Registry r;
    register_builtin_plugins(r);
    for (const auto& p : extra)
        r.add(p);
    return r;
}

}  // namespace specula::testing
