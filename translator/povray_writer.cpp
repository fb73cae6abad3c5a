// SPDX-License-Identifier: Apache-2.0
#include "translator/povray_writer.h"

#include <set>

#include "imaging/error.h"
#include "materials/mapping/facets.h"
#include "materials/model/irid.h"
#include "materials/model/layers.h"
#include "translator/conventions.h"
#include "translator/environment_sdl.h"
#include "translator/facets_sdl.h"
#include "translator/pov_impl.h"
#include "translator/sdl.h"
#include "translator/templates.h"
#include "translator/texture_sdl.h"

#ifndef SPECULA_VERSION
#define SPECULA_VERSION "unknown"
#endif

namespace specula {
namespace {

std::string camera_sdl(const Scene& s) {
    const CameraDesc& c = s.camera;
    const glm::dvec3 right = c.right.value_or(glm::dvec3(double(s.width) / s.height, 0, 0));
    const glm::dvec3 up = c.up.value_or(glm::dvec3(0, 1, 0));
    return render_template(builtin_template("camera.pov"),
                           {{"location", sdl_vector(to_pov(c.location))},
                            {"right", sdl_vector(to_pov(right))},
                            {"up", sdl_vector(to_pov(up))},
                            {"sky", sdl_vector(to_pov(c.sky))},
                            {"angle", sdl_number(c.angle)},
                            {"look_at", sdl_vector(to_pov(c.look_at))}},
                           "camera.pov");
}

// The interior's identifier: "I_" where the texture has "M_", so the two sets never meet.
std::string interior_id(const std::string& material_id) {
    return "I_" + material_id.substr(2);
}

// A unique identifier per material, stable for a given scene.
std::vector<std::string> material_ids(const Scene& s) {
    std::vector<std::string> ids;
    std::set<std::string> taken;
    for (std::size_t i = 0; i < s.materials.size(); ++i) {
        const std::string base = sdl_identifier("M_", s.materials[i].name);
        std::string id = base;
        // "a-b" and "a_b" map to one identifier; a suffix may itself collide with a name.
        for (int k = 2; taken.count(id); ++k)
            id = base + "_" + std::to_string(k);
        taken.insert(id);
        ids.push_back(id);
    }
    return ids;
}

// The global settings beyond the four every scene writes, where they differ from POV-Ray's
// defaults: what an iridescent film reads.
std::string settings_sdl(const Scene& scene) {
    std::string s;
    if (scene.irid_wavelength !=
        glm::dvec3(kDefaultIridWavelength[0], kDefaultIridWavelength[1], kDefaultIridWavelength[2]))
        s += "\n  irid_wavelength rgb " + sdl_vector(scene.irid_wavelength);
    if (scene.noise_generator != 2)
        s += "\n  noise_generator " + std::to_string(scene.noise_generator);
    return s;
}

// POV-Ray's interior: the ior, the dispersion, the fade and the caustics where there are (its
// keywords, its defaults). dispersion_samples is written whenever it is not the default, even
// without a dispersion: a ray leaving a dispersing solid into this one splits into the larger
// of the two counts.
std::string interior_sdl(const MaterialDesc& m) {
    std::string s = "interior {";
    if (m.ior != 1) s += " ior " + sdl_number(m.ior);
    if (m.dispersion != kDefaultDispersion) s += " dispersion " + sdl_number(m.dispersion);
    if (m.dispersion_samples != kDefaultDispersionSamples)
        s += " dispersion_samples " + std::to_string(m.dispersion_samples);
    if (m.fade_distance != 0)
        s += " fade_distance " + sdl_number(m.fade_distance) + " fade_power " +
             sdl_number(m.fade_power) + " fade_color rgb " + sdl_vector(m.fade_color);
    if (m.caustics != 0) s += " caustics " + sdl_number(m.caustics);
    return s + " }";
}

// A layered material is POV-Ray's layered texture: its layers' textures, bottom first, nested
// layered materials flattened (materials/model/layers.h).
// POV-Ray layers plain textures only ("Cannot layer a patterned texture"), so a layer whose
// term inputs follow patterns, which export as a texture_map, is refused; its colour may, and
// so may its filter and transmit when they go into the colour's map (transparency_in_pigment).
std::string layered_sdl(const Scene& s, int material, const std::vector<std::string>& ids) {
    const std::vector<int> stack = layer_stack(s, material);
    for (int j : stack)
        for (const PluginUse& t : s.materials[std::size_t(j)].terms)
            if (t.params.any_binding() && !transparency_in_pigment(s.materials[std::size_t(j)]))
                throw InputError(s.source + ": /materials/" +
                                 s.materials[std::size_t(material)].name + "/layers: layer '" +
                                 s.materials[std::size_t(j)].name + "' has '" + t.type +
                                 "' inputs that follow a pattern, which POV-Ray writes as a "
                                 "patterned texture, and POV-Ray cannot layer one; expected "
                                 "constant term inputs in a layer (its colour may follow a "
                                 "pattern)");
    std::string text;
    for (auto it = stack.rbegin(); it != stack.rend(); ++it)
        text += (text.empty() ? "" : "\n  ") + ("texture { " + ids[std::size_t(*it)] + " }");
    return text;
}

std::string material_sdl(const Scene& s, int i, const std::vector<std::string>& ids,
                         const Registry& reg, const PovContext& ctx) {
    const MaterialDesc& m = s.materials[std::size_t(i)];
    const std::string& id = ids[std::size_t(i)];
    const std::string interior =
        m.has_interior() ? "\n#declare " + interior_id(id) + " = " + interior_sdl(m) : "";
    const std::string texture =
        m.layers.empty() ? texture_sdl(m, reg, ctx) : layered_sdl(s, i, ids);
    return render_template(builtin_template("material.pov"),
                           {{"id", id}, {"texture", texture}, {"interior", interior}},
                           "material.pov");
}

// The shape's own template, then its texture and interior, then its placement: POV-Ray
// carries a texture written before the transformations along with the object (so patterns
// stay on it), exactly as Specula evaluates them in object space.
// Facets (translator/facets_sdl.h) replace the plain texture by object patterns whose unions
// are declared just before the object.
std::string object_sdl(const ObjectDesc& o, std::size_t index, const std::vector<std::string>& ids,
                       bool has_interior, const Registry& reg, const PovContext& ctx) {
    const std::string& material_id = ids[o.material];
    PovContext shape_ctx = ctx;
    shape_ctx.where = ctx.scene.source + ": /objects/" + std::to_string(index);
    shape_ctx.object = int(index);
    const std::string why = facets_parent_error(o, reg, shape_ctx.where);
    if (!why.empty()) throw InputError(why);
    std::string facets;
    const std::string modifiers =
        facet_texture(o, index, ids, facets) +
        (has_interior ? " interior { " + interior_id(material_id) + " }" : "") +
        pov_transform(o.transform.steps()) + environment_object_modifiers(ctx.scene);
    const PovPlugin p = require_pov_plugin(reg, PluginKind::Shape, o.shape.type, shape_ctx.where);
    return facets + p.impl.emit(p.info, o.shape.params, shape_ctx, {{"modifiers", modifiers}});
}

// A list's SDL for its placeholder, one part per line, the parts let go once joined (a
// mesh's text is large).
std::string take_joined(std::vector<std::string>& parts) {
    if (parts.empty()) return "// (none)";
    std::size_t n = 0;
    for (const std::string& p : parts)
        n += p.size() + 1;
    std::string s;
    s.reserve(n);
    for (const std::string& p : parts) {
        if (!s.empty()) s += '\n';
        s += p;
    }
    std::vector<std::string>().swap(parts);
    return s;
}

// The SDL of each light or effect use, in order; a plugin without a POV-Ray implementation
// is refused with its JSON location.
std::vector<std::string> emit_uses(const Registry& reg, const std::vector<PluginUse>& uses,
                                   PluginKind kind, const std::string& key, const PovContext& ctx) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < uses.size(); ++i) {
        const PluginUse& u = uses[i];
        PovContext use_ctx = ctx;
        use_ctx.where = ctx.scene.source + ": /" + key + "/" + std::to_string(i);
        const PovPlugin p = require_pov_plugin(reg, kind, u.type, use_ctx.where);
        out.push_back(p.impl.emit(p.info, u.params, use_ctx));
    }
    return out;
}

}  // namespace

std::string povray_command(const std::string& pov_file, const Scene& scene) {
    // The image is named after the .pov itself (scene.pov.exr): POV-Ray's default, the .pov's
    // stem with .exr, is what `specula render scene.json -o scene.exr` writes beside it.
    // Antialiasing off as the comparison renders it, whatever a povray.ini says.
    return "povray +I" + pov_file + " +O" + pov_file + ".exr +FE +W" + std::to_string(scene.width) +
           " +H" + std::to_string(scene.height) + " -A -D";
}

std::string export_povray(const Scene& scene, const Registry& reg) {
    return export_povray_to(scene, "", reg).text;
}

PovExport export_povray_to(const Scene& scene, const std::string& dir, const Registry& reg) {
    PovExport result;
    PovDeclarations declarations;
    PovContext ctx{scene, finite_bounds(scene, reg), scene.source};
    ctx.declarations = &declarations;
    ctx.registry = &reg;
    if (!dir.empty()) {
        ctx.bake_dir = dir;
        ctx.bakes = &result.bakes;
        ctx.images = &result.images;
    }

    std::vector<std::string> lights =
        emit_uses(reg, scene.lights, PluginKind::Light, "lights", ctx);
    std::vector<std::string> atmosphere =
        emit_uses(reg, scene.atmosphere, PluginKind::Effect, "atmosphere", ctx);
    const std::vector<std::string> ids = material_ids(scene);
    std::vector<std::string> materials, objects;
    // Layered materials after the plain ones: their textures name their layers'.
    for (bool layered : {false, true})
        for (std::size_t i = 0; i < scene.materials.size(); ++i)
            if (scene.materials[i].layers.empty() != layered)
                materials.push_back(material_sdl(scene, int(i), ids, reg, ctx));
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const ObjectDesc& o = scene.objects[i];
        objects.push_back(
            object_sdl(o, i, ids, scene.materials[o.material].has_interior(), reg, ctx));
    }

    const std::string header = "// Exported by Specula " SPECULA_VERSION " from " +
                               sdl_comment_text(scene.source) +
                               "\n// Render: " + povray_command("<this file>", scene) +
                               "\n// Coordinates: Specula's right-handed "
                               "frame with z mirrored (POV-Ray is left-handed).";
    TemplateArgs args{
        {"header", header},
        {"ambient_light", sdl_vector(scene.ambient_light)},
        {"max_trace_level", std::to_string(scene.max_trace_level)},
        {"adc_bailout", sdl_number(scene.adc_bailout)},
        {"settings", settings_sdl(scene)},
        {"declarations", declarations.empty() ? ""
                                              : "// Declarations shared by the materials\n" +
                                                    declarations.text() + "\n"},
        {"background", sdl_vector(scene.background)},
        {"environment", environment_sdl(reg, ctx)},
        {"camera", camera_sdl(scene)}};
    args["atmosphere"] = take_joined(atmosphere);
    args["lights"] = take_joined(lights);
    args["materials"] = take_joined(materials);
    args["objects"] = take_joined(objects);
    result.text = render_template(builtin_template("scene.pov"), args, "scene.pov");
    result.text += '\n';
    return result;
}

}  // namespace specula
