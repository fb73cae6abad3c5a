// SPDX-License-Identifier: Apache-2.0
#include "translator/povray_writer.h"

#include <map>
#include <set>

#include "materials/error.h"
#include "translator/conventions.h"
#include "translator/pov_impl.h"
#include "translator/sdl.h"
#include "translator/templates.h"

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

// Splits a term's emitted text into its finish part and its "//@ pigment" part.
void split_sections(const std::string& text, std::string& finish, std::string& pigment) {
    std::string* into = &finish;
    std::size_t pos = 0;
    while (pos <= text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        const std::string line = text.substr(pos, end - pos);
        if (line.rfind("//@ ", 0) == 0) {
            const std::string section = line.substr(4);
            if (section == "pigment")
                into = &pigment;
            else if (section == "finish")
                into = &finish;
            else
                throw std::logic_error("unknown template section '" + section + "'");
        } else if (!line.empty()) {
            *into += (into == &finish ? "\n" : "") + line;
        }
        pos = end + 1;
    }
}

std::string material_sdl(const MaterialDesc& m, const std::string& id, const Registry& reg,
                         const PovContext& ctx) {
    std::string terms, pigment;
    std::set<std::string> seen;
    std::map<std::string, std::string> keyword_owner;  // SDL keyword -> term that set it
    for (const PluginUse& t : m.terms) {
        const TermPlugin* plugin = reg.find_term(t.type);
        const PovImpl* impl = plugin ? find_pov_impl(reg, PluginKind::Term, t.type) : nullptr;
        if (!impl)
            throw InputError(ctx.scene.source + ": material '" + m.name + "': term '" + t.type +
                             "' has no POV-Ray equivalent, so this scene cannot be exported");
        // One finish holds each keyword once, so a repeated term cannot be expressed.
        if (!seen.insert(t.type).second)
            throw InputError(ctx.scene.source + ": material '" + m.name + "': term '" + t.type +
                             "' appears twice; a POV-Ray finish can express it only once");
        PovContext term_ctx = ctx;
        term_ctx.where = ctx.scene.source + ": /materials/" + m.name + "/" + t.type;
        const std::string text = impl->emit(plugin->info(), t.params, term_ctx);
        // POV-Ray keeps the last value of a repeated keyword, so two terms writing the same
        // one (lambert's and an external term's `diffuse`) would silently lose one.
        for (const std::string& kw : sdl_keywords(text)) {
            auto [it, fresh] = keyword_owner.emplace(kw, t.type);
            if (!fresh)
                throw InputError(ctx.scene.source + ": material '" + m.name + "': terms '" +
                                 it->second + "' and '" + t.type +
                                 "' both set the POV-Ray keyword '" + kw +
                                 "'; POV-Ray cannot express both");
        }
        split_sections(text, terms, pigment);
    }
    const std::string interior = m.ior != 1 ? "\n#declare " + interior_id(id) +
                                                  " = interior { ior " + sdl_number(m.ior) + " }"
                                            : "";
    return render_template(builtin_template("material.pov"),
                           {{"id", id},
                            {"color", sdl_vector(m.color)},
                            {"pigment", pigment},
                            {"terms", terms},
                            {"interior", interior}},
                           "material.pov");
}

std::string object_sdl(const ObjectDesc& o, const std::string& material_id, bool has_interior) {
    // POV-Ray keeps the ior in the object's interior, beside its texture.
    const std::string modifiers =
        "texture { " + material_id + " }" +
        (has_interior ? " interior { " + interior_id(material_id) + " }" : "");
    if (const Sphere* s = std::get_if<Sphere>(&o.shape))
        return render_template(builtin_template("shapes/sphere.pov"),
                               {{"center", sdl_vector(to_pov(s->center))},
                                {"radius", sdl_number(s->radius)},
                                {"modifiers", modifiers}},
                               "shapes/sphere.pov");
    if (const Plane* p = std::get_if<Plane>(&o.shape))
        return render_template(builtin_template("shapes/plane.pov"),
                               {{"normal", sdl_vector(to_pov(p->normal))},
                                {"offset", sdl_number(p->offset)},
                                {"modifiers", modifiers}},
                               "shapes/plane.pov");
    const Box& b = std::get<Box>(o.shape);
    return render_template(builtin_template("shapes/box.pov"),
                           {{"min", sdl_vector(to_pov(b.min))},
                            {"max", sdl_vector(to_pov(b.max))},
                            {"modifiers", modifiers}},
                           "shapes/box.pov");
}

std::string joined(const std::vector<std::string>& parts) {
    std::string s;
    for (const std::string& p : parts)
        s += (s.empty() ? "" : "\n") + p;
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
        const PluginInfo* info = reg.find_info(kind, u.type);
        const PovImpl* impl = info ? find_pov_impl(reg, kind, u.type) : nullptr;
        if (!impl)
            throw InputError(use_ctx.where + ": " + to_string(kind) + " '" + u.type +
                             "' has no POV-Ray equivalent, so this scene cannot be exported");
        out.push_back(impl->emit(*info, u.params, use_ctx));
    }
    return out;
}

}  // namespace

std::string export_povray(const Scene& scene, const Registry& reg) {
    const PovContext ctx{scene, finite_bounds(scene), scene.source};

    const std::vector<std::string> lights =
        emit_uses(reg, scene.lights, PluginKind::Light, "lights", ctx);
    const std::vector<std::string> atmosphere =
        emit_uses(reg, scene.atmosphere, PluginKind::Effect, "atmosphere", ctx);
    const std::vector<std::string> ids = material_ids(scene);
    std::vector<std::string> materials, objects;
    for (std::size_t i = 0; i < scene.materials.size(); ++i)
        materials.push_back(material_sdl(scene.materials[i], ids[i], reg, ctx));
    for (const ObjectDesc& o : scene.objects)
        objects.push_back(object_sdl(o, ids[o.material], scene.materials[o.material].ior != 1));

    const std::string header = "// Exported by Specula " SPECULA_VERSION " from " +
                               sdl_comment_text(scene.source) +
                               "\n// Render: povray +I<this file> +W" +
                               std::to_string(scene.width) + " +H" + std::to_string(scene.height) +
                               " +FE -D\n// Coordinates: Specula's right-handed "
                               "frame with z mirrored (POV-Ray is left-handed).";
    return render_template(builtin_template("scene.pov"),
                           {{"header", header},
                            {"ambient_light", sdl_vector(scene.ambient_light)},
                            {"max_trace_level", std::to_string(scene.max_trace_level)},
                            {"adc_bailout", sdl_number(scene.adc_bailout)},
                            {"atmosphere", atmosphere.empty() ? "// (none)" : joined(atmosphere)},
                            {"background", sdl_vector(scene.background)},
                            {"camera", camera_sdl(scene)},
                            {"lights", lights.empty() ? "// (none)" : joined(lights)},
                            {"materials", materials.empty() ? "// (none)" : joined(materials)},
                            {"objects", objects.empty() ? "// (none)" : joined(objects)}},
                           "scene.pov") +
           "\n";
}

}  // namespace specula
