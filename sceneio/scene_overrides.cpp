// SPDX-License-Identifier: Apache-2.0
// Scene overrides (sceneio/scene_overrides.h).
#include "sceneio/scene_overrides.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "imaging/error.h"
#include "imaging/input_file.h"
#include "materials/params/format.h"

namespace specula {

using nlohmann::json;

namespace {

// Values nest no deeper than a scene file may (json_document.h). Checked on the text before
// the value is parsed, since a deep value costs time and memory long before the loader's own
// check: written back into the scene with indentation, 60000 levels are gigabytes.
constexpr int kMaxValueDepth = 64;

int nesting(const std::string& text) {
    int depth = 0, deepest = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\')
                ++i;
            else if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            deepest = std::max(deepest, ++depth);
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return deepest;
}

}  // namespace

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
    if (nesting(value) > kMaxValueDepth)
        throw InputError(what + " " + printable(o.pointer) +
                         "=...: the value is nested deeper than " + std::to_string(kMaxValueDepth) +
                         " levels, as no scene file may be");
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
    check_input_file(file, "scene file", kMaxJsonFileBytes);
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
