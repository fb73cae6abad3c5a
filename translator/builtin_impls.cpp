// SPDX-License-Identifier: Apache-2.0
// POV-Ray implementations of the built-in plugins: each one's template from povray_templates/
// and, where POV-Ray wants a derived value, the named conversion from conventions.h.
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>

#include <glm/geometric.hpp>

#include "materials/error.h"
#include "materials/image_colorspace.h"
#include "materials/wave.h"
#include "translator/mesh_sdl.h"
#include "translator/pov_impl.h"
#include "translator/procedural_sdl.h"
#include "translator/sdl.h"

namespace specula {
namespace {

void shadowless(const ParamSet& p, TemplateArgs& a) {
    a.erase("shadows");
    a["shadowless"] = p.flag("shadows") ? "" : "\n  shadowless";
}

// Shadows, and attenuation as POV-Ray's fade plus a colour scale (conventions.h: pov_fade).
void positional_light(const ParamSet& p, const PovContext& ctx, TemplateArgs& a) {
    shadowless(p, a);
    const Attenuation att = read_attenuation(p);
    const std::optional<PovFade> f = pov_fade(att);
    if (!f)
        throw InputError(ctx.where + ": attenuation 1/(" + sdl_number(att.a0) + " + " +
                         sdl_number(att.a1) + " d + " + sdl_number(att.a2) + " d^2)" +
                         (att.has_fade() ? " combined with a fade" : "") +
                         " has no POV-Ray equivalent: POV-Ray's fade expresses one power of d "
                         "with a0 > 0 (docs/povray-mapping.md)");
    for (const char* k : {"fade_distance", "fade_power", "atten_a0", "atten_a1", "atten_a2"})
        a.erase(k);
    a["color"] = sdl_vector(p.vec("color") * f->color_scale);
    a["fade"] = f->power > 0 ? "\n  fade_distance " + sdl_number(f->distance) + " fade_power " +
                                   sdl_number(f->power)
                             : "";
}

// The file type keyword POV-Ray reads the image with, from its extension.
std::string image_format(const std::string& file, const PovContext& ctx) {
    const std::string ext = lower_extension(file);
    if (ext == ".png") return "png";
    if (ext == ".jpg" || ext == ".jpeg") return "jpeg";
    if (ext == ".exr") return "exr";
    if (ext == ".tif" || ext == ".tiff") return "tiff";
    throw InputError(ctx.where + "/file: " + file +
                     ": expected a PNG, JPEG, OpenEXR or TIFF file for POV-Ray's image_map");
}

// image_map's decoding and options. POV-Ray decodes exactly two of the spaces a texture can
// declare: the sRGB curve (`gamma srgb`) and linear (`gamma 1.0`), both on Rec.709 primaries.
// Everything else (ACEScg, Radiance HDR, whose mantissa POV-Ray decodes half a step above
// OpenImageIO, POVRAY.md 9.3) is read from a linear copy converted by OCIO, baked beside the .pov.
void image_map(const ParamSet& p, const PovContext& ctx, TemplateArgs& a) {
    std::string file = p.str("file");
    const std::string space = image_colorspace(file, p.str("colorspace"));
    const std::string ext = lower_extension(file);
    const bool srgb = space == "srgb_tx" || space == "sRGB" || space == "srgb_texture";
    // Raw data (a height map) is read as stored, which `gamma 1.0` gives: value / 255.
    const bool linear = space == "lin_rec709" || space == "linear" || space == "lin_srgb" ||
                        space == "scene_linear_rec709" || space == "raw" || space == "data";
    if (ext == ".hdr" || !(srgb || linear)) {
        if (!ctx.bakes)
            throw InputError(ctx.where + "/file: " + file + " (" + space +
                             ") needs a linear copy POV-Ray can read; `specula export` and "
                             "`specula validate` write it beside the .pov");
        const std::filesystem::path target = std::filesystem::path(ctx.bake_dir) /
                                             ("texture" + std::to_string(ctx.bakes->size()) + "_" +
                                              std::filesystem::path(file).stem().string() + ".exr");
        ctx.bakes->push_back({file, space, target.string(), ctx.where});
        file = target.string();
        a["gamma"] = "1.0";
    } else {
        a["gamma"] = srgb ? "srgb" : "1.0";
    }
    a["file"] = sdl_string(std::filesystem::absolute(file).lexically_normal().string(), "file");
    a["format"] = image_format(file, ctx);
    const std::string map = p.str("map_type");
    std::string options = " map_type " + std::string(map == "spherical"     ? "1"
                                                     : map == "cylindrical" ? "2"
                                                                            : "0");
    const std::string filter = p.str("filter");
    if (filter == "bilinear") options += " interpolate 2";
    if (filter == "bicubic") options += " interpolate 3";
    // POV-Ray has no footprint filter: it anti-aliases by supersampling the pixel instead.
    if (filter == "mipmap" || filter == "anisotropic" || filter == "sat")
        options += " interpolate 2  // Specula's " + filter + " filter: no POV-Ray form";
    if (p.flag("once")) options += " once";
    a["options"] = options;
    // The texture-surface transformation: POV-Ray's matrix rows are the images of x, y, z and
    // the translation, so (s, t) -> (a_u s + b_u t + c_u, a_v s + b_v t + c_v) reads directly;
    // z is left alone, which makes the z mirror between the frames irrelevant.
    const glm::dvec3 u = p.vec("u_from_st"), v = p.vec("v_from_st");
    a["surface"] = u == glm::dvec3(1, 0, 0) && v == glm::dvec3(0, 1, 0)
                       ? ""
                       : " matrix <" + sdl_number(u.x) + ", " + sdl_number(v.x) + ", 0, " +
                             sdl_number(u.y) + ", " + sdl_number(v.y) + ", 0, 0, 0, 1, " +
                             sdl_number(u.z) + ", " + sdl_number(v.z) + ", 0>";
    for (const char* k : {"colorspace", "map_type", "filter", "once", "u_from_st", "v_from_st"})
        a.erase(k);
}

std::map<std::string, std::unique_ptr<PovImpl>> make_table() {
    std::map<std::string, std::unique_ptr<PovImpl>> t;
    auto add = [&](const std::string& key, const std::string& path, PovImpl::Derive d = {}) {
        t[key] = std::make_unique<PovImpl>(path, builtin_template(path), std::move(d));
    };
    add("term/phong", "terms/phong.pov", [](const ParamSet& p, const PovContext&, TemplateArgs& a) {
        a.erase("ns");
        a["phong_size"] = sdl_number(phong_size_from_ns(p.number("ns")));
    });
    add("term/blinn_phong", "terms/blinn_phong.pov",
        [](const ParamSet& p, const PovContext&, TemplateArgs& a) {
            a.erase("ns");
            a["roughness"] = sdl_number(roughness_from_blinn_ns(p.number("ns")));
        });
    add("term/mirror", "terms/mirror.pov",
        [](const ParamSet& p, const PovContext& ctx, TemplateArgs& a) {
            if (p.flag("schlick"))
                throw InputError(ctx.where +
                                 "/schlick: Schlick's Fresnel approximation has no "
                                 "POV-Ray equivalent (POV-Ray's fresnel is the exact formula); "
                                 "use \"schlick\": false to export");
            a.erase("schlick");
            a["fresnel"] = p.flag("fresnel") ? " fresnel on" : "";
        });
    add("light/point", "lights/point.pov", positional_light);
    add("light/spot", "lights/spot.pov", positional_light);
    add("light/warn_spot", "lights/warn_spot.pov", positional_light);
    add("light/area", "lights/area.pov",
        [](const ParamSet& p, const PovContext& ctx, TemplateArgs& a) {
            positional_light(p, ctx, a);
            // POV-Ray's jitter is unseeded (POVRAY.md 3.1): the seed has no SDL form.
            a.erase("seed");
            a["jitter"] = p.flag("jitter") ? "\n  jitter" : "";
        });
    add("light/directional", "lights/directional.pov",
        [](const ParamSet& p, const PovContext& ctx, TemplateArgs& a) {
            shadowless(p, a);
            const glm::dvec3 dir = p.vec("direction");
            const glm::dvec3 center = parallel_light_center(ctx.bounds, dir);
            a.erase("direction");
            a["center"] = sdl_vector(to_pov(center));
            a["point_at"] = sdl_vector(to_pov(center + glm::normalize(dir)));
        });
    add("shape/plane", "shapes/plane.pov",
        [](const ParamSet& p, const PovContext&, TemplateArgs& a) {
            // Specula's plane is normal . P = offset for the normal as written; POV-Ray
            // normalises the normal and keeps the distance, so both are divided by its length.
            const double len = glm::length(p.vec("normal"));
            a["normal"] = sdl_vector(to_pov(p.vec("normal") / len));
            a["offset"] = sdl_number(p.number("offset") / len);
        });
    add("shape/box", "shapes/box.pov", [](const ParamSet& p, const PovContext&, TemplateArgs& a) {
        // Mirroring z swaps which corner is lower in z; POV-Ray would sort them, we write
        // them sorted so the SDL reads as a min and a max.
        const glm::dvec3 lo = p.vec("min"), hi = p.vec("max");
        a["min"] = sdl_vector({lo.x, lo.y, -hi.z});
        a["max"] = sdl_vector({hi.x, hi.y, -lo.z});
    });
    add("shape/mesh", "shapes/mesh.pov", pov_mesh_args);
    add("pattern/gradient", "patterns/gradient.pov",
        [](const ParamSet& p, const PovContext&, TemplateArgs& a) {
            a["wave"] = pov_wave_keyword(Wave(p).shape);
        });
    add("pattern/image", "patterns/image.pov", image_map);
    add("pattern/noise", "patterns/noise.pov", pov_noise_args);
    add("pattern/marble", "patterns/marble.pov", pov_marble_args);
    add("pattern/wood", "patterns/wood.pov", pov_wood_args);
    add("pattern/granite", "patterns/granite.pov", pov_granite_args);
    return t;
}

}  // namespace

// A plugin whose template needs nothing but its parameters has no entry above: its template
// povray_templates/<kind>s/<name>.pov is enough, so adding such a plugin edits no file here.
const PovImpl* builtin_pov_impl(PluginKind kind, const std::string& name) {
    static const auto table = make_table();
    static std::mutex mutex;
    static std::map<std::string, std::unique_ptr<PovImpl>> plain;
    const std::string key = std::string(to_string(kind)) + "/" + name;
    if (auto it = table.find(key); it != table.end()) return it->second.get();
    const std::string stem = std::string(to_string(kind)) + "s/" + name;
    if (!has_builtin_template(stem + ".pov")) return nullptr;
    const std::lock_guard<std::mutex> lock(mutex);
    auto& impl = plain[key];
    if (!impl) {
        impl = std::make_unique<PovImpl>(stem + ".pov", builtin_template(stem + ".pov"));
        // A term's additions to its pigment live in a second file, <name>.pigment.pov.
        if (has_builtin_template(stem + ".pigment.pov"))
            impl->with_pigment(builtin_template(stem + ".pigment.pov"));
    }
    return impl.get();
}

}  // namespace specula
