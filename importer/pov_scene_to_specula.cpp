// SPDX-License-Identifier: Apache-2.0
#include "importer/pov_scene_to_specula.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "materials/mapping/pattern.h"
#include "materials/model/plugin.h"
#include "materials/model/transform.h"
#include "translator/conventions.h"

namespace specula::pov {
namespace {

using json = nlohmann::json;

glm::dvec3 dv(const Vec3& v) {
    return {v[0], v[1], v[2]};
}
json arr(const glm::dvec3& v) {
    return json::array({v.x, v.y, v.z});
}
json rgb(const Vec3& c) {
    return json::array({c[0], c[1], c[2]});
}

// A POV-Ray step as Specula's (the import's convention functions).
TransformStep specula_step(const Step& s) {
    TransformStep t;
    const glm::dvec3 v(s.m[0], s.m[1], s.m[2]);
    switch (s.kind) {
        case Step::Kind::Translate:
            t.kind = TransformStep::Kind::Translate;
            t.v = from_pov(v);
            break;
        case Step::Kind::Rotate:
            t.kind = TransformStep::Kind::Rotate;
            t.v = rotation_from_pov(v);
            break;
        case Step::Kind::Scale:
            t.kind = TransformStep::Kind::Scale;
            t.v = v;
            break;
        case Step::Kind::Matrix:
            t.kind = TransformStep::Kind::Matrix;
            t.m = matrix_from_pov(s.m);
            break;
        case Step::Kind::Warp:  // only in a pattern's steps, which this never reads
            throw std::logic_error("a warp among an object's transformations");
    }
    return t;
}

Transform placement(const std::vector<Step>& steps, const Position& at) {
    std::vector<TransformStep> out;
    for (const Step& s : steps)
        out.push_back(specula_step(s));
    try {
        return Transform(out);
    } catch (const std::invalid_argument&) {
        throw SyntaxError(at, "the transformations make the object singular");
    }
}

// The POV-Ray matrix step of `m` (Specula's frame, column vectors), or none for the identity.
std::optional<Step> pov_step(const glm::dmat4& m) {
    std::array<double, 12> s{};
    bool identity = true;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j) {
            s[std::size_t(3 * i + j)] = m[i][j];
            const double want = i == j ? 1.0 : 0.0;
            identity = identity && std::abs(m[i][j] - want) <= 1e-15;
        }
    if (identity) return std::nullopt;
    Step out;
    out.kind = Step::Kind::Matrix;
    out.m = pov_matrix(s);
    return out;
}

// One object after flattening: its own shape, its placement in the world, and each texture
// layer with the steps that move it in the world.
struct Flat {
    const Object* shape = nullptr;
    std::vector<Step> world;
    std::vector<TextureLayer> layers;
    std::vector<std::vector<Step>> layer_world;
    std::optional<Interior> interior;
};

void flatten(const Object& o, const std::vector<Step>& outer, const Flat* inherited,
             std::vector<Flat>& out) {
    Flat f;
    f.world = o.transform;
    f.world.insert(f.world.end(), outer.begin(), outer.end());
    if (o.texture) {
        for (std::size_t i = 0; i < o.texture->layers.size(); ++i) {
            f.layers.push_back(o.texture->layers[i]);
            std::vector<Step> w(o.transform.begin() +
                                    std::ptrdiff_t(std::min(o.layer_steps[i], o.transform.size())),
                                o.transform.end());
            w.insert(w.end(), outer.begin(), outer.end());
            f.layer_world.push_back(std::move(w));
        }
    } else if (inherited) {
        f.layers = inherited->layers;
        f.layer_world = inherited->layer_world;
    }
    f.interior = o.interior ? o.interior : inherited ? inherited->interior : std::nullopt;
    if (o.kind != Object::Kind::Union) {
        f.shape = &o;
        out.push_back(std::move(f));
        return;
    }
    for (const Object& c : o.children)
        flatten(c, f.world, &f, out);
}

// Each pattern that reads POV-Ray's noise and names no generator takes the scene's.
void default_generator(Pattern& p, int generator, const Registry& reg) {
    if (generator == 2 || p.name.empty() || p.numbers.count("noise_generator")) return;
    const std::string plugin = p.name == "bozo" ? "noise" : p.name;
    const PatternPlugin* pp = reg.find<PatternPlugin>(plugin);
    if (pp && pp->info().schema.find("noise_generator")) {
        Vec v;
        v.size = 1;
        v.v[0] = generator;
        p.numbers["noise_generator"] = v;
    }
}

json shape_json(const Object& o) {
    switch (o.kind) {
        case Object::Kind::Sphere:
            return {{"type", "sphere"}, {"center", arr(from_pov(dv(o.a)))}, {"radius", o.r}};
        case Object::Kind::Plane: {
            const glm::dvec3 n = glm::normalize(dv(o.a));
            return {{"type", "plane"}, {"normal", arr(from_pov(n))}, {"offset", o.r}};
        }
        case Object::Kind::Box: {
            const glm::dvec3 a = from_pov(dv(o.a)), b = from_pov(dv(o.b));
            const glm::dvec3 lo = glm::min(a, b), hi = glm::max(a, b);
            if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z))
                throw SyntaxError(o.at, "a box with two corners level on an axis has no inside");
            return {{"type", "box"}, {"min", arr(lo)}, {"max", arr(hi)}};
        }
        case Object::Kind::Mesh:
        case Object::Kind::Union:
            break;
    }
    return {};
}

void put(std::string& s, double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", x);
    s += b;
}

// A mesh2 as an OBJ in Specula's frame: the same vertices, normals, uvs and faces in the same
// order, 1-based.
std::string obj_text(const Mesh2& m) {
    std::string s = "# Imported from a POV-Ray mesh2 by specula import\n";
    const auto line = [&](const char* kind, std::initializer_list<double> xs) {
        s += kind;
        for (double x : xs) {
            s += ' ';
            put(s, x);
        }
        s += '\n';
    };
    for (const Vec3& v : m.vertices) {
        const glm::dvec3 p = from_pov(dv(v));
        line("v", {p.x, p.y, p.z});
    }
    for (const auto& t : m.uvs)
        line("vt", {t[0], t[1]});
    for (const Vec3& v : m.normals) {
        const glm::dvec3 n = from_pov(dv(v));
        line("vn", {n.x, n.y, n.z});
    }
    const auto& uvi = m.uv_indices.empty() ? m.faces : m.uv_indices;
    const auto& ni = m.normal_indices.empty() ? m.faces : m.normal_indices;
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        s += 'f';
        for (int k = 0; k < 3; ++k) {
            s += ' ' + std::to_string(m.faces[f][std::size_t(k)] + 1);
            if (!m.uvs.empty() || !m.normals.empty()) s += '/';
            if (!m.uvs.empty()) s += std::to_string(uvi[f][std::size_t(k)] + 1);
            if (!m.normals.empty()) s += '/' + std::to_string(ni[f][std::size_t(k)] + 1);
        }
        s += '\n';
    }
    return s;
}

json camera_json(const SceneItems& s) {
    const Camera c = s.camera ? *s.camera : Camera{};
    const Transform t = placement(c.transform, c.at);
    const glm::dvec3 dir = dv(c.direction);
    const glm::dvec3 look = c.look_at ? dv(*c.look_at) : dv(c.location) + dir;
    const double dl = glm::length(dir), rl = glm::length(dv(c.right));
    if (!(dl > 0) || !(rl > 0))
        throw SyntaxError(c.at, "a camera's direction and right must not be zero");
    // Without an angle, POV-Ray's field of view is the one direction and right span.
    const double angle =
        c.angle ? *c.angle : 2.0 * std::atan(0.5 * rl / dl) * 180.0 / 3.14159265358979323846;
    return {{"location", arr(t.point(from_pov(dv(c.location))))},
            {"look_at", arr(t.point(from_pov(look)))},
            {"sky", arr(t.vector(from_pov(dv(c.sky))))},
            {"right", arr(t.vector(from_pov(dv(c.right))))},
            {"up", arr(t.vector(from_pov(dv(c.up))))},
            {"angle", angle}};
}

json light_json(const Light& l) {
    const Transform t = placement(l.transform, l.at);
    const glm::dvec3 pos = t.point(from_pov(dv(l.position)));
    json j;
    if (l.parallel) {
        if (l.area || l.kind == Light::Kind::Spot)
            throw SyntaxError(l.at, "a parallel spot or area light is not supported by import");
        const glm::dvec3 d = t.point(from_pov(dv(l.point_at))) - pos;
        if (!(glm::length(d) > 0))
            throw SyntaxError(l.at, "a parallel light's point_at must differ from its position");
        j = {{"type", "directional"}, {"direction", arr(d)}};
    } else if (l.area) {
        if (l.kind == Light::Kind::Spot)
            throw SyntaxError(l.at, "an area spotlight is not supported by import");
        j = {{"type", "area"},
             {"position", arr(pos)},
             {"axis1", arr(t.vector(from_pov(dv(l.axis1))))},
             {"axis2", arr(t.vector(from_pov(dv(l.axis2))))},
             {"samples1", l.size1},
             {"samples2", l.size2}};
        if (l.jitter) j["jitter"] = true;
    } else if (l.kind == Light::Kind::Spot) {
        j = {{"type", "spot"},
             {"position", arr(pos)},
             {"point_at", arr(t.point(from_pov(dv(l.point_at))))},
             {"radius", l.radius},
             {"falloff", l.falloff},
             {"tightness", l.tightness}};
    } else {
        j = {{"type", "point"}, {"position", arr(pos)}};
    }
    j["color"] = rgb(l.colour);
    if (l.shadowless) j["shadows"] = false;
    // POV-Ray fades a light only when both are positive.
    if (l.fade_distance > 0 && l.fade_power > 0) {
        if (l.parallel)
            throw SyntaxError(l.at, "a fading parallel light is not supported by import");
        j["fade_distance"] = l.fade_distance;
        j["fade_power"] = l.fade_power;
    }
    return j;
}

json fog_json(const Fog& f) {
    json j = {{"type", f.type == 1 ? "fog" : "ground_fog"},
              {"distance", f.distance},
              {"color", json::array({f.colour[0], f.colour[1], f.colour[2]})},
              {"filter", f.colour[3]},
              {"transmit", f.colour[4]}};
    if (f.type == 2) {
        if (!(f.alt > 0)) throw SyntaxError(f.at, "a ground fog needs a positive fog_alt");
        j["offset"] = f.offset;
        j["altitude"] = f.alt;
        j["up"] = arr(from_pov(dv(f.up)));
    }
    return j;
}

// A sky_sphere's image as the environment map: POV-Ray reads its pigment at the ray's
// direction taken back through the sky's steps, as Specula's environment transform does.
json environment_json(const SkySphere& sky) {
    const Pattern& p = *sky.pigment.pattern;
    const auto type = p.strings.find("map_type");
    if (type == p.strings.end())
        throw SyntaxError(p.at,
                          "a sky_sphere image with map_type 0 (planar) is not supported "
                          "by import");
    if (p.uv || p.strings.count("once"))
        throw SyntaxError(p.at,
                          "a sky_sphere image with uv_mapping or once is not supported "
                          "by import");
    json j = {{"type", type->second == "spherical" ? "sphere" : "cylinder"}};
    for (const char* k : {"file", "filter", "colorspace"})
        if (const auto it = p.strings.find(k); it != p.strings.end()) j[k] = it->second;
    // Specula's cylinder reads t = (1 + y) / 2 where POV-Ray's map_type 2 reads y: its layout,
    // undone first, leaves the pigment's and the sky's steps as POV-Ray applies them.
    std::vector<Step> steps;
    if (type->second == "cylindrical") {
        Step up, half;
        up.kind = Step::Kind::Translate;
        up.m[1] = 1;
        half.kind = Step::Kind::Scale;
        half.m = {1, 0.5, 1};
        steps = {up, half};
    }
    steps.insert(steps.end(), p.transform.begin(), p.transform.end());
    steps.insert(steps.end(), sky.transform.begin(), sky.transform.end());
    const json t = transform_json(steps);
    if (!t.empty()) j["transform"] = t;
    return j;
}

}  // namespace

json scene_to_specula(const SceneItems& s, const SceneImport& o) {
    const Registry& reg = *o.registry;
    json scene = {{"image", {{"width", o.width}, {"height", o.height}}}};
    scene["camera"] = camera_json(s);
    if (s.background) scene["background"] = rgb(*s.background);
    if (s.sky_sphere) scene["environment"] = environment_json(*s.sky_sphere);
    scene["ambient_light"] = rgb(s.ambient_light);
    scene["max_trace_level"] = s.max_trace_level;
    scene["adc_bailout"] = s.adc_bailout;
    if (s.irid_wavelength) scene["irid_wavelength"] = rgb(*s.irid_wavelength);
    if (s.noise_generator != 2) scene["noise_generator"] = s.noise_generator;
    json lights = json::array();
    for (const Light& l : s.lights)
        lights.push_back(light_json(l));
    scene["lights"] = lights;
    if (!s.fogs.empty()) {
        json a = json::array();
        for (const Fog& f : s.fogs)
            a.push_back(fog_json(f));
        scene["atmosphere"] = a;
    }
    std::vector<Flat> flat;
    for (const Object& obj : s.objects)
        flatten(obj, {}, nullptr, flat);
    json materials = json::object();
    json objects = json::array();
    int meshes = 0;
    for (std::size_t i = 0; i < flat.size(); ++i) {
        const Flat& f = flat[i];
        const Transform world = placement(f.world, f.shape->at);
        // Each layer's pattern is placed relative to the object: its own steps, then the
        // object's placement undone and the steps that move the layer done.
        Material m;
        m.interior = f.interior;
        Texture tx;
        for (std::size_t k = 0; k < f.layers.size(); ++k) {
            TextureLayer l = f.layers[k];
            const Transform moved = placement(f.layer_world[k], f.shape->at);
            if (const auto step = pov_step(world.inverse() * moved.matrix()))
                l.transform.push_back(*step);
            for (std::optional<Pigment>* pg : {&l.pigment})
                if (*pg && (*pg)->pattern)
                    default_generator(*(*pg)->pattern, s.noise_generator, reg);
            if (l.normal) default_generator(l.normal->pattern, s.noise_generator, reg);
            tx.layers.push_back(std::move(l));
        }
        if (tx.layers.empty()) tx.layers.push_back(TextureLayer{});
        m.texture = tx;
        const std::string name = "object" + std::to_string(i);
        std::map<std::string, json> made = to_specula(name, m, reg, o.default_maps);
        std::string use = name;
        // An object whose single-layer material another already has shares it.
        if (made.size() == 1)
            for (const auto& [n, existing] : materials.items())
                if (existing == made.at(name)) {
                    use = n;
                    break;
                }
        if (use == name)
            for (auto& [n, mj] : made)
                materials[n] = std::move(mj);
        json obj;
        if (f.shape->kind == Object::Kind::Mesh) {
            if (!o.files)
                throw SyntaxError(f.shape->at,
                                  "a mesh2 is imported as an OBJ file beside the "
                                  "scene, and this import writes no files");
            const std::string path = o.mesh_base + "-mesh" + std::to_string(meshes++) + ".obj";
            o.files->emplace_back(path, obj_text(*f.shape->mesh));
            // POV-Ray shades a mesh2 with normals smoothly and one without flat.
            obj = {{"type", "mesh"},
                   {"file", std::filesystem::path(path).filename().string()},
                   {"shading", f.shape->mesh->normals.empty() ? "flat" : "phong"}};
            if (!f.shape->mesh->normals.empty()) obj["normals"] = "file";
        } else {
            obj = shape_json(*f.shape);
        }
        obj["material"] = use;
        const json t = transform_json(f.world);
        if (!t.empty()) obj["transform"] = t;
        objects.push_back(obj);
    }
    scene["materials"] = materials;
    scene["objects"] = objects;
    return scene;
}

}  // namespace specula::pov
