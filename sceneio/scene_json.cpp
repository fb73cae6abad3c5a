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
#include "sceneio/scene_reader.h"

namespace specula {
namespace {

using sceneio_detail::Reader;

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
