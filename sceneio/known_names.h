// SPDX-License-Identifier: Apache-2.0
// The names a scene file may use where it named an unknown one, for the loader's messages:
// the nearest ("did you mean"), or where an external plugin would have come from.
#pragma once

#include <string>
#include <vector>

#include "imaging/suggest.h"
#include "materials/model/registry.h"
#include "materials/model/scene_schema.h"

namespace specula {

inline std::vector<std::string> spec_names(const ParamSchema& schema) {
    std::vector<std::string> out;
    for (const ParamSpec& spec : schema.specs())
        out.push_back(spec.name);
    return out;
}

inline std::vector<std::string> plugin_names(const Registry& reg, PluginKind kind) {
    std::vector<std::string> out;
    for (const PluginInfo* i : reg.list(kind))
        out.push_back(i->name);
    return out;
}

/// " (did you mean \"phong\"?)" for a name near a plugin of `kind`; else, since an unknown
/// plugin may live in a library that was not loaded, where libraries are looked for.
inline std::string plugin_hint(const std::string& name, const Registry& reg, PluginKind kind) {
    const std::string near = did_you_mean(name, plugin_names(reg, kind));
    return !near.empty() ? near
                         : std::string(
                               "; an external plugin's library must be in a directory of "
                               "SPECULA_PLUGIN_PATH (docs/plugins-external.md)");
}

/// What a material's unknown key `key` is told: the material's own keys and the term plugins,
/// then the nearest of all of them, or the plugin path.
inline std::string unknown_material_key(const std::string& key, const Registry& reg) {
    std::string own;
    for (const ParamSpec& spec : material_schema().specs())
        own += "\"" + spec.name + "\", ";
    std::vector<std::string> known = spec_names(material_schema());
    known.insert(known.end(), {"normal", "layers"});
    const std::vector<std::string> terms = plugin_names(reg, PluginKind::Term);
    known.insert(known.end(), terms.begin(), terms.end());
    const std::string near = did_you_mean(key, known);
    return "unknown key: expected " + own + "\"normal\", \"layers\" or a term plugin (" +
           reg.names(PluginKind::Term) + ")" +
           (near.empty() ? plugin_hint(key, reg, PluginKind::Term) : near);
}

}  // namespace specula
