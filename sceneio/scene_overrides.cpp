// SPDX-License-Identifier: Apache-2.0
// Scene overrides (sceneio/scene_overrides.h).
#include "sceneio/scene_overrides.h"

#include <fstream>
#include <sstream>

#include "imaging/error.h"

namespace specula {

using nlohmann::json;

SceneOverride parse_override(const std::string& text, const std::string& what) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
        throw InputError(what + " " + text + ": expected POINTER=VALUE, e.g. /lights/0/samples1=8");
    SceneOverride o;
    o.pointer = text.substr(0, eq);
    try {
        (void)json::json_pointer(o.pointer);
    } catch (const json::exception&) {
        throw InputError(what + " " + text + ": '" + o.pointer +
                         "' is not a JSON pointer (expected /key/0/...)");
    }
    const std::string value = text.substr(eq + 1);
    // Numbers, arrays and booleans as JSON; anything else (a filter's name) as the string.
    o.value = json::parse(value, nullptr, false);
    if (o.value.is_discarded()) o.value = value;
    return o;
}

std::string override_text(const SceneOverride& o) {
    return o.pointer + "=" + o.value.dump();
}

void apply_overrides(json& scene, const std::vector<SceneOverride>& overrides,
                     const std::string& file) {
    for (const SceneOverride& o : overrides) {
        const json::json_pointer p(o.pointer);
        if (p.empty()) throw InputError(file + ": " + o.pointer + ": cannot replace the scene");
        const json::json_pointer parent = p.parent_pointer();
        if (!scene.contains(parent) || !(scene[parent].is_object() || scene[parent].is_array()))
            throw InputError(file + ": " + o.pointer + ": no object or array at " +
                             (parent.empty() ? "/" : parent.to_string()) + " to set it in");
        if (scene[parent].is_array() && !scene.contains(p))
            throw InputError(file + ": " + o.pointer + ": no such element (the array has " +
                             std::to_string(scene[parent].size()) + ")");
        scene[p] = o.value;
    }
}

std::string scene_text_with(const std::string& file, const std::vector<SceneOverride>& overrides) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file + ": cannot open");
    std::ostringstream s;
    s << in.rdbuf();
    if (overrides.empty()) return s.str();
    json j = json::parse(s.str(), nullptr, false);
    // Not JSON: the loader's own message says where.
    if (j.is_discarded()) return s.str();
    apply_overrides(j, overrides, file);
    return j.dump(1);
}

}  // namespace specula
