// SPDX-License-Identifier: Apache-2.0
// A placed shape from its plugin by name, for tests that build Geometry directly.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "materials/model/registry.h"

namespace specula::testing {

inline std::unique_ptr<Shape> make_shape(const char* type,
                                         const std::map<std::string, ParamValue>& params,
                                         const Transform& t) {
    const ShapePlugin* p = Registry::global().find<ShapePlugin>(type);
    return p->create(validate_params(p->info().schema, params, "t: "), t, RenderFrame{});
}

}  // namespace specula::testing
