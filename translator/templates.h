// SPDX-License-Identifier: Apache-2.0
// Text templates for SDL: the files in povray_templates/, embedded into the library at build
// time. A template is SDL with {{name}} placeholders; lines starting with "//!" document the
// template and are not emitted.
#pragma once

#include <map>
#include <set>
#include <string>

namespace specula {

using TemplateArgs = std::map<std::string, std::string>;

/// The embedded text of povray_templates/<path>; std::logic_error if there is none (a build
/// mistake, not user input).
const std::string& builtin_template(const std::string& path);

/// Whether povray_templates/<path> was embedded.
bool has_builtin_template(const std::string& path);

/// Substitutes every {{name}}. A placeholder without a value, or a value never used, is a
/// std::logic_error naming `template_name`: templates and emitters must agree exactly. With
/// `used_out`, the names used are added there instead and the caller checks the union of
/// several templates that share one set of values.
std::string render_template(const std::string& text, const TemplateArgs& args,
                            const std::string& template_name,
                            std::set<std::string>* used_out = nullptr);

}  // namespace specula
