// SPDX-License-Identifier: Apache-2.0
#include "translator/environment_sdl.h"

#include <glm/geometric.hpp>

#include "materials/environment.h"
#include "materials/error.h"
#include "translator/sdl.h"

namespace specula {
namespace {

// One image as the image pattern exports it (decoding, bakes, interpolate, once).
std::string image_sdl(const Registry& reg, const PluginUse& use, const PovContext& ctx,
                      const std::string& where) {
    PovContext c = ctx;
    c.where = where;
    const PovPlugin p = require_pov_plugin(reg, PluginKind::Pattern, use.type, where);
    return p.impl.emit(p.info, use.params, c);
}

// The map's pigment, evaluated by POV-Ray at the (transformed) unit direction.
std::string map_pigment(const EnvironmentDesc& env, const Registry& reg, const PovContext& ctx) {
    switch (env.layout) {
        case EnvironmentLayout::sphere:
            return "pigment { " + image_sdl(reg, env.images[0], ctx, env.where) + " }";
        case EnvironmentLayout::cylinder:
            // t = (1 + y) / 2: the point's inverse transform is y' = (y + 1) / 2.
            return "pigment { " + image_sdl(reg, env.images[0], ctx, env.where) +
                   " scale <1, 2, 1> translate <0, -1, 0> }";
        case EnvironmentLayout::cube:
            break;
    }
    if (!env.cube_faces())
        return "pigment { " + image_sdl(reg, env.images[0], ctx, env.where) + " warp { cubic } }";
    // POV-Ray's cubic pattern picks the face in its +x, +y, +z, -x, -y, -z order; each face's
    // image is the cross's cell, scaled to the unit square. Warps and transforms act on the
    // point in the reverse of the order written, so the cell transform written before the
    // warp is undone after it.
    std::string s = "pigment { cubic";
    for (int i = 0; i < 6; ++i) {
        const std::string where = env.where + "/faces/" + kCubeFaceKeys[i];
        s += "\n    pigment { " + image_sdl(reg, env.images[std::size_t(i)], ctx, where) +
             " scale <0.25, " + sdl_number(1.0 / 3.0) + ", 1> translate <" +
             sdl_number(environment_detail::kCellS[i]) + ", " +
             sdl_number(environment_detail::kCellT[i]) + ", 0> warp { cubic } }";
    }
    return s + "\n  }";
}

}  // namespace

std::string environment_sdl(const Registry& reg, const PovContext& ctx) {
    const Scene& scene = ctx.scene;
    if (!scene.environment) return "";
    const EnvironmentDesc& env = *scene.environment;
    std::string s = "// Environment map (" + std::string(to_string(env.layout)) + ", " +
                    to_string(env.mode) + ")\nsky_sphere {\n  " + map_pigment(env, reg, ctx) +
                    pov_transform(env.transform.steps()) + "\n}\n";
    if (env.background) return s;
    // Unreflected rays see the background colour: a sphere round everything, hidden from
    // mirror rays (and from the refracted rays they spawn, which POV-Ray still counts as
    // reflection rays) and from shadows, lit by its emission alone. Seen through glass, POV-Ray
    // shows that sphere 4 % darker than its background colour (measured with every ray seeing
    // it, radius and `hollow` not mattering; not understood yet), so transparent scenes are
    // refused rather than exported approximately.
    for (const MaterialDesc& m : scene.materials)
        for (const PluginUse& t : m.terms)
            if (const PluginInfo* info = reg.find_info(PluginKind::Term, t.type);
                info && has(info->instance_needs(t.params), Need::RefractionRays))
                throw InputError(env.where +
                                 "/background: false with a transparent material has no exact "
                                 "POV-Ray form yet (POV-Ray's background sphere seen through "
                                 "glass is 4% darker than the background; docs/environment.md)");
    const double r =
        10.0 * (ctx.bounds.radius + glm::length(scene.camera.location - ctx.bounds.center)) + 1e3;
    s += "// The background colour for rays never reflected (the map is not the background)\n"
         "sphere { " +
         sdl_vector(to_pov(ctx.bounds.center)) + ", " + sdl_number(r) +
         " hollow no_reflection no_shadow\n  texture { pigment { rgb " +
         sdl_vector(scene.background) + " } finish { ambient 0 diffuse 0 emission 1 } }\n}\n";
    return s;
}

std::string environment_object_modifiers(const Scene& scene) {
    return scene.environment && scene.environment->mode == EnvironmentMode::classic
               ? " no_reflection"
               : "";
}

}  // namespace specula
