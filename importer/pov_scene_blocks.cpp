// SPDX-License-Identifier: Apache-2.0
// The scene items of POV-Ray's language: camera, light_source, global_settings, background,
// fog, and the objects sphere, plane, box, union and object { Identifier }, each with the
// keywords and defaults of POV-Ray 3.7 (docs/povray-semantics.md, docs/povray-import.md).
// Keywords a scene may hold that Specula has no counterpart for stop with "file:line:column:
// ... is not supported by import".
#include <cmath>
#include <set>
#include <string>

#include "importer/pov_parser.h"

namespace specula::pov {

namespace {

// The shapes and scene items of POV-Ray's language that import does not read.
bool other_scene_item(const Token& t) {
    static const std::set<std::string> n = {"sky_sphere",
                                            "media",
                                            "photons",
                                            "radiosity",
                                            "rainbow",
                                            "default",
                                            "mesh",
                                            "mesh2",
                                            "cylinder",
                                            "cone",
                                            "torus",
                                            "merge",
                                            "difference",
                                            "intersection",
                                            "polygon",
                                            "triangle",
                                            "smooth_triangle",
                                            "disc",
                                            "height_field",
                                            "isosurface",
                                            "text",
                                            "lathe",
                                            "sor",
                                            "prism",
                                            "superellipsoid",
                                            "blob",
                                            "quadric",
                                            "poly",
                                            "cubic",
                                            "quartic",
                                            "bicubic_patch",
                                            "julia_fractal",
                                            "sphere_sweep",
                                            "ovus",
                                            "parametric",
                                            "light_group"};
    return t.kind == Token::Kind::Identifier && n.count(t.text);
}

}  // namespace

Vec3 Parser::vec3() {
    const Vec v = vector(3);
    return {v.v[0], v.v[1], v.v[2]};
}

bool Parser::object_keyword(const Token& t) const {
    return t.kind == Token::Kind::Identifier &&
           (t.text == "sphere" || t.text == "plane" || t.text == "box" || t.text == "union" ||
            t.text == "object" || t.text == "mesh2");
}

bool Parser::scene_item(const Token& t) {
    if (t.kind != Token::Kind::Identifier) return false;
    if (object_keyword(t)) {
        m_scene.objects.push_back(object(t));
    } else if (t.text == "camera") {
        if (m_scene.camera)
            throw SyntaxError(t.at,
                              "a second camera (POV-Ray renders the last; import takes "
                              "one)");
        m_scene.camera = camera(t);
    } else if (t.text == "light_source") {
        m_scene.lights.push_back(light_source(t));
    } else if (t.text == "global_settings") {
        global_settings(t);
    } else if (t.text == "background") {
        expect_open("background");
        const std::array<double, 5> c = colour();
        m_scene.background = Vec3{c[0], c[1], c[2]};
        expect_symbol("}");
    } else if (t.text == "fog") {
        m_scene.fogs.push_back(fog(t));
    } else if (t.text == "sky_sphere") {
        if (m_scene.sky_sphere) unsupported(t, "a second sky_sphere");
        m_scene.sky_sphere = sky_sphere(t);
    } else if (other_scene_item(t)) {
        unsupported(t, "the scene item '" + t.text + "'");
    } else {
        return false;
    }
    return true;
}

Object Parser::object(const Token& k) {
    expect_open(k.text.c_str());
    Object o;
    o.at = k.at;
    if (k.text == "object") {
        const Token id = next();
        const Value* v = id.kind == Token::Kind::Identifier ? lookup(id.text) : nullptr;
        if (!v) expected(id, "an object identifier in 'object { }'");
        if (!std::holds_alternative<Object>(*v))
            expected(id, std::string("an object identifier, not ") + describe(*v));
        o = std::get<Object>(*v);
        o.at = k.at;
    } else if (k.text == "sphere") {
        o.kind = Object::Kind::Sphere;
        o.a = vec3();
        expect_symbol(",");
        o.r = number();
        if (!(o.r > 0)) throw SyntaxError(k.at, "a sphere's radius must be positive");
    } else if (k.text == "plane") {
        o.kind = Object::Kind::Plane;
        o.a = vec3();
        expect_symbol(",");
        o.r = number();
        const double len = std::sqrt(o.a[0] * o.a[0] + o.a[1] * o.a[1] + o.a[2] * o.a[2]);
        if (!(len > 0)) throw SyntaxError(k.at, "a plane's normal must not be zero");
    } else if (k.text == "box") {
        o.kind = Object::Kind::Box;
        o.a = vec3();
        expect_symbol(",");
        o.b = vec3();
    } else if (k.text == "mesh2") {
        o.kind = Object::Kind::Mesh;
        o.mesh = mesh2();
    } else {  // union
        o.kind = Object::Kind::Union;
        for (;;) {
            if (object_keyword(peek())) {
                o.children.push_back(object(next()));
            } else if (other_scene_item(peek())) {
                const Token t = next();
                unsupported(t, "the object '" + t.text + "'");
            } else {
                break;
            }
        }
        if (o.children.empty()) throw SyntaxError(k.at, "a union needs at least one object");
    }
    for (;;) {
        const Token t = next();
        if (t.symbol("}")) return o;
        if (o.kind == Object::Kind::Union && object_keyword(t)) {
            o.children.push_back(object(t));
            continue;
        }
        if (o.kind == Object::Kind::Union && other_scene_item(t))
            unsupported(t, "the object '" + t.text + "'");
        object_modifier(o, t);
    }
}

void Parser::object_modifier(Object& o, const Token& t) {
    if (transform_step(o.transform, t)) return;
    // The layer a pigment, normal or finish on the object itself modifies.
    const auto only_layer = [&]() -> TextureLayer& {
        if (!o.texture) {
            o.texture = Texture{{TextureLayer{}}};
            o.texture->layers[0].at = t.at;
            o.layer_steps = {o.transform.size()};
        }
        if (o.texture->layers.size() != 1)
            unsupported(t, "'" + t.text + "' on an object with a layered texture");
        return o.texture->layers[0];
    };
    if (t.word("texture")) {
        // Textures written one after another on an object are its layers, bottom first.
        Texture tx = texture(t);
        if (!o.texture) {
            o.texture = Texture{};
            o.layer_steps.clear();
        }
        for (TextureLayer& l : tx.layers) {
            o.texture->layers.push_back(std::move(l));
            o.layer_steps.push_back(o.transform.size());
        }
    } else if (t.word("pigment") || t.word("normal")) {
        TextureLayer& l = only_layer();
        if (l.pattern) unsupported(t, "'" + t.text + "' on an object with a patterned texture");
        // The block modifies the texture's pigment or normal where the object's steps so far
        // have moved it; they do not move the block's own.
        settle_steps(l, l.transform);
        l.transform.clear();
        const std::vector<Step> moved(
            o.transform.begin() + std::ptrdiff_t(std::min(o.layer_steps[0], o.transform.size())),
            o.transform.end());
        settle_steps(l, moved);
        o.layer_steps[0] = o.transform.size();
        if (t.text == "pigment")
            l.pigment = pigment(t, l.pigment ? &*l.pigment : nullptr);
        else
            l.normal = normal(t, l.normal ? &*l.normal : nullptr);
    } else if (t.word("finish")) {
        TextureLayer& l = only_layer();
        l.finish = finish(t, l.finish ? &*l.finish : nullptr);
    } else if (t.word("interior")) {
        o.interior = interior(t);
    } else if (t.word("material")) {
        const Material m = material(t);
        if (m.texture) {
            o.texture = *m.texture;
            o.layer_steps.assign(o.texture->layers.size(), o.transform.size());
        }
        if (m.interior) o.interior = *m.interior;
    } else if (t.word("hollow")) {
        // Hollow matters to media inside an object, which import does not read.
        if (starts_float(peek())) number();
    } else if (t.word("no_shadow") || t.word("no_image") || t.word("no_reflection") ||
               t.word("inverse") || t.word("double_illuminate") || t.word("clipped_by") ||
               t.word("bounded_by") || t.word("photons") || t.word("radiosity") ||
               t.word("interior_texture") || t.word("texture_list") || t.word("uv_mapping") ||
               t.word("sturm") || t.word("open") || t.word("split_union")) {
        unsupported(t, "'" + t.text + "' on an object");
    } else {
        expected(t,
                 "texture, pigment, finish, normal, interior, material, a transformation or "
                 "'}' in an object");
    }
}

Camera Parser::camera(const Token& k) {
    expect_open("camera");
    Camera c;
    c.at = k.at;
    for (;;) {
        const Token t = next();
        if (t.symbol("}")) return c;
        if (transform_step(c.transform, t)) continue;
        if (t.word("perspective")) continue;
        if (t.word("location")) {
            c.location = vec3();
        } else if (t.word("look_at")) {
            c.look_at = vec3();
        } else if (t.word("direction")) {
            c.direction = vec3();
        } else if (t.word("right")) {
            c.right = vec3();
        } else if (t.word("up")) {
            c.up = vec3();
        } else if (t.word("sky")) {
            c.sky = vec3();
        } else if (t.word("angle")) {
            c.angle = number();
        } else if (t.word("orthographic") || t.word("fisheye") || t.word("ultra_wide_angle") ||
                   t.word("omnimax") || t.word("panoramic") || t.word("cylinder") ||
                   t.word("spherical") || t.word("mesh_camera") || t.word("focal_point") ||
                   t.word("aperture") || t.word("blur_samples") || t.word("normal")) {
            unsupported(t, "the camera's '" + t.text + "'");
        } else {
            expected(t,
                     "location, look_at, direction, right, up, sky, angle, a transformation "
                     "or '}' in a camera");
        }
    }
}

Light Parser::light_source(const Token& k) {
    expect_open("light_source");
    Light l;
    l.at = k.at;
    l.position = vec3();
    if (peek().symbol(",")) next();
    const std::array<double, 5> c = colour();
    l.colour = {c[0], c[1], c[2]};
    for (;;) {
        const Token t = next();
        if (t.symbol("}")) return l;
        if (transform_step(l.transform, t)) continue;
        if (t.word("spotlight")) {
            // POV-Ray sets the spot's defaults here: a radius written before is lost.
            l.kind = Light::Kind::Spot;
            l.radius = 30;
            l.falloff = 45;
            l.tightness = 0;
        } else if (t.word("parallel")) {
            l.parallel = true;
        } else if (t.word("point_at")) {
            // Read only by spots and parallel lights, as POV-Ray does.
            const Vec3 p = vec3();
            if (l.kind == Light::Kind::Spot || l.parallel) l.point_at = p;
        } else if (t.word("radius") || t.word("falloff") || t.word("tightness")) {
            const double v = number();
            if (l.kind != Light::Kind::Spot) continue;
            (t.text == "radius" ? l.radius : t.text == "falloff" ? l.falloff : l.tightness) = v;
        } else if (t.word("shadowless")) {
            l.shadowless = true;
        } else if (t.word("fade_distance")) {
            l.fade_distance = number();
        } else if (t.word("fade_power")) {
            l.fade_power = number();
        } else if (t.word("area_light")) {
            l.area = true;
            l.axis1 = vec3();
            expect_symbol(",");
            l.axis2 = vec3();
            expect_symbol(",");
            l.size1 = int(number());
            expect_symbol(",");
            l.size2 = int(number());
            if (l.size1 < 1 || l.size2 < 1)
                throw SyntaxError(t.at, "an area light needs at least one sample on each axis");
        } else if (t.word("jitter")) {
            l.jitter = true;
        } else if (t.word("adaptive") || t.word("circular") || t.word("orient") ||
                   t.word("area_illumination") || t.word("cylinder") || t.word("fill_light") ||
                   t.word("looks_like") || t.word("projected_through") ||
                   t.word("media_interaction") || t.word("media_attenuation") ||
                   t.word("photons")) {
            unsupported(t, "the light's '" + t.text + "'");
        } else {
            expected(t, "a light_source keyword or '}'");
        }
    }
}

void Parser::global_settings(const Token& k) {
    expect_open("global_settings");
    for (;;) {
        const Token t = next();
        if (t.symbol("}")) return;
        if (t.word("assumed_gamma")) {
            const double g = number();
            if (g != 1.0)
                throw SyntaxError(t.at,
                                  "assumed_gamma other than 1 is not supported by import "
                                  "(Specula shades in linear light, as POV-Ray does at 1)");
        } else if (t.word("ambient_light")) {
            const std::array<double, 5> c = colour();
            m_scene.ambient_light = {c[0], c[1], c[2]};
        } else if (t.word("max_trace_level")) {
            m_scene.max_trace_level = int(number());
        } else if (t.word("adc_bailout")) {
            m_scene.adc_bailout = number();
        } else if (t.word("irid_wavelength")) {
            const std::array<double, 5> c = colour();
            m_scene.irid_wavelength = Vec3{c[0], c[1], c[2]};
        } else if (t.word("noise_generator")) {
            m_scene.noise_generator = int(number());
        } else if (t.word("charset") || t.word("max_intersections")) {
            next();  // neither changes the picture
        } else if (t.word("number_of_waves")) {
            unsupported(t, "'number_of_waves'");
        } else if (t.word("radiosity") || t.word("photons") || t.word("hf_gray_16") ||
                   t.word("subsurface") || t.word("mm_per_unit")) {
            unsupported(t, "the global setting '" + t.text + "'");
        } else {
            expected(t, "a global setting or '}'");
        }
    }
}

Fog Parser::fog(const Token& k) {
    expect_open("fog");
    Fog f;
    f.at = k.at;
    for (;;) {
        const Token t = next();
        if (t.symbol("}")) break;
        if (t.word("fog_type")) {
            f.type = int(number());
            if (f.type != 1 && f.type != 2) throw SyntaxError(t.at, "fog_type is 1 or 2");
        } else if (t.word("distance")) {
            f.distance = number();
        } else if (t.word("fog_offset")) {
            f.offset = number();
        } else if (t.word("fog_alt")) {
            f.alt = number();
        } else if (t.word("up")) {
            f.up = vec3();
        } else if (t.word("color") || t.word("colour") || t.word("rgb") || t.word("rgbf") ||
                   t.word("rgbt") || t.word("rgbft") || t.word("srgb")) {
            unget(t);
            f.colour = colour();
        } else if (t.word("turbulence") || t.word("turb_depth") || t.word("octaves") ||
                   t.word("omega") || t.word("lambda")) {
            unsupported(t, "a fog's '" + t.text + "'");
        } else {
            std::vector<Step> steps;
            if (transform_step(steps, t)) unsupported(t, "a transformed fog");
            expected(t, "a fog keyword or '}'");
        }
    }
    if (!(f.distance > 0)) throw SyntaxError(k.at, "a fog needs a positive distance");
    return f;
}

}  // namespace specula::pov
