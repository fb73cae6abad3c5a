// SPDX-License-Identifier: Apache-2.0
#include "sceneio/scene_json.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "imaging/error.h"
#include "imaging/input_file.h"
#include "materials/mapping/facets.h"
#include "materials/model/environment.h"
#include "materials/model/scene_schema.h"
#include "materials/params/builder.h"
#include "materials/params/format.h"
#include "sceneio/json_document.h"
#include "sceneio/known_names.h"
#include "sceneio/scene_libraries.h"

namespace specula {
namespace {

// Walks one JSON document, carrying the file name and the JSON pointer for messages.
class Reader {
  public:
    Reader(std::string source, const Registry& reg) : m_src(std::move(source)), m_reg(&reg) {}

    [[noreturn]] void fail(const std::string& ptr, const std::string& what) const {
        throw InputError(m_src + ": " + (ptr.empty() ? "/" : printable(ptr, kMaxPointerShown)) +
                         ": " + what);
    }

    static std::string shown(const json& j) {
        std::string s = j.dump();
        return s.size() > 60 ? s.substr(0, 57) + "..." : s;
    }

    const json& object(const json& j, const std::string& ptr) const {
        if (!j.is_object()) fail(ptr, "expected an object, got " + shown(j));
        return j;
    }

    // Rejects keys outside `allowed`: a typo must never pass silently.
    void only_keys(const json& j, const std::string& ptr,
                   const std::vector<std::string>& allowed) const {
        for (const auto& item : j.items()) {
            if (std::find(allowed.begin(), allowed.end(), item.key()) != allowed.end()) continue;
            std::string list;
            for (const std::string& a : allowed)
                list += (list.empty() ? "" : ", ") + a;
            fail(ptr + "/" + pointer_token(item.key()),
                 "unknown key (expected one of: " + list + ")" + did_you_mean(item.key(), allowed));
        }
    }

    double number(const json& j, const std::string& ptr) const {
        if (!j.is_number()) fail(ptr, "expected a number, got " + shown(j));
        const double d = j.get<double>();
        if (!std::isfinite(d)) fail(ptr, "expected a finite number, got " + shown(j));
        return d;
    }

    int integer(const json& j, const std::string& ptr, int lo, int hi) const {
        if (!j.is_number_integer() || j.get<long long>() < lo || j.get<long long>() > hi)
            fail(ptr, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                          "], got " + shown(j));
        return j.get<int>();
    }

    glm::dvec3 vec3(const json& j, const std::string& ptr) const {
        if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() ||
            !j[2].is_number())
            fail(ptr, "expected an array of 3 numbers, got " + shown(j));
        glm::dvec3 v(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
            fail(ptr, "expected finite numbers, got " + shown(j));
        return v;
    }

    std::string string(const json& j, const std::string& ptr) const {
        if (!j.is_string()) fail(ptr, "expected a string, got " + shown(j));
        return j.get<std::string>();
    }

    // Converts the JSON values of a plugin's parameters by the types its schema declares; the
    // range checks then happen in validate_params, shared with the C++ builder. A number or
    // colour given as an object is a pattern binding.
    // `offer_pattern`: false where no pattern can carry a value (a shape's, a light's), so a
    // wrong value's message does not suggest one; an object given there still reaches
    // resolve_binding, which says why it cannot follow a pattern.
    std::map<std::string, ParamValue> params(const json& j, const std::string& ptr,
                                             const ParamSchema& schema,
                                             std::initializer_list<const char*> skip,
                                             bool offer_pattern = true) const {
        std::map<std::string, ParamValue> out;
        for (const auto& [k, v] : j.items()) {
            bool skipped = false;
            for (const char* s : skip)
                skipped = skipped || k == s;
            if (skipped) continue;
            const std::string at = ptr + "/" + pointer_token(k);
            const ParamSpec* spec = schema.find(k);
            if (!spec)
                fail(at, "unknown parameter (known: " + schema.names() + ")" +
                             did_you_mean(k, spec_names(schema)));
            out[k] = value(v, at, *spec, true, offer_pattern);
        }
        return out;
    }

    // `bindable`: an object for a number or colour is a pattern binding; false for values no
    // pattern can carry (a solid's interior).
    ParamValue value(const json& v, const std::string& at, const ParamSpec& spec,
                     bool bindable = true, bool offer_pattern = true) const {
        bindable = bindable && is_input(spec.type);
        const char* or_pattern = bindable && offer_pattern ? " or a pattern object" : "";
        if (v.is_object() && bindable) return binding(v, at, spec);
        switch (spec.type) {
            case ParamType::Bool:
                if (!v.is_boolean())
                    fail(at, std::string("expected true or false, got ") + shown(v) +
                                 (v.is_object() ? " (only numbers and colours can follow a pattern)"
                                                : ""));
                return v.get<bool>();
            case ParamType::Number:
            case ParamType::Integer:
                if (!v.is_number())
                    fail(at, "expected " + spec.expectation() + or_pattern + ", got " + shown(v));
                return v.get<double>();
            case ParamType::Color:
                if (v.is_number()) return v.get<double>();  // a grey, promoted by validation
                [[fallthrough]];
            case ParamType::Vector:
                if (v.is_number() && spec.promotes_number) return v.get<double>();  // likewise
                if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() ||
                    !v[2].is_number())
                    fail(at, "expected " + spec.expectation() + or_pattern + ", got " + shown(v));
                return glm::dvec3(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
            case ParamType::String:
            case ParamType::Enum: {
                if (!v.is_string())
                    fail(at, "expected " + spec.expectation() + ", got " + shown(v));
                std::string text = v.get<std::string>();
                if (spec.is_path) text = resolve_path(text);
                return text;
            }
        }
        fail(at, "unsupported parameter type");
    }

    // A file name relative to the scene file's folder; absolute names stay as they are.
    std::string resolve_path(const std::string& name) const {
        namespace fs = std::filesystem;
        if (name.empty() || fs::path(name).is_absolute()) return name;
        return (fs::path(m_src).parent_path() / name).lexically_normal().string();
    }

    std::vector<TransformStep> transform(const json& j, const std::string& ptr) const {
        if (!j.is_array())
            fail(ptr,
                 "expected an array of steps like {\"translate\": [x, y, z]}, got " + shown(j));
        std::vector<TransformStep> steps;
        for (std::size_t i = 0; i < j.size(); ++i) {
            const std::string at = ptr + "/" + std::to_string(i);
            const json& s = object(j[i], at);
            if (s.size() != 1) fail(at, "expected one key: translate, rotate, scale or matrix");
            const std::string k = s.begin().key();
            const json& v = s.begin().value();
            const std::string vat = at + "/" + pointer_token(k);
            TransformStep step;
            if (k == "translate") {
                step.kind = TransformStep::Kind::Translate;
                step.v = vec3(v, vat);
            } else if (k == "rotate") {
                step.kind = TransformStep::Kind::Rotate;
                step.v = vec3(v, vat);
            } else if (k == "scale") {
                step.kind = TransformStep::Kind::Scale;
                step.v = v.is_number() ? glm::dvec3(number(v, vat)) : vec3(v, vat);
                if (step.v.x == 0 || step.v.y == 0 || step.v.z == 0)
                    fail(vat, "expected non-zero scale factors, got " + shown(v));
            } else if (k == "matrix") {
                if (!v.is_array() || v.size() != 12)
                    fail(vat, "expected 12 numbers (POV-Ray's matrix layout), got " + shown(v));
                step.kind = TransformStep::Kind::Matrix;
                for (int e = 0; e < 12; ++e)
                    step.m[e] = number(v[e], vat + "/" + std::to_string(e));
            } else {
                fail(at + "/" + pointer_token(k),
                     "unknown step (expected translate, rotate, scale or matrix)");
            }
            steps.push_back(step);
        }
        return steps;
    }

    Mapping mapping(const json& j, const std::string& ptr) const {
        const std::string m = string(j, ptr);
        if (m != "solid" && m != "uv") fail(ptr, "expected \"solid\" or \"uv\", got " + shown(j));
        return m == "uv" ? Mapping::UV : Mapping::Solid;
    }

    // The scene's own keys of one group (materials/model/scene_schema.h), typed and validated
    // by its schema; `skip` are the group's keys that are not values (objects, arrays).
    ParamSet group(const json& j, const std::string& ptr, const ParamSchema& schema,
                   std::initializer_list<const char*> skip = {}) const {
        object(j, ptr);
        std::vector<std::string> keys;
        for (const ParamSpec& s : schema.specs())
            keys.push_back(s.name);
        keys.insert(keys.end(), skip.begin(), skip.end());
        only_keys(j, ptr, keys);
        return validate_params(schema, params(j, ptr, schema, skip), m_src + ": " + ptr + "/");
    }

    // {"pattern": name, "map": [...], "transform": [...], "mapping": "solid"|"uv", params...}
    BindingPtr binding(const json& j, const std::string& ptr, const ParamSpec& target) const {
        if (!j.contains("pattern"))
            fail(ptr, "a pattern object needs \"pattern\" (known: " +
                          m_reg->names(PluginKind::Pattern) + ")");
        BindingRequest req;
        req.pattern = string(j["pattern"], ptr + "/pattern");
        const PatternPlugin* plugin = &find_pattern(*m_reg, req.pattern, m_src + ": " + ptr);
        req.params =
            params(j, ptr, plugin->info().schema, {"pattern", "map", "transform", "mapping"});
        if (j.contains("transform")) req.placement = transform(j["transform"], ptr + "/transform");
        if (j.contains("mapping")) req.mapping = mapping(j["mapping"], ptr + "/mapping");
        if (plugin->info().pattern.style == MapStyle::Direct) {
            if (j.contains("map"))
                fail(ptr + "/map", "pattern \"" + printable(req.pattern) +
                                       "\" gives a colour of its own and takes no map");
            return resolve_binding(*m_reg, target, req, m_src + ": " + ptr);
        }
        if (!j.contains("map")) fail(ptr, "missing key \"map\"");
        const json& map = j["map"];
        if (!map.is_array() || map.empty()) fail(ptr + "/map", "expected a non-empty array");
        const bool list = plugin->info().pattern.style == MapStyle::List;
        const bool colour = target.type == ParamType::Color;
        for (std::size_t i = 0; i < map.size(); ++i) {
            const std::string at = ptr + "/map/" + std::to_string(i);
            const auto output = [&](const json& v, const std::string& oat) {
                return colour ? vec3(v, oat) : glm::dvec3(number(v, oat), 0, 0);
            };
            if (list) {
                req.map.push_back({0, output(map[i], at)});
                req.map_where.push_back({i, 0, 1});
                continue;
            }
            // [value, out], or POV-Ray's range entry [a, b, out_a, out_b]: two entries.
            if (!map[i].is_array() || (map[i].size() != 2 && map[i].size() != 4))
                fail(at, std::string("expected [value, ") + (colour ? "colour" : "number") +
                             "] or a range [from, to, " +
                             (colour ? "colour, colour" : "number, number") + "], got " +
                             shown(map[i]));
            const std::size_t n = map[i].size() / 2;  // values first, then as many outputs
            for (std::size_t k = 0; k < n; ++k) {
                req.map.push_back({number(map[i][k], at + "/" + std::to_string(k)),
                                   output(map[i][n + k], at + "/" + std::to_string(n + k))});
                req.map_where.push_back({i, int(k), int(n + k)});
            }
        }
        return resolve_binding(*m_reg, target, req, m_src + ": " + ptr);
    }

    // {"pattern": name, "bump_size": A, "method": "blinn"|"povray", "step": h, "transform": [...],
    //  "mapping": "solid"|"uv", "slope_map": [[value, [height, slope]], ...], the pattern's
    //  parameters...}
    BumpPtr bump(const json& j, const std::string& ptr) const {
        object(j, ptr);
        if (!j.contains("pattern"))
            fail(ptr,
                 "a bump needs \"pattern\" (known: " + m_reg->names(PluginKind::Pattern) + ")");
        BumpRequest req;
        BindingRequest& h = req.height;
        h.pattern = string(j["pattern"], ptr + "/pattern");
        const PatternPlugin* plugin = &find_pattern(*m_reg, h.pattern, m_src + ": " + ptr);
        h.params =
            params(j, ptr, plugin->info().schema,
                   {"pattern", "transform", "mapping", "bump_size", "method", "step", "slope_map"});
        if (j.contains("slope_map")) {
            const json& map = j["slope_map"];
            const std::string at = ptr + "/slope_map";
            if (!map.is_array() || map.empty()) fail(at, "expected a non-empty array");
            for (std::size_t i = 0; i < map.size(); ++i) {
                const std::string e = at + "/" + std::to_string(i);
                const json& v = map[i];
                if (!v.is_array() || v.size() != 2 || !v[1].is_array() || v[1].size() != 2)
                    fail(e, "expected [value, [height, slope]], got " + shown(v));
                req.slope_map.push_back({number(v[0], e + "/0"), number(v[1][0], e + "/1/0"),
                                         number(v[1][1], e + "/1/1")});
            }
        }
        if (j.contains("transform")) h.placement = transform(j["transform"], ptr + "/transform");
        if (j.contains("mapping")) h.mapping = mapping(j["mapping"], ptr + "/mapping");
        if (j.contains("method") && j["method"] == "seed")
            fail(ptr + "/method",
                 "\"seed\" is not a bump method: Blinn's perturbation is \"blinn\"");
        json own = json::object();
        for (const char* key : {"bump_size", "method", "step"})
            if (j.contains(key)) own[key] = j[key];
        const ParamSet p = validate_params(bump_schema(), params(own, ptr, bump_schema(), {}),
                                           m_src + ": " + ptr + "/");
        req.size = p.number("bump_size");
        req.step = p.number("step");
        req.method = p.str("method") == "blinn" ? BumpMethod::Blinn : BumpMethod::PovRay;
        return resolve_bump(*m_reg, req, m_src + ": " + ptr);
    }

    const std::string& source() const { return m_src; }

  private:
    std::string m_src;
    const Registry* m_reg;
};

MaterialDesc read_material(const Reader& r, const Registry& reg, const std::string& name,
                           const json& j, const std::string& ptr) {
    r.object(j, ptr);
    MaterialDesc m;
    m.name = name;
    std::map<std::string, ParamValue> own;
    for (const auto& [k, v] : j.items()) {
        const std::string at = ptr + "/" + pointer_token(k);
        // The material's own keys: its colour (which may follow a pattern) and its solid's
        // interior (which no pattern can carry: the interior is the object's).
        if (const ParamSpec* spec = material_schema().find(k)) {
            own[k] = r.value(v, at, *spec, k == "color");
            continue;
        }
        if (k == "normal") {
            m.normal = r.bump(v, at);
            continue;
        }
        if (k == "layers") {  // names, resolved with the scene (check_layers)
            if (!v.is_array() || v.empty())
                r.fail(at, "expected a non-empty array of material names, bottom layer first");
            for (std::size_t i = 0; i < v.size(); ++i)
                m.layers.push_back(r.string(v[i], at + "/" + std::to_string(i)));
            continue;
        }
        // Every other key names a term plugin; its value holds that term's parameters.
        const TermPlugin* p = reg.find<TermPlugin>(k);
        if (!p) r.fail(at, unknown_material_key(k, reg));
        r.object(v, at);
        m.terms.push_back(resolve_use(reg, PluginKind::Term, k,
                                      r.params(v, at, p->info().schema, {}),
                                      r.source() + ": " + at));
    }
    set_material_values(m, validate_params(material_schema(), own, r.source() + ": " + ptr + "/"));
    return m;
}

// "facets": [{"material": name, "depth": d, "polygons": [[[x, y, z], ...], ...]}, ...]; the
// geometry is checked with the scene (check_scene), where the C++ API's facets are too.
std::vector<FacetSet> read_facets(const Reader& r, const Scene& s, const json& j,
                                  const std::string& ptr) {
    if (!j.is_array() || j.empty())
        r.fail(ptr, "expected a non-empty array of facet sets, got " + Reader::shown(j));
    std::vector<FacetSet> sets;
    for (std::size_t k = 0; k < j.size(); ++k) {
        const std::string at = ptr + "/" + std::to_string(k);
        const json& f = r.object(j[k], at);
        r.only_keys(f, at, {"material", "depth", "polygons"});
        for (const char* key : {"material", "depth", "polygons"})
            if (!f.contains(key)) r.fail(at, std::string("missing key \"") + key + "\"");
        FacetSet set;
        const std::string mat = r.string(f["material"], at + "/material");
        set.material = s.find_material(mat);
        if (set.material < 0)
            r.fail(at + "/material", "unknown material \"" + printable(mat) + "\"");
        set.depth = r.number(f["depth"], at + "/depth");
        const json& polys = f["polygons"];
        if (!polys.is_array() || polys.empty())
            r.fail(at + "/polygons",
                   "expected a non-empty array of polygons, got " + Reader::shown(polys));
        for (std::size_t i = 0; i < polys.size(); ++i) {
            const std::string pat = at + "/polygons/" + std::to_string(i);
            if (!polys[i].is_array())
                r.fail(pat,
                       "expected an array of [x, y, z] vertices, got " + Reader::shown(polys[i]));
            std::vector<glm::dvec3> v;
            for (std::size_t q = 0; q < polys[i].size(); ++q)
                v.push_back(r.vec3(polys[i][q], pat + "/" + std::to_string(q)));
            set.polygons.push_back(std::move(v));
        }
        sets.push_back(std::move(set));
    }
    return sets;
}

// {"type": shape plugin, "material": name, "transform": [...], "facets": [...], shape
// parameters...}
ObjectDesc read_object(const Reader& r, const Registry& reg, const Scene& s, const json& o,
                       const std::string& ptr) {
    if (!o.contains("type")) r.fail(ptr, "missing key \"type\"");
    if (!o.contains("material")) r.fail(ptr, "missing key \"material\"");
    const std::string type = r.string(o["type"], ptr + "/type");
    const PluginInfo* info = reg.find_info(PluginKind::Shape, type);
    if (!info)
        r.fail(ptr + "/type", "unknown object type \"" + printable(type) +
                                  "\" (known: " + reg.names(PluginKind::Shape) + ")" +
                                  plugin_hint(type, reg, PluginKind::Shape));
    for (const auto& [k, v] : o.items())
        if (k != "type" && k != "material" && k != "transform" && k != "facets" &&
            !info->schema.find(k)) {
            std::vector<std::string> known = spec_names(info->schema);
            known.insert(known.end(), {"type", "material", "transform", "facets"});
            r.fail(ptr + "/" + pointer_token(k),
                   "unknown key (expected type, material, transform, facets or a parameter of " +
                       type + ": " + info->schema.names() + ")" + did_you_mean(k, known));
        }
    ObjectDesc od;
    od.shape = resolve_use(
        reg, PluginKind::Shape, type,
        r.params(o, ptr, info->schema, {"type", "material", "transform", "facets"}, false),
        r.source() + ": " + ptr);
    if (o.contains("transform"))
        od.transform = resolve_placement(r.transform(o["transform"], ptr + "/transform"),
                                         r.source() + ": " + ptr + "/transform");
    const std::string mat = r.string(o["material"], ptr + "/material");
    od.material = s.find_material(mat);
    if (od.material < 0) r.fail(ptr + "/material", "unknown material \"" + printable(mat) + "\"");
    if (o.contains("facets")) od.facets = read_facets(r, s, o["facets"], ptr + "/facets");
    const std::string why = facets_parent_error(od, reg, r.source() + ": " + ptr);
    if (!why.empty()) throw InputError(why);
    return od;
}

// An array of {"type": plugin, parameters...} objects: lights, atmosphere.
std::vector<PluginUse> read_uses(const Reader& r, const Registry& reg, const json& root,
                                 const std::string& key, PluginKind kind) {
    std::vector<PluginUse> uses;
    if (!root.contains(key)) return uses;
    const json& arr = root[key];
    if (!arr.is_array()) r.fail("/" + key, "expected an array");
    for (std::size_t i = 0; i < arr.size(); ++i) {
        const std::string ptr = "/" + key + "/" + std::to_string(i);
        const json& u = r.object(arr[i], ptr);
        if (!u.contains("type")) r.fail(ptr, "missing key \"type\"");
        const std::string type = r.string(u["type"], ptr + "/type");
        const PluginInfo* info = reg.find_info(kind, type);
        if (!info)
            r.fail(ptr + "/type", std::string("unknown ") + to_string(kind) + " plugin \"" +
                                      printable(type) + "\" (known: " + reg.names(kind) + ")" +
                                      plugin_hint(type, reg, kind));
        uses.push_back(resolve_use(reg, kind, type, r.params(u, ptr, info->schema, {"type"}, false),
                                   r.source() + ": " + ptr));
    }
    return uses;
}

// {"type": "sphere" | "cylinder" | "cube", "file" (or a cube's "faces"), "colorspace",
// "filter", "mode", "background", "transform"}: the image pattern's own parameters validate
// the file, colour space and filter, so one set of messages serves both.
EnvironmentPtr read_environment(const Reader& r, const Registry& reg, const json& j) {
    const std::string ptr = "/environment";
    r.object(j, ptr);
    auto env = std::make_shared<EnvironmentDesc>();
    env->where = r.source() + ": " + ptr;
    const ParamSet own = r.group(j, ptr, environment_schema(),
                                 {"file", "faces", "colorspace", "filter", "transform"});
    const std::string type = own.str("type");
    env->layout = type == "sphere"     ? EnvironmentLayout::sphere
                  : type == "cylinder" ? EnvironmentLayout::cylinder
                                       : EnvironmentLayout::cube;
    env->mode = own.str("mode") == "classic" ? EnvironmentMode::classic : EnvironmentMode::traced;
    env->background = own.flag("background");
    if (j.contains("transform"))
        env->transform = resolve_placement(r.transform(j["transform"], ptr + "/transform"),
                                           r.source() + ": " + ptr + "/transform");
    const PluginInfo* image = reg.find_info(PluginKind::Pattern, "image");
    if (!image) r.fail(ptr, "the image pattern plugin is not registered");
    // The image's parameters as its schema reads them (the file resolved against the scene).
    const auto use = [&](const json& file, const std::string& at, bool face) {
        if (!file.is_string())
            r.fail(at, "expected the name of an image file, got " + Reader::shown(file));
        json p = json::object();
        p["file"] = file;
        if (j.contains("colorspace")) p["colorspace"] = j["colorspace"];
        if (j.contains("filter")) p["filter"] = j["filter"];
        return environment_image(reg, env->layout, face, r.params(p, ptr, image->schema, {}),
                                 r.source() + ": " + ptr);
    };
    if (j.contains("faces")) {
        if (env->layout != EnvironmentLayout::cube)
            r.fail(ptr + "/faces", "only a cube has faces (expected \"file\" for a " + type + ")");
        if (j.contains("file"))
            r.fail(ptr + "/file", "expected either \"file\" (a cross) or \"faces\", not both");
        const json& faces = r.object(j["faces"], ptr + "/faces");
        r.only_keys(faces, ptr + "/faces", {"+x", "-x", "+y", "-y", "+z", "-z"});
        for (const char* key : kCubeFaceKeys) {
            const std::string at = ptr + "/faces/" + key;
            if (!faces.contains(key))
                r.fail(at, "missing face (expected six: +x, -x, +y, -y, +z, -z)");
            env->images.push_back(use(faces[key], at, true));
        }
    } else {
        if (!j.contains("file"))
            r.fail(ptr, std::string("missing key \"file\"") +
                            (env->layout == EnvironmentLayout::cube
                                 ? " (a 4x3 cross image) or \"faces\" (six images)"
                                 : ""));
        env->images.push_back(use(j["file"], ptr + "/file", false));
    }
    return env;
}

Scene read_scene(const Reader& r, const Registry& reg, const json& root) {
    r.object(root, "");
    r.only_keys(root, "",
                {"description", "image", "camera", "ambient_light", "background", "environment",
                 "lights", "materials", "libraries", "objects", "atmosphere", "max_trace_level",
                 "adc_bailout", "irid_wavelength", "noise_generator"});
    Scene s;
    s.source = r.source();
    if (root.contains("description")) r.string(root["description"], "/description");
    if (root.contains("image")) {
        const ParamSet image = r.group(root["image"], "/image", image_schema());
        s.width = int(image.number("width"));
        s.height = int(image.number("height"));
    }
    if (root.contains("camera"))
        s.camera = camera_of(r.group(root["camera"], "/camera", camera_schema()));
    const ParamSet settings = r.group(root, "", settings_schema(),
                                      {"description", "image", "camera", "environment", "lights",
                                       "materials", "libraries", "objects", "atmosphere"});
    s.ambient_light = settings.vec("ambient_light");
    s.background = settings.vec("background");
    s.max_trace_level = int(settings.number("max_trace_level"));
    s.adc_bailout = settings.number("adc_bailout");
    s.irid_wavelength = settings.vec("irid_wavelength");
    s.noise_generator = int(settings.number("noise_generator"));
    if (root.contains("environment")) s.environment = read_environment(r, reg, root["environment"]);

    if (root.contains("materials")) {
        const json& mats = r.object(root["materials"], "/materials");
        for (const auto& [name, m] : mats.items()) {
            const std::string ptr = "/materials/" + pointer_token(name);
            if (!is_valid_name(name))
                r.fail(ptr,
                       "invalid material name: expected 1-64 characters of [A-Za-z0-9_-] "
                       "starting with a letter or '_'");
            s.materials.push_back(read_material(r, reg, name, m, ptr));
        }
    }
    // The library materials the scene uses, each read from its own file.
    for (const LibraryMaterial& lm : library_materials(root, r.source())) {
        const std::string ptr = "/materials/" + pointer_token(lm.name);
        const Reader lr(lm.file, reg);
        if (!is_valid_name(lm.name))
            lr.fail(ptr,
                    "invalid material name: expected 1-64 characters of [A-Za-z0-9_-] "
                    "starting with a letter or '_'");
        s.materials.push_back(read_material(lr, reg, lm.name, lm.body, ptr));
    }
    s.lights = read_uses(r, reg, root, "lights", PluginKind::Light);
    s.atmosphere = read_uses(r, reg, root, "atmosphere", PluginKind::Effect);
    if (root.contains("objects")) {
        const json& objs = root["objects"];
        if (!objs.is_array()) r.fail("/objects", "expected an array");
        for (std::size_t i = 0; i < objs.size(); ++i) {
            const std::string ptr = "/objects/" + std::to_string(i);
            s.objects.push_back(read_object(r, reg, s, r.object(objs[i], ptr), ptr));
        }
    }
    check_scene(s);
    return s;
}

}  // namespace

Scene load_scene_text(const std::string& text, const std::string& source, const Registry& reg) {
    if (text.size() > kMaxSceneFileBytes) throw InputError(scene_too_large(source, text.size()));
    return read_scene(Reader(source, reg), reg, parse_json_document(text, source));
}

Scene load_scene_file(const std::string& path, const Registry& reg) {
    return load_scene_text(read_scene_json_text(path, "scene file"), path, reg);
}

}  // namespace specula
