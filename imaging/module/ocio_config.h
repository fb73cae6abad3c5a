// SPDX-License-Identifier: Apache-2.0
// The module's OpenColorIO side: one config, its name checks and cached CPU processors.
#pragma once

#include <memory>
#include <string>

#include "imaging/module_api.h"

namespace specula::detail {

/// Loads and validates the config at `path`;
/// InputError("<path>: cannot load OCIO config: <why>").
std::shared_ptr<const ColorConfig> load_ocio_config(const std::string& path);

}  // namespace specula::detail
