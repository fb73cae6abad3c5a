// SPDX-License-Identifier: Apache-2.0
// The two error kinds every layer throws. The command line maps InputError to exit code 2
// (bad usage or input) and anything else to an internal error.
#pragma once

#include <stdexcept>
#include <string>

namespace specula {

/// Bad input from a user: a scene file, a parameter, a path, a command-line value.
/// The message is complete and printable as is, e.g.
/// "scene.json: /materials/red/phong/ns: expected a number >= 0, got -3".
class InputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// An external tool (POV-Ray, an image library) failed in a way the user can act on.
class ToolError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

}  // namespace specula
