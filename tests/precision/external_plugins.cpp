// SPDX-License-Identifier: Apache-2.0
// The external example plugin (examples/plugins/brilliance) loaded from its library, as a
// program loads one, so that the property tests draw its schema and check its float hooks
// against its double ones like any built-in's (its model: models/terms/brilliant_diffuse.cpp).
#include "materials/model/registry.h"

namespace specula::props {
namespace {

const bool loaded = [] {
    Registry::global().load_plugin_path(SPECULA_PLUGIN_DIR);
    return true;
}();

}  // namespace
}  // namespace specula::props
