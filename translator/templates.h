// SPDX-License-Identifier: Apache-2.0
// Text templates for SDL: the files in povray_templates/, embedded into the library at build
// time. A template is SDL with {{name}} placeholders; lines starting with "//!" document the
// template and are not emitted.
#pragma once

#include <map>
#include <string>

namespace specula {

using TemplateArgs = std::map<std::string, std::string>;

/// The embedded text of povray_templates/<path>; std::logic_error if there is none (a build
/// mistake, not user input).
const std::string& builtin_template(const std::string& path);

/// Whether povray_templates/<path> was embedded.
bool has_builtin_template(const std::string& path);

/// Substitutes every {{name}}. A placeholder without a value, or a value never used, is a
/// std::logic_error naming `template_name`: templates and emitters must agree exactly.
std::string render_template(const std::string& text, const TemplateArgs& args,
                            const std::string& template_name);

}  // namespace specula
